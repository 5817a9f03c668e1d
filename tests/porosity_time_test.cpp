// gas.porosity_time (engine/coupling/porosity_kernel.hpp): which moment's
// porosity a gas step takes as its new one. start: the particles' at the
// step's start (the gas then sees the solid one fluid step late); end:
// the particles moved on by v fluid_dt, where the step's end finds them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cli_support.hpp"
#include "coupling_fixture.hpp"
#include "engine/coupling/coupling.hpp"
#include "engine/simulation.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {
namespace {

using test::CouplingFixture;
using test::particles_at;

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t c = 0; c < a.size(); ++c) worst = std::max(worst, std::abs(a[c] - b[c]));
  return worst;
}

// The coupling alone: with `end` the gas receives the porosity of the
// particles moved on by `ahead` (one across the periodic end at x = L, one
// driven into the wall y = 0, which stays inside the pipe), the drag law
// keeps the start's, and the particles do not move; with `start` the gas
// receives the start's. The moved copy is made here by hand, the same
// arithmetic: equal to the bit (EXPECT_DOUBLE_EQ's 4 ulps).
TEST(PorosityTime, EndGivesTheGasTheParticlesMovedOnByTheStep) {
  CouplingFixture f;
  f.params.porosity = PorosityKernel::smooth;
  const double L = f.grid.nx * f.grid.h, W = f.grid.ny * f.grid.h, ahead = 2e-3;
  const std::vector<std::pair<double, double>> at = {{0.05, 0.02}, {0.0985, 0.01}, {0.03, 0.0016}, {0.07, 0.03}};
  const std::vector<std::pair<double, double>> velocity = {{3.0, 1.0}, {2.0, 0.0}, {0.5, -1.0}, {-4.0, 2.5}};
  Particles p = particles_at(at);
  p.enable_gas();
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx[k] = velocity[k].first;
    p.vy[k] = velocity[k].second;
  }
  std::vector<std::pair<double, double>> moved;
  for (std::size_t k = 0; k < p.size(); ++k) {
    double x = p.x[k] + p.vx[k] * ahead;
    x -= L * std::floor(x / L);
    moved.emplace_back(std::clamp(x, 0.0, std::nextafter(L, 0.0)),
                       std::clamp(p.y[k] + p.vy[k] * ahead, 0.0, std::nextafter(W, 0.0)));
  }
  ASSERT_LT(moved[1].first, 0.01);  // crossed the end
  ASSERT_EQ(moved[2].second, 0.0);  // held at the wall
  const Particles q = particles_at(moved);

  for (PorosityTime when : {PorosityTime::start, PorosityTime::end}) {
    SCOPED_TRACE(name_of(porosity_time_names, when));
    f.params.porosity_time = when;
    Coupling c(f.grid, f.params);
    GasSettings s;
    s.inlet_velocity = 5.0;
    GasSolver gas(f.grid, s);
    gas.start_uniform();
    c.update_porosity(p, true);
    c.prepare_drag(p, gas);
    c.feed_gas(p, gas, ahead);
    std::vector<double> solid_now, eps_now, solid_moved, eps_moved;
    c.compute_porosity(p, true, solid_now, eps_now);
    c.compute_porosity(q, true, solid_moved, eps_moved);
    ASSERT_GT(largest_difference(eps_now, eps_moved), 0.05);  // the step moves the solid
    const std::vector<double>& expected = when == PorosityTime::end ? eps_moved : eps_now;
    for (std::size_t cell = 0; cell < expected.size(); ++cell) EXPECT_DOUBLE_EQ(gas.porosity[cell], expected[cell]) << cell;
    EXPECT_EQ(largest_difference(c.porosity(), eps_now), 0.0);  // what the drag law sees
    EXPECT_EQ(p.x[1], at[1].first);
  }
}

// In a run: particles far heavier than the gas can move (density 1e7, no
// gravity, none touching) cross the pipe at constant velocity. At the end
// of each fluid step the gas's porosity is that of the particles where
// they then are: with `end` to the change their velocities took from the
// drag over the step (3e-11 measured, 1e-6 asserted); with `start` it is
// the porosity of a step before, off by v fluid_dt (0.2 mm, 0.05 of a
// cell, at 2 m/s) of the porosity's slope (3.4e-3 measured, above 1e-3
// required), so the test would catch `end` reverting to `start`.
TEST(PorosityTime, TheGasSeesTheSolidWhereTheStepsEndFindsIt) {
  const char* scene = R"(
gravity: [0.0, 0.0]
pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}
particles:
  density: 1.0e7
  init: list
  list:
    - [0.030, 0.012, 1.0, 0.3, 0.0]
    - [0.055, 0.020, 2.0, -0.2, 0.0]
    - [0.090, 0.028, -1.5, 0.1, 0.0]
    - [0.150, 0.016, 0.8, 0.0, 0.0]
gas: {velocity: 2.0, start: 0.0, porosity: smooth}
time: {duration: 0.01, dt: 1.0e-5, fluid_dt: 1.0e-4}
output: {every: 0.01, frames: false}
)";
  for (const char* when : {"start", "end"}) {
    SCOPED_TRACE(when);
    YAML::Node root = YAML::Load(scene);
    root["gas"]["porosity_time"] = when;
    const SceneParams s = scene_from_yaml(root, "porosity_time_test", "");
    Simulation sim(s, s.particles.list);
    double worst = 0;
    for (int n = 1; n <= 20; ++n) {  // the end of fluid step n: 10 DEM steps each
      ASSERT_TRUE(sim.advance_to(n * 1.0e-4)) << sim.watch().reason;
      std::vector<double> solid, eps;
      sim.coupling()->compute_porosity(sim.particles(), true, solid, eps);
      worst = std::max(worst, largest_difference(sim.gas()->porosity, eps));
    }
    std::printf("porosity_time %s: largest |eps_gas - eps_particles| at a step's end %.3g\n", when, worst);
    if (std::string(when) == "end")
      EXPECT_LT(worst, 1e-6);
    else
      EXPECT_GT(worst, 1e-3);
  }
}

// The key reaches the run and is said: `check` prints the choice, and
// summary.json's models name it; the default is end.
TEST(PorosityTime, SceneKeyIsPrintedAndReported) {
  test::TempDir dir;
  const std::string base = "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: 10\ntime:\n"
                           "  duration: 0.001\noutput:\n  every: 0.001\ngas:\n  velocity: 5\n  start: 0\n";
  for (const char* when : {"", "start", "end"}) {
    SCOPED_TRACE(when);
    const std::string name = std::string("scene-") + (*when ? when : "default");
    const std::string scene =
        dir.write(name + ".yaml", base + (*when ? std::string("  porosity_time: ") + when + "\n" : std::string()));
    const std::string expected = *when ? when : "end";
    const test::Result check = dir.run("check " + test::shell_quote(scene));
    ASSERT_EQ(check.code, 0) << check.err;
    EXPECT_TRUE(test::contains(check.out, "porosity the gas step takes: " + expected + "\n")) << check.out;
    const test::Result sim = dir.run("sim " + test::shell_quote(scene) + " --out out-" + name);
    ASSERT_EQ(sim.code, 0) << sim.err;
    const test::Json summary = test::JsonParser(test::read_text(dir / ("out-" + name + "/summary.json"))).parse();
    const test::Json* reported = summary.get("models")->get("porosity_time");
    ASSERT_NE(reported, nullptr);
    EXPECT_EQ(reported->string, expected);
  }
}

}  // namespace
}  // namespace pneumap
