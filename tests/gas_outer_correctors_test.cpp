// A fixed number of outer iterations per gas step (gas.outer_correctors,
// GasSettings::outer_correctors): what a step that stops after N PISO
// passes, whatever its residuals, still gets right.
//
// The flow is gas_time_scheme_test's: the Re = 100 lid-driven cavity on
// 32 x 32 cells started from rest, at t = 0.5, against the semi-discrete
// solution (implicit Euler at dt = 0.5 / 1024, each step iterated to
// 1e-11). A pass lags the convection's linearisation by one iterate and
// leaves the momentum residual it started from, which is O(dt) of the
// step's change: the pass's error per step is O(dt^2), so its error at a
// fixed time is O(dt), of the same order as implicit Euler's own.
//
// Measured 2026-12-22, the largest error at dt = T/16 .. T/128 (lid CFL 1
// to 0.125): iterated 8.35e-3, 4.18e-3, 2.07e-3, 1.00e-3; one pass
// 2.75e-2, 3.85e-3, 1.99e-3, 9.89e-4 (order 0.95, 1.01 over the last two
// halvings); two passes 1.11e-2, 4.16e-3, 2.06e-3, 1.00e-3.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cli_support.hpp"
#include "engine/gas/gas_solver.hpp"
#include "gas_cavity.hpp"

namespace pneumap::test {
namespace {

constexpr double kEnd = 0.5;
// The steps measured: dt = T/16 .. T/128, a lid CFL (U dt / h) of 1, 0.5,
// 0.25 and 0.125.
constexpr int kSteps[] = {16, 32, 64, 128};

// outer = 0: each step iterated to 1e-11 (far below its time error).
Fields cavity_at_end(int outer, int steps) {
  GasSettings s = cavity_settings();
  s.tolerance = 1e-11;
  s.max_iterations = 2000;
  s.outer_correctors = outer;
  GasSolver gas(cavity_grid(32), s);
  gas.start_uniform();
  const double dt = kEnd / steps;
  for (int k = 0; k < steps; ++k) {
    const GasStepReport r = gas.step(dt);
    EXPECT_TRUE(r.converged && r.finite) << "step " << k << " of " << steps;
    if (outer > 0) {
      EXPECT_EQ(r.iterations, outer) << "step " << k << " of " << steps;
    }
  }
  return {gas.u, gas.v};
}

std::vector<double> errors(int outer, const Fields& reference) {
  std::vector<double> e;
  for (int steps : kSteps) e.push_back(largest_difference(cavity_at_end(outer, steps), reference));
  std::printf("outer_correctors %d: largest error at dt = T/16..T/128: %.3e %.3e %.3e %.3e\n", outer, e[0], e[1],
              e[2], e[3]);
  return e;
}

// One pass keeps implicit Euler's first order: at least 0.9 over the last
// two halvings (a pass that lost the transient or the pressure would
// stall at its own error instead). Where the steps resolve the lid's
// transit (CFL 0.5 and below: the coupled runs' target is 0.25) its error
// is within 10 % of the iterated step's, and two passes' within 5 %. At a
// CFL of 1 one pass makes 3.3 times the iterated step's error and two
// passes 1.3 times: the lagged convection of a step that long is far from
// its end.
TEST(GasOuterCorrectors, PassesKeepEulersOrder) {
  const Fields reference = cavity_at_end(0, 2048);
  const std::vector<double> iterated = errors(0, reference);
  const std::vector<double> one = errors(1, reference);
  const std::vector<double> two = errors(2, reference);
  for (int k : {1, 2}) {
    const double order = std::log2(one[k] / one[k + 1]);
    std::printf("one pass, observed order from dt = T/%d: %.3f\n", kSteps[k], order);
    EXPECT_GE(order, 0.9);
  }
  for (std::size_t k = 1; k < one.size(); ++k) {
    EXPECT_LE(std::abs(one[k] - iterated[k]), 0.10 * iterated[k]) << "dt = T/" << kSteps[k];
    EXPECT_LE(std::abs(two[k] - iterated[k]), 0.05 * iterated[k]) << "dt = T/" << kSteps[k];
  }
}

// In the pipe with a bed whose porosity changes every step, a one-pass
// step still satisfies the discrete continuity to round-off: its last
// pressure correction is solved exactly, whatever the momentum residual.
TEST(GasOuterCorrectors, OnePassConservesMass) {
  GasGrid g;
  g.nx = 100;
  g.ny = 10;
  g.h = 4e-3;
  g.thickness = 2.8e-3;
  GasSettings s;
  s.inlet_velocity = 10.0;
  s.gravity[1] = -9.81;
  s.outer_correctors = 1;
  GasSolver gas(g, s);
  gas.start_uniform();
  const double dt = 1e-4;
  for (int n = 0; n < 200; ++n) {
    for (int j = 0; j < g.ny; ++j)  // a bed in the bottom rows, its front creeping at 0.5 m/s
      for (int i = 0; i < g.nx; ++i) {
        const double x = (i + 0.5) * g.h, front = 0.1 + 0.5 * n * dt;
        gas.porosity[g.cell(i, j)] = j < 3 && x < front ? 0.5 : 1.0;
      }
    const GasStepReport r = gas.step(dt);
    ASSERT_TRUE(r.converged && r.finite) << "step " << n;
    ASSERT_EQ(r.iterations, 1);
    // 1e-10 of the inflow: round-off of sums of fluxes of that size.
    EXPECT_LT(gas.mass_imbalance(), 1e-10 * gas.inflow_rate()) << "step " << n;
  }
}

// The scene key reaches the solver: a run with gas.outer_correctors: 1 (the
// default) takes one outer iteration a fluid step, one with auto iterates
// (more than one at a tolerance of 1e-8), and each says so in summary.json.
TEST(GasOuterCorrectors, SceneKeySetsThePassesAndIsReported) {
  TempDir dir;
  const std::string base =
      "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: 10\ntime:\n  duration: 0.002\n"
      "output:\n  every: 0.002\ngas:\n  velocity: 5\n  start: 0\n  tolerance: 1.0e-8\n";
  for (const char* passes : {"auto", "1"}) {
    SCOPED_TRACE(passes);
    const std::string scene = dir.write(std::string("scene-") + passes + ".yaml",
                                        base + "  outer_correctors: " + passes + "\n");
    const Result r = dir.run("sim " + shell_quote(scene) + " --out out-" + passes);
    ASSERT_EQ(r.code, 0) << r.err;
    const Json summary = JsonParser(read_text(dir / (std::string("out-") + passes + "/summary.json"))).parse();
    const Json* mean = summary.get("gas")->get("simple_iterations_mean");
    ASSERT_NE(mean, nullptr);
    const Json* reported = summary.get("models")->get("gas_outer_correctors");
    ASSERT_NE(reported, nullptr);
    if (std::string(passes) == "auto") {
      EXPECT_GT(mean->number, 1.0);
      EXPECT_EQ(reported->string, "auto");
    } else {
      EXPECT_EQ(mean->number, 1.0);
      EXPECT_EQ(reported->number, 1.0);
    }
  }
}

}  // namespace
}  // namespace pneumap::test
