#pragma once
// Rolling friction (eq. 12): each contact resists the spin of both its
// particles with a torque mu_r |f_cn| against omega. The contact kernels
// sum the magnitudes per particle (Particles::rolling_torque); this stage
// applies them.
//
// The torque is capped so that it can stop the spin within one step but
// never reverse it: eq. (12) is a resistance, not a drive. Both its sense
// and its cap are those of the spin the step would end with without it,
// omega + dt T / I (T: the contacts' torques of this step), so that a
// particle at rest whose contacts' torque is below mu_r |f_cn| stays at
// rest, and one starting to roll is resisted by the whole mu_r |f_cn| from
// its first step. (Read at the spin the step starts with, a particle
// starting from rest met no resistance at all until it had spun up for
// mu_r |f_cn| / |T| steps: an impulse short by a fixed number of steps,
// first order in dt.)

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
    const double w = p.omega[i] + p.torque[i] / stop;  // the spin at the step's end without eq. (12)
    const double m = std::min(p.rolling_torque[i], stop * std::abs(w));
    p.torque[i] -= std::copysign(m, w);
  }
}

}  // namespace pneumap
