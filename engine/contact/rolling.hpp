#pragma once
// Rolling friction (eq. 12): each contact resists the spin of both its
// particles with a torque mu_r |f_cn| against omega. The contact kernels
// sum the magnitudes per particle (Particles::rolling_torque); this stage
// applies them.
//
// The torque is capped so that on its own it can stop the spin within one
// step but never reverse it: eq. (12) is a resistance, not a drive.

#include <algorithm>
#include <cmath>

#include "engine/contact/contact_state.hpp"
#include "engine/particles.hpp"

namespace pneumap {

inline double rolling_resistance(const SurfaceCoefficients& c, double fn_spring) { return c.rolling * fn_spring; }

inline void apply_rolling_friction(Particles& p, double inertia, double dt) {
  const int n = static_cast<int>(p.size());
  const double stop = inertia / dt;
  for (int i = 0; i < n; ++i) {
    const double w = p.omega[i];
    const double m = std::min(p.rolling_torque[i], stop * std::abs(w));
    p.torque[i] -= std::copysign(m, w);
  }
}

}  // namespace pneumap
