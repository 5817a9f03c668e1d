// time.fluid_dt: auto (Simulation::adaptive_fluid_substeps): the fluid step
// follows a CFL target through the start-up jet, where a fixed step that
// suits the inlet velocity goes unstable; and the scene keys around it.

#include <gtest/gtest.h>

#include "engine/stability.hpp"

#include <cmath>
#include <string>

#include "engine/initial.hpp"
#include "engine/simulation.hpp"
#include "scene_file_fixture.hpp"

namespace pneumap::test {
namespace {

// 200 particles in the paper's horizontal pipe, stiffer than Table 1 so
// that the 60 m/s start-up jet's impacts stay within the contact law (at
// 5e3 N/m a 40 m/s impact overlaps half a diameter: a contact-law limit,
// which the run reports as such).
std::string jet_scene(const std::string& fluid_dt) {
  return "pipe: {orientation: horizontal, length: 1.0, diameter: 0.04}\n"
         "particles: {count: 200, init: block, spacing: 1.2}\n"
         "contact: {stiffness: 5.0e4}\n"
         "gas: {velocity: 60.0, start: 0.02, cell: 4.0e-3}\n"
         "time: {duration: 0.06, dt: auto, fluid_dt: " + fluid_dt + "}\n"
         "output: {every: 0.01}\n";
}

struct Ran {
  bool unstable;
  std::string reason;
  GasWatch gas;
};

Ran run(const SceneParams& s) {
  Simulation sim(s, place_particles(s));
  sim.advance_to(s.time.duration);
  return {sim.watch().unstable, sim.watch().reason, sim.gas_watch()};
}

// A fixed step that gives CFL 1.5 at the inlet velocity meets CFL > 2 in
// the jet and is stopped; auto keeps the largest CFL near its target and
// takes steps of different lengths through the run. The bound, 1.5 times
// the target: the first step starts at a quarter of the inlet's step and
// each grows by at most a fifth, with the gas's own acceleration
// extrapolated; without those (sizing each step by the last one's speed
// alone) the jet reached 1.86 times the target.
TEST_F(SceneFile, FluidDtAutoRidesTheStartUpJet) {
  const Ran fixed = run(load(jet_scene("1.0e-4")));
  EXPECT_TRUE(fixed.unstable);
  EXPECT_NE(fixed.reason.find("fluid CFL"), std::string::npos) << fixed.reason;

  const SceneParams s = load(jet_scene("auto"));
  ASSERT_TRUE(s.time.fluid_dt_auto);
  const Ran adaptive = run(s);
  std::printf("60 m/s jet, fluid_dt auto (CFL target %.2f): largest CFL %.3f, fluid dt %.3e .. %.3e s over %ld steps\n",
              s.time.fluid_cfl, adaptive.gas.max_cfl, adaptive.gas.min_fluid_dt, adaptive.gas.max_fluid_dt,
              adaptive.gas.fluid_steps);
  EXPECT_FALSE(adaptive.unstable) << adaptive.reason;
  EXPECT_LT(adaptive.gas.max_cfl, 1.5 * s.time.fluid_cfl);
  EXPECT_GT(adaptive.gas.max_fluid_dt, 1.5 * adaptive.gas.min_fluid_dt);
  // Each step is a whole number of DEM steps, and the steps add up to the time the gas flowed.
  EXPECT_NEAR(adaptive.gas.fluid_time, s.time.duration - s.gas.start, 0.02 * (s.time.duration - s.gas.start));
}

TEST_F(SceneFile, FluidDtAutoKeys) {
  const SceneParams s = load(jet_scene("auto"));
  EXPECT_DOUBLE_EQ(s.time.fluid_cfl, 0.5);
  // dt: auto divides the frame interval instead of a fluid step.
  const double frames = s.output.every / s.time.dt;
  EXPECT_NEAR(frames, std::round(frames), 1e-6 * frames);
  const std::string report = check_report("scene.yaml", s);
  EXPECT_NE(report.find("fluid dt: auto: CFL target 0.5"), std::string::npos) << report;

  const std::string base = "particles: {count: 10}\ngas: {velocity: 5}\ntime:\n";
  EXPECT_EQ(error_on(base + "  fluid_dt: 1.0e-4\n  fluid_cfl: 0.5\n", "time.fluid_cfl").line, 5);
  EXPECT_EQ(error_on(base + "  fluid_dt: auto\n  fluid_cfl: 2.0\n", "time.fluid_cfl").line, 5);
  EXPECT_EQ(error_on(base + "  fluid_dt: soon\n", "time.fluid_dt").line, 4);
  EXPECT_DOUBLE_EQ(load(base + "  fluid_dt: auto\n  fluid_cfl: 0.8\n").time.fluid_cfl, 0.8);
}

// dt: auto takes the collision time over time.steps_per_collision.
TEST_F(SceneFile, StepsPerCollisionSetsDtAuto) {
  const std::string base = "particles: {count: 10}\ntime:\n  duration: 0.1\n";
  const SceneParams twenty = load(base);  // the default
  const SceneParams fifty = load(base + "  steps_per_collision: 50\n");
  const SceneParams two_hundred = load(base + "  steps_per_collision: 200\n");
  const double tc = stability_figures(twenty).collision_time;
  EXPECT_NEAR(twenty.time.dt, tc / 20, 1e-3 * tc / 20);  // within the shortening that divides output.every
  EXPECT_NEAR(fifty.time.dt, tc / 50, 1e-3 * tc / 50);
  EXPECT_NEAR(two_hundred.time.dt, tc / 200, 1e-3 * tc / 200);
  EXPECT_NE(check_report("scene.yaml", two_hundred).find("collision time / 200"), std::string::npos);
  EXPECT_EQ(error_on(base + "  dt: 1.0e-6\n  steps_per_collision: 20\n", "time.steps_per_collision").line, 5);
  EXPECT_EQ(error_on(base + "  steps_per_collision: 0.5\n", "time.steps_per_collision").line, 4);
}

}  // namespace
}  // namespace pneumap::test
