// gas.drag_reaction (engine/coupling/drag_reaction.hpp): what the gas takes
// for the drag it exerts over a fluid step's DEM sub-steps. start: the
// drag of the step's moment, beta (u_new - v0); conserved: that, and at
// its next step what the particles' drag over the sub-steps differed by.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "engine/simulation.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {
namespace {

struct Exchange {
  double gained = 0;    // N s, the particles' momentum gain
  double received = 0;  // N s, the drag they felt, sum f dt over every sub-step
  double given = 0;     // N s, what the gas gave over its steps (GasWatch::window_drag_from_gas)
  double last_owed = 0; // N s, the last sub-steps' difference, not yet taken
};

// Light particles (5 kg/m^3: a drag response time of about 11 ms) at rest
// in gas at 2 m/s, apart, without gravity, far from the inlet's and the
// outlet's columns; 30 fluid steps of 2 ms, 100 DEM steps each. Over a
// step a particle's slip falls by a sixth, so the drag it feels over the
// sub-steps is well below the drag of the step's start, beta (u - v0).
Exchange accelerate(const char* reaction) {
  const char* scene = R"(
gravity: [0.0, 0.0]
pipe: {orientation: horizontal, length: 0.4, diameter: 0.04, ends: closed_until_gas}
particles:
  density: 5.0
  init: list
  list:
    - [0.100, 0.012, 0.0, 0.0, 0.0]
    - [0.120, 0.020, 0.0, 0.0, 0.0]
    - [0.140, 0.028, 0.0, 0.0, 0.0]
contact: {stiffness: 1.0}
gas: {velocity: 2.0, start: 0.0}
time: {duration: 1.0, dt: 2.0e-5, fluid_dt: 2.0e-3}
output: {every: 1.0, frames: false}
)";
  YAML::Node root = YAML::Load(scene);
  root["gas"]["drag_reaction"] = reaction;
  const SceneParams s = scene_from_yaml(root, "drag_reaction_test", "");
  Simulation sim(s, s.particles.list);
  Exchange e;
  double px0, py;
  sim.momentum(px0, py);
  const double steps = 30;
  if (!sim.advance_to(steps * s.time.fluid_dt)) {
    ADD_FAILURE() << sim.watch().reason;
    return e;
  }
  double px1;
  sim.momentum(px1, py);
  e.gained = px1 - px0;
  e.given = sim.gas_watch().window_drag_from_gas;
  e.received = sim.gas_watch().window_drag_to_particles;  // the sub-steps settled at fluid steps
  const Particles& p = sim.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    e.received += p.drag_x_sum[k] * s.time.dt;  // and the last step's
    e.last_owed += (p.drag_x_sum[k] - 100.0 * p.drag_x_start[k]) * s.time.dt;
  }
  return e;
}

// With `start` the gas gives the drag of each step's start for the whole
// step, 7.0 % more than the particles feel here; with `conserved` it gives
// what they felt but for the last step's difference, which its next step
// would take, to rounding (1e-9 asserted): the particles touch nothing and
// sit in no end column, so no half cell is left out, and the gas's change
// that the particles sample is what its equations took (the sampled
// change instead, bilinear, gives 1.3 % less here). What they felt is
// what they gained, but for the reported velocity's half step of the
// force's change at either end (F_0 dt / 2, 0.13 % here; 0.3 %
// asserted).
TEST(DragReaction, ConservedGivesTheGasWhatTheParticlesFelt) {
  const Exchange start = accelerate("start"), conserved = accelerate("conserved");
  std::printf("start: felt %.6g N s, given %.6g (%.2f %% more); conserved: felt %.6g, given %.6g, owed %.3g; "
              "gained %.6g\n",
              start.received, start.given, 100 * (start.given / start.received - 1), conserved.received,
              conserved.given, conserved.last_owed, conserved.gained);
  ASSERT_GT(start.received, 0);
  EXPECT_GT(start.given, 1.03 * start.received);
  EXPECT_NEAR(conserved.given + conserved.last_owed, conserved.received, 1e-9 * conserved.received);
  EXPECT_NEAR(conserved.gained, conserved.received, 0.003 * conserved.received);
}

}  // namespace
}  // namespace pneumap
