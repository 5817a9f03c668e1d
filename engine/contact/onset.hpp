#pragma once
// Contact onset and release (eq. 13).
//
// Each step's force is a kick standing for the impulse over its window
// [t - dt/2, t + dt/2]. A force that grows as s^p with the time s in
// contact (p = 1 for a linear spring, 3/2 for a Hertz spring, 0 for a
// constant dashpot, 1/4 for a Hertz dashpot proportional to delta^(1/4))
// has the impulse F(e) (e + dt/2)^(p+1) / ((p + 1) e^p) from s = 0 to the
// window's end, e the time in contact at t, where the kick would give
// F(e) dt. The weights below make the kick carry exactly that impulse.
//
//   touch    a contact that began e < dt ago takes the onset weights; when
//            e > dt/2 it began in the last step's window, where the last
//            step saw no overlap, so it claims that part too.
//   release  eq. (13)'s other root: a contact that will end e < dt/2 from
//            now ends inside this window and takes the mirrored weights.
//            One that ends later in the next window is left to the next
//            step: if that step still sees an overlap it is a release of
//            its own, if not it is the tail below. (Claiming the next
//            window here would count it twice whenever the straight-line
//            release time is off and the next step still overlaps: -9 %
//            on some phases of a coarse impact.)
//   tail     a pair that was in contact at the last step and has parted
//            since = gap / |v_n| ago, since < dt/2, was in contact for
//            s = dt/2 - since of this window: the kick carries that
//            impulse, from the law's state at the overlap it had at the
//            window's start, |v_n| s (release_tail_weights).
//
// A coarse step thus neither injects nor loses energy at touch or release;
// the tangential spring is loaded only over the time in contact (and not
// in a tail). Correcting both ends keeps the scheme symmetric in time, so
// an elastic impact stays unbiased. Contacts well inside their duration
// have weights 1.
//
// Each normal law states its two exponents (engine/contact/linear_spring.hpp,
// hertz_mindlin.hpp); the tangential spring grows with the normal one
// (kt xi with xi ~ s: s^1 linear, kt ~ delta^(1/2) so s^(3/2) Hertz-Mindlin),
// so it takes the spring weight.

#include <algorithm>
#include <cmath>

namespace pneumap {

struct OnsetWeights {
  double spring = 1.0;
  double dashpot = 1.0;
  double loaded_time = 0.0;  // s, time the tangential spring was stretched in this step
  bool touch = false;        // the contact began loaded_time ago (not a release)
  double constant = 1.0;     // the weight of a force constant from the touch on
  // A parting contact within a step of its release: the time from t_n to
  // the release (s; -1 if none so near), dt, and the power p of the
  // normal spring's fall with the time left, f_cn ~ u^p (the law's spring
  // exponent): what Coulomb's falling cap needs (tangential.hpp).
  double release = -1.0;
  double step = 0.0;
  double spring_power = 1.0;
};

inline OnsetWeights full_step(double dt) { return {1.0, 1.0, dt, false, 1.0, -1.0, dt, 1.0}; }

// (e + dt/2)^(p+1) / ((p + 1) e^p dt), with p = 1 and p = 0 written out:
// they are the linear law's, and the common case.
template <int SpringQuarters, int DashpotQuarters>
inline OnsetWeights onset_weights(double elapsed, double dt) {
  // elapsed -> 0 with overlap -> 0 leaves spring * overlap finite; the
  // floor only keeps the division defined.
  const double e = std::clamp(elapsed, 1e-6 * dt, dt);
  const double reach = e + 0.5 * dt;
  const auto weight = [&](int quarters) {
    if (quarters == 0) return reach / dt;
    if (quarters == 4) return reach * reach / (2.0 * e * dt);
    const double p = 0.25 * quarters;
    return std::pow(reach, p + 1.0) / ((p + 1.0) * std::pow(e, p) * dt);
  };
  return {weight(SpringQuarters), weight(DashpotQuarters), e, false, reach / dt, -1.0, dt, 0.25 * SpringQuarters};
}

// A tail of `in_contact` = s seconds at the start of the window, with the
// law's state taken at the overlap of the window's start: the spring and
// the dashpot fall to zero as u^p over the time u left to the release, so
// they carry F s / (p + 1) of the kick's F dt.
template <int SpringQuarters, int DashpotQuarters>
inline OnsetWeights release_tail_weights(double in_contact, double dt) {
  const double f = in_contact / dt;
  return {f / (1.0 + 0.25 * SpringQuarters), f / (1.0 + 0.25 * DashpotQuarters), 0.0};
}

// Eq. (13): the time from the surfaces' touch to now (approach) or from now
// to their release (separation), from straight-line motion of the centres,
// |r + v_ji tau| = 2R. Written in the rationalised form
// (4R^2 - r^2) / (sqrt((r.v)^2 + v^2 (4R^2 - r^2)) + |r.v|) of the paper's
// roots, which keeps its precision when the overlap is tiny; the same
// expression serves both roots.
inline double time_to_surface(double dx, double dy, double dvx_ji, double dvy_ji, double contact2) {
  const double rv = dx * dvx_ji + dy * dvy_ji;
  const double v2 = dvx_ji * dvx_ji + dvy_ji * dvy_ji;
  const double gap2 = contact2 - (dx * dx + dy * dy);
  return gap2 / (std::sqrt(rv * rv + v2 * gap2) + std::abs(rv));
}

}  // namespace pneumap
