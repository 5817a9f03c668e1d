#pragma once
// The contact force of eqs. (3)-(6) with Coulomb slip and cohesion, from
// the normal law's state at this overlap.
//
// Decision: the normal force (spring + dashpot) is NOT cut at zero at the
// end of a contact; near separation the dashpot may pull. This keeps a
// linear contact a linear oscillator, so its duration is pi/omega_d and its
// restitution exp(-pi zeta / sqrt(1 - zeta^2)) (the head-on tests check
// both), and the dashpot's impulse over a whole contact integrates to zero,
// so a fully sliding impact loses tan(phi) (1 + e) m v_n of tangential
// momentum (the oblique-impact test). LAMMPS' gran/hooke does the same.
//
// Coulomb slip: the whole tangential force, spring and dashpot, is capped
// at tan(phi) |f_cn| + c (the paper's slip rule); the spring displacement is then set
// so that spring plus dashpot equal the cap, so a sliding contact stores no
// more elastic energy than the cap allows.

#include <algorithm>
#include <cmath>

#include "engine/contact/contact_state.hpp"
#include "engine/contact/dashpot_velocity.hpp"
#include "engine/contact/onset.hpp"

namespace pneumap {

// Coulomb's cap falls with the overlap as a contact parts: c + A u^p, u the
// time left to the release in units of a reference time (u = 1 there) and
// A the falling part there. The integral over u0 <= u <= u1 of a force F
// held but never above that cap, min(F, c + A u^p), closed form. (Sampled
// at t_n alone, a sticking force that the cap takes off within a step of
// the release was held to the release: an impulse too large by about F
// times the ramp's time, which at Table 1's contact is a fraction of a
// step, an O(dt) error in every impact that sticks until it parts.)
[[gnu::always_inline]] inline double capped_impulse(double F, double c, double A, double p, double u0, double u1) {
  if (A <= 0.0) return std::min(F, c) * (u1 - u0);
  if (F <= c) return F * (u1 - u0);
  const double ratio = (F - c) / A;
  const double uc = p == 1.0 ? ratio : std::pow(ratio, 1.0 / p);  // where the cap meets F
  const double lo = std::clamp(uc, u0, u1);                       // below it the cap binds
  const auto rise = [&](double u) { return p == 1.0 ? 0.5 * u * u : std::pow(u, p + 1.0) / (p + 1.0); };
  return c * (lo - u0) + A * (rise(lo) - rise(u0)) + F * (u1 - lo);
}

struct ContactForce {
  double fn;         // N, along -n on i (may be tensile, see above)
  double ft;         // N, along t on i
  double fn_spring;  // N, |f_cn| of eq. (3): what the Coulomb and rolling limits use
  bool sliding;      // the Coulomb limit capped ft
};

// `xi` is the contact's tangential spring displacement (m), updated in place.
// Central: eqs. (5) and (6)'s dashpots see the central velocity estimates
// of dashpot_velocity.hpp instead of vn and vt.
template <bool Tangential, bool Cohesion, bool Central = false>
[[gnu::always_inline]] inline ContactForce contact_force(const ContactState& s, const SurfaceCoefficients& c,
                                                         double vn, double vt, double& xi, const OnsetWeights& w,
                                                         const CentralDashpot& central = {}) {
  ContactForce f;
  f.fn_spring = s.fn_spring * w.spring;  // eq. (3)
  const double eta_n = s.eta_n * w.dashpot;
  if constexpr (Central) {  // + eq. (5) at v_n, implicit in the own force
    const double share = central.steady_inverse > 0 ? central.steady_inverse
                                                    : 1.0 / (1.0 + eta_n * central.half_dt_over_m);
    f.fn = (f.fn_spring + eta_n * central.base_velocity) * share;
  }
  else
    f.fn = f.fn_spring + eta_n * vn;  // + eq. (5) at v_{n-1/2}
  f.ft = 0.0;
  f.sliding = false;
  if constexpr (Tangential) {
    // At touch the spring is unstretched and the cap is c alone (no
    // overlap yet), so a dashpot force eta_t v_t above c slips at once: the
    // spring starts where spring and dashpot equal the cap, (c - eta_t
    // |v_t|) / k_t along v_t, and from there the contact sticks or slides
    // as the test below finds at t_n. v_t is the drift velocity, the
    // contact points' velocity before any contact force acted. (Left to
    // the test at t_n, that slip ran on to the cap at the step's overlap,
    // which a sticking contact never reaches: a spring off by O(dt) for the
    // whole contact, a first-order error in every oblique impact.)
    //
    // The touch step's kick: the force at touch f_0 = -(k_t xi_0 + eta_t
    // v_t) holds from the touch on (the constant weight), and what has
    // grown since, -(k_t (xi - xi_0) + eta_t (v - v_t)), from zero (the
    // spring's weight).
    double xi_touch = 0, f_touch = 0;
    if (w.touch) {
      const double cap = Cohesion ? c.cohesion : 0.0;
      if (s.eta_t * std::abs(vt) > cap && s.kt > 0) xi = (std::copysign(cap, vt) - s.eta_t * vt) / s.kt;
      xi_touch = xi;
      f_touch = -(s.kt * xi + s.eta_t * vt);
    }
    xi += vt * w.loaded_time;  // the spring's displacement at t_n
    // eqs. (4) + (6), the dashpot at v_t,n-1/2 or (Central) at v_t,n,
    // implicit in the own force (dashpot_velocity.hpp)
    if (w.touch) {
      // What has grown since the touch, at t_n: the spring's -k_t (xi -
      // xi_0) and (Central) the dashpot's -eta_t (v_t,n - v_t), where the
      // contact points have gained v_t,n - v_t = f e / (2 m_t) over the e
      // in contact (a force growing from zero), implicit in f.
      double grown = -s.kt * (xi - xi_touch);
      if constexpr (Central) grown /= 1.0 + s.eta_t * w.loaded_time * central.half_over_mt;
      f.ft = f_touch * w.constant + grown * w.spring;
    } else {
      // A sticking contact's force does not fall to zero with the overlap:
      // within a release step it holds until the release (the constant
      // weight; a full step's is 1), where Coulomb's cap, which does fall
      // with the overlap, takes it off (the sliding branch below).
      const double eta_t = s.eta_t * w.constant;
      if constexpr (Central) {
        const double share = central.steady_t_inverse > 0 ? central.steady_t_inverse
                                                          : 1.0 / (1.0 + eta_t * central.half_dt_over_mt);
        f.ft = -(s.kt * xi * w.constant + eta_t * central.tangential_base) * share;
      } else
        f.ft = -(s.kt * xi + s.eta_t * vt) * w.constant;
    }
    // Coulomb's test is one of the contact's state at t_n, so it is made
    // at the unweighted spring and cap (eq. (3) at this overlap), and a
    // sliding contact's spring is set so that spring and dashpot equal
    // that cap at t_n; the kick then carries the weighted cap. (Tested and
    // set at the weighted values, a contact touching early in a step
    // stored a spring scaled by w.dashpot / w.spring, between 0 and 4/3
    // of the one that cancels its dashpot: a first full step that then
    // stuck kept an error of order eta_t v_t of its force, one that slid
    // once more did not, an O(dt) error that changed sign with where in
    // the step the touch fell.)
    // A full step's kick is its state's force; otherwise the state's force
    // is spring and dashpot at t_n, the dashpot at the velocity eq. (6)
    // reads then.
    double held = f.ft;
    if (w.constant != 1.0 || w.touch) {
      double v_dashpot = vt;
      if constexpr (Central) {
        if (w.touch)
          v_dashpot = vt + (f.ft - f_touch * w.constant) / w.spring * w.loaded_time * central.half_over_mt;
        else
          v_dashpot = central.tangential_base + central.half_dt_over_mt * f.ft;
      }
      held = -(s.kt * xi + s.eta_t * v_dashpot);
    }
    double cap = c.friction * s.fn_spring, kicked_cap = c.friction * f.fn_spring;
    if constexpr (Cohesion) {
      cap += c.cohesion;
      kicked_cap += c.cohesion * w.constant;  // constant over the window's part in contact
    }
    if (std::abs(held) > cap) {
      const double sign = held < 0 ? -1.0 : 1.0;
      double v_dashpot = vt;  // at the cap
      if constexpr (Central) v_dashpot = central.tangential_base + central.half_dt_over_mt * sign * kicked_cap;
      if (s.kt > 0) xi = -(sign * cap + s.eta_t * v_dashpot) / s.kt;
      f.ft = sign * kicked_cap;
      f.sliding = true;
    }
    // Within a step of the release the cap falls across the window: the
    // kick is the window's integral of the force the cap leaves, with u
    // the time left to the release over e (u = 1 at t_n).
    if (w.release > 0.0 && !w.touch) {
      const double e = w.release, h = 0.5 * w.step;
      const double u_start = (e + h) / e, u_end = e > h ? (e - h) / e : 0.0;
      const double F = std::abs(held);  // the force the spring and dashpot would carry
      const double impulse = e * capped_impulse(F, Cohesion ? c.cohesion : 0.0, c.friction * s.fn_spring,
                                                w.spring_power, u_end, u_start);
      f.ft = std::copysign(impulse / w.step, held);
    }
  }
  return f;
}

}  // namespace pneumap
