#pragma once
// Contact onset and release (eq. 13).
//
// A contact that began during this step began `elapsed` < dt ago; one that
// will end during the next half step or so ends `elapsed` from now (eq.
// 13's other root: the partial step is mirrored in time). The step's force
// is a kick standing for the impulse over [t - dt/2, t + dt/2]. A force that
// grows as s^p with the time s in contact (p = 1 for a linear spring, 3/2
// for a Hertz spring, 0 for a constant dashpot, 1/4 for a Hertz dashpot
// proportional to delta^(1/4)) has the true impulse
// F(elapsed) (elapsed + dt/2)^(p+1) / ((p + 1) elapsed^p) over the part in
// contact, where the kick would give F(elapsed) dt. The weights below make
// the kick carry exactly that impulse, so a coarse step neither injects
// nor loses energy at touch or release; the tangential spring is loaded
// only over the time in contact. Correcting both ends keeps the scheme
// symmetric in time, so an elastic impact stays unbiased on average.
// Contacts well inside their duration have weights 1.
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
};

inline OnsetWeights full_step(double dt) { return {1.0, 1.0, dt}; }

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
  return {weight(SpringQuarters), weight(DashpotQuarters), e};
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
