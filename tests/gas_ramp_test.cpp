// gas.ramp: the inlet rises linearly from 0 to gas.velocity over the ramp,
// and the incompressible gas carries each moment's inflow through the pipe.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene_file_fixture.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

TEST(GasRamp, TheInletRisesLinearlyThenHolds) {
  SceneParams s = gas_scene();
  s.gas.velocity = 10.0;
  s.gas.ramp = 0.01;
  s.time.fluid_dt = 5e-4;
  set_particles(s, {{0.1, 0.02, 0, 0, 0}});
  Simulation sim(s, s.particles.list);
  const GasGrid& g = sim.gas()->grid();
  for (double t : {0.0025, 0.005, 0.0075, 0.015}) {
    ASSERT_TRUE(sim.advance_to(t)) << sim.watch().reason;
    // The last fluid step ended at most one fluid step (and a DEM step) before t.
    const double expected = 10.0 * std::min(1.0, t / 0.01);
    const double inlet = sim.gas()->u[g.u_face(0, 5)];
    std::printf("t %.4f s: inlet %.4f m/s (ramp %.4f)\n", t, inlet, expected);
    EXPECT_NEAR(inlet, expected, 10.0 * (s.time.fluid_dt + s.time.dt) / 0.01 + 1e-12);
    EXPECT_EQ(inlet, sim.gas()->inlet_velocity_now());
    // What comes in goes out (the particle barely changes the porosity):
    // the outlet faces carry the inlet's flow to the solver's tolerance.
    double in = 0, out = 0;
    for (int j = 0; j < g.ny; ++j) {
      in += sim.gas()->u[g.u_face(0, j)];
      out += sim.gas()->u[g.u_face(g.nx, j)];
    }
    EXPECT_NEAR(out, in, 1e-3 * std::max(in, 1.0));
  }
}

TEST(GasRamp, WithoutARampTheGasStartsAtFullSpeed) {
  SceneParams s = gas_scene();
  s.gas.velocity = 10.0;
  set_particles(s, {{0.1, 0.02, 0, 0, 0}});
  Simulation sim(s, s.particles.list);
  ASSERT_TRUE(sim.advance_to(1e-3));
  EXPECT_EQ(sim.gas()->u[sim.gas()->grid().u_face(0, 3)], 10.0);
}

constexpr const char* base = "pipe:\n  orientation: horizontal\nparticles:\n  count: 100\n";

TEST_F(SceneFile, GasRampIsReadInSecondsAndNotNegative) {
  EXPECT_EQ(load(std::string(base) + "gas:\n  velocity: 10\n").gas.ramp, 0.0);
  EXPECT_DOUBLE_EQ(load(std::string(base) + "gas:\n  ramp: 0.05\n").gas.ramp, 0.05);
  EXPECT_EQ(error_on(std::string(base) + "gas:\n  ramp: -1\n", "gas.ramp").line, 6);
}

}  // namespace
}  // namespace pneumap::test
