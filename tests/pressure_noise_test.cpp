// The pressure noise (engine/simulation.hpp's GasWatch): the statistics
// themselves, that the watch sees every fluid step's drop, and what the
// porosity kernel does to it on a small fluidised bed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/initial.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

// Drops 1, 2, 3, 4 Pa over equal steps: mean 2.5, population variance
// 1.25; the same drops over steps of 1, 1, 1, 3 ms (fluid_dt: auto) weigh
// by length (mean and mean square written out below).
// 1e-12: a few squares of order 10.
TEST(PressureNoise, MeanAndStandardDeviationOfTheSteps) {
  GasWatch g;
  EXPECT_EQ(g.pressure_drop_mean(), 0.0);
  EXPECT_EQ(g.pressure_noise(), 0.0);
  const auto add = [](GasWatch& w, double drop, double dt) {
    ++w.fluid_steps;
    w.pressure_drop_integral += drop * dt;
    w.pressure_drop_square_integral += drop * drop * dt;
    w.fluid_time += dt;
  };
  for (double drop : {1.0, 2.0, 3.0, 4.0}) add(g, drop, 1e-3);
  EXPECT_NEAR(g.pressure_drop_mean(), 2.5, 1e-12);
  EXPECT_NEAR(g.pressure_noise(), std::sqrt(1.25), 1e-12);
  GasWatch uneven;
  const double drops[] = {1.0, 2.0, 3.0, 4.0}, steps[] = {1e-3, 1e-3, 1e-3, 3e-3};
  for (int k = 0; k < 4; ++k) add(uneven, drops[k], steps[k]);
  const double mean = (1 + 2 + 3 + 4 * 3) / 6.0, square = (1 + 4 + 9 + 16 * 3) / 6.0;
  EXPECT_NEAR(uneven.pressure_drop_mean(), mean, 1e-12);
  EXPECT_NEAR(uneven.pressure_noise(), std::sqrt(square - mean * mean), 1e-12);
}

struct Noise {
  double mean = 0, noise = 0;        // the watch's
  double own_mean = 0, own_noise = 0; // from the drops read here, step by step
  long steps = 0;
};

// A small bed: `count` particles settle in a closed vertical pipe 0.3 m
// long for 0.1 s, then gas at 2 m/s (2.3 times the minimum fluidisation
// velocity) lifts them for `gas_time` seconds.
Noise small_bed(PorosityKernel kernel, int count, double gas_time, int seed) {
  SceneParams s = vertical_bed_scene(0.3, 2.0, count, 1.1, seed);
  s.gas.start = 0.1;
  s.gas.porosity = kernel;
  s.gas.pressure_gradient_force = true;
  Simulation sim(s, s.particles.list);
  Noise n;
  if (!sim.advance_to(s.gas.start)) {
    ADD_FAILURE() << sim.watch().reason;
    return n;
  }
  double sum = 0, square = 0;
  while (sim.time() < s.gas.start + gas_time - 0.5 * sim.dt()) {
    // One fluid step at the start of each fluid_dt: its drop stays put
    // through the sub-steps that follow.
    if (!sim.advance_to(sim.time() + s.time.fluid_dt)) {
      ADD_FAILURE() << sim.watch().reason;
      return n;
    }
    const double drop = sim.gas()->pressure_drop();
    sum += drop;
    square += drop * drop;
    ++n.steps;
  }
  n.mean = sim.gas_watch().pressure_drop_mean();
  n.noise = sim.gas_watch().pressure_noise();
  n.own_mean = sum / n.steps;
  n.own_noise = std::sqrt(square / n.steps - n.own_mean * n.own_mean);
  EXPECT_EQ(sim.gas_watch().fluid_steps, n.steps);
  return n;
}

// The watch's figures are the statistics of the drops each fluid step
// leaves (1e-9 relative: the same sums, rounded apart at most), and the smooth
// kernel cuts the noise. Measured on this bed over seeds 1 to 8 (200
// particles, 0.2 s of gas): smooth / paper_3x3 = 0.63 to 0.76, mean 0.69,
// standard deviation 0.05; 0.9 is above the worst seed by three standard
// deviations. The means differ less (paper_3x3 186-198 Pa, smooth 174-186
// Pa, of W/A = 226 Pa: in 0.2 s the bed is still rising).
TEST(PressureNoise, SmoothKernelQuietsAFluidisedBed) {
  const Noise paper = small_bed(PorosityKernel::paper_3x3, 200, 0.2, 1);
  const Noise smooth = small_bed(PorosityKernel::smooth, 200, 0.2, 1);
  std::printf("small fluidised bed: paper_3x3 mean %.1f Pa, noise %.1f Pa; smooth mean %.1f Pa, noise %.1f Pa\n",
              paper.mean, paper.noise, smooth.mean, smooth.noise);
  for (const Noise& n : {paper, smooth}) {
    EXPECT_NEAR(n.mean, n.own_mean, 1e-9 * std::abs(n.own_mean));
    EXPECT_NEAR(n.noise, n.own_noise, 1e-9 * n.own_noise);
  }
  EXPECT_LT(smooth.noise, 0.9 * paper.noise);
}

}  // namespace
}  // namespace pneumap::test
