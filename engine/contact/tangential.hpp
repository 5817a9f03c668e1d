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

#include <cmath>

#include "engine/contact/contact_state.hpp"
#include "engine/contact/dashpot_velocity.hpp"
#include "engine/contact/onset.hpp"

namespace pneumap {

struct ContactForce {
  double fn;         // N, along -n on i (may be tensile, see above)
  double ft;         // N, along t on i
  double fn_spring;  // N, |f_cn| of eq. (3): what the Coulomb and rolling limits use
  bool sliding;      // the Coulomb limit capped ft
};

// `xi` is the contact's tangential spring displacement (m), updated in place.
// Central: eq. (5)'s dashpot sees the central velocity estimate of
// dashpot_velocity.hpp instead of vn.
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
    xi += vt * w.loaded_time;
    f.ft = -(s.kt * xi * w.spring + s.eta_t * vt * w.dashpot);  // eqs. (4) + (6)
    double limit = c.friction * f.fn_spring;
    if constexpr (Cohesion) limit += c.cohesion;
    if (std::abs(f.ft) > limit) {
      const double sliding = std::copysign(limit, f.ft);
      if (s.kt > 0) xi = -(sliding + s.eta_t * vt * w.dashpot) / (s.kt * w.spring);
      f.ft = sliding;
      f.sliding = true;
    }
  }
  return f;
}

}  // namespace pneumap
