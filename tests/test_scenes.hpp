#pragma once
// Scenes built in code for the engine tests: Table 1's particle and contact
// defaults, no gravity, a roomy closed pipe, and particles given explicitly.

#include <cmath>
#include <vector>

#include "engine/initial.hpp"
#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "engine/stability.hpp"

namespace pneumap::test {

inline SceneParams bare_scene(double dt_fraction_of_collision = 1.0 / 50.0) {
  SceneParams s;
  s.name = "test";
  s.pipe.orientation = Orientation::horizontal;
  s.pipe.length = 0.2;
  s.pipe.diameter = 0.04;
  s.pipe.thickness = s.particles.diameter;
  s.pipe.ends = Ends::closed;
  s.gravity[0] = s.gravity[1] = 0.0;
  s.particles.init = InitKind::list;
  s.wall = s.contact;
  s.time.duration = 1.0;
  s.time.contact_onset = false;
  s.time.dt = 1.0;  // placeholder so stability_figures has a value
  s.time.dt = stability_figures(s).collision_time * dt_fraction_of_collision;
  return s;
}

// bare_scene with the gas on from t = 0 and no pressure-gradient force.
inline SceneParams gas_scene() {
  SceneParams s = bare_scene();
  s.gas.enabled = true;
  s.gas.start = 0.0;
  s.gas.pressure_gradient_force = false;
  s.time.fluid_dt_auto = false;  // the tests' gas steps are the fixed fluid_dt they set
  return s;
}

inline void set_particles(SceneParams& s, std::vector<ParticleInit> ps) {
  s.particles.list = std::move(ps);
  s.particles.count = static_cast<int>(s.particles.list.size());
}

inline double radius(const SceneParams& s) { return 0.5 * s.particles.diameter; }

// `count` particles placed as a block (spacing in diameters) in a closed
// vertical gas pipe of `length` at inlet `velocity`, Table 1's damping and
// friction, dt a 50th of the collision time fitted into fluid_dt; the
// particles come as a list, so the caller's scene places nothing itself.
inline SceneParams vertical_bed_scene(double length, double velocity, int count, double spacing,
                                      std::uint64_t seed = 1) {
  SceneParams s = gas_scene();
  s.pipe.orientation = Orientation::vertical;
  s.pipe.length = length;
  s.pipe.ends = Ends::closed;
  s.gravity[0] = -9.81;
  s.gravity[1] = 0;
  s.gas.velocity = velocity;
  s.contact.damping = 0.35;
  s.contact.friction = 0.3;
  s.wall = s.contact;
  s.time.dt = s.time.fluid_dt / std::ceil(s.time.fluid_dt / (stability_figures(s).collision_time / 50));
  s.particles.init = InitKind::block;
  s.particles.count = count;
  s.particles.spacing = spacing;
  s.particles.seed = seed;
  const auto start = place_particles(s);
  s.particles.init = InitKind::list;
  set_particles(s, start);
  return s;
}

}  // namespace pneumap::test
