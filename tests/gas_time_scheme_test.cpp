// The gas's time schemes (gas.time_scheme, engine/gas/gas_solver.hpp):
// their observed order in time on a flow that changes in time.
//
// The flow: the lid-driven cavity at Re = 100 (U = 1, side 1, rho = 1,
// mu = 0.01) on a 32 x 32 grid, started from rest, at t = 0.5 (half a lid
// transit, while the primary vortex is still forming). On a fixed grid
// the steps converge to the semi-discrete solution, the one the grid has
// at dt -> 0; it is not known in closed form, so the reference is the
// same scheme at dt = 0.5 / 1024, 16 times finer than the finest step
// measured (its own error a 16^p-th of that one's: 1/256 for BDF2). The
// error is the largest |u - u_ref| and |v - u_ref| over the faces, and the
// observed order log2 of the ratio of successive errors as dt halves
// (dt = 0.5 / 8, / 16, / 32, / 64). Each step is converged to 1e-11, so
// that the outer iterations' own error is far below the time error.
//
// Measured 2026-12-22: BDF2 2.20, 2.05, 2.00 over the three halvings
// (errors 2.8e-3 to 3.7e-5), implicit Euler 0.98, 1.01, 1.04 (1.6e-2 to
// 2.0e-3), BDF2 with steps alternating 1.2 dt / 0.8 dt 1.97.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/gas/gas_solver.hpp"
#include "gas_cavity.hpp"

namespace pneumap::test {
namespace {

constexpr double kEnd = 0.5;

// The cavity started from rest, each step converged far below its time error.
GasSolver started_cavity(GasTimeScheme scheme) {
  GasSettings s = cavity_settings();
  s.time_scheme = scheme;
  s.tolerance = 1e-11;
  s.max_iterations = 2000;
  GasSolver gas(cavity_grid(32), s);
  gas.start_uniform();
  return gas;
}

Fields cavity_at_end(GasTimeScheme scheme, int steps) {
  GasSolver gas = started_cavity(scheme);
  const double dt = kEnd / steps;
  for (int k = 0; k < steps; ++k) {
    const GasStepReport r = gas.step(dt);
    EXPECT_TRUE(r.converged && r.finite) << "step " << k << " of " << steps;
  }
  return {gas.u, gas.v};
}

// The observed orders over dt = T/8 -> T/16 -> T/32 -> T/64.
std::vector<double> observed_orders(GasTimeScheme scheme, const char* name) {
  const Fields reference = cavity_at_end(scheme, 1024);
  std::vector<double> error;
  for (int steps : {8, 16, 32, 64}) error.push_back(largest_difference(cavity_at_end(scheme, steps), reference));
  std::vector<double> order;
  for (std::size_t k = 1; k < error.size(); ++k) order.push_back(std::log2(error[k - 1] / error[k]));
  std::printf("%s: largest error at dt = T/8..T/64: %.3e %.3e %.3e %.3e; observed order %.3f %.3f %.3f\n", name,
              error[0], error[1], error[2], error[3], order[0], order[1], order[2]);
  return order;
}

// BDF2 is second order: at least 1.9 over each of the last two halvings
// (the first, from 8 steps, may still be short of the asymptote). Implicit
// Euler, or BDF2 with a weight wrong, gives about 1.
TEST(GasTimeScheme, Bdf2IsSecondOrder) {
  const std::vector<double> order = observed_orders(GasTimeScheme::bdf2, "bdf2");
  EXPECT_GE(order[1], 1.9);
  EXPECT_GE(order[2], 1.9);
}

// Implicit Euler is first order: 0.9 to 1.1 over the last two halvings.
// This also checks the measurement: a reference or error that hid the
// time error would show another order here.
TEST(GasTimeScheme, EulerIsFirstOrder) {
  const std::vector<double> order = observed_orders(GasTimeScheme::euler, "euler");
  for (int k : {1, 2}) {
    EXPECT_GT(order[k], 0.9);
    EXPECT_LT(order[k], 1.1);
  }
}

// A step that differs from the last: BDF2's variable-step weights. The
// steps alternate between 1.2 dt and 0.8 dt (so the same end time); a
// scheme that took the constant-step weights for them is first order.
TEST(GasTimeScheme, Bdf2KeepsItsOrderWhenTheStepChanges) {
  auto run = [](int pairs) {
    GasSolver gas = started_cavity(GasTimeScheme::bdf2);
    const double dt = kEnd / (2 * pairs);
    for (int k = 0; k < pairs; ++k) {
      EXPECT_TRUE(gas.step(1.2 * dt).converged);
      EXPECT_TRUE(gas.step(0.8 * dt).converged);
    }
    return Fields{gas.u, gas.v};
  };
  const Fields reference = cavity_at_end(GasTimeScheme::bdf2, 1024);
  const double coarse = largest_difference(run(16), reference);
  const double fine = largest_difference(run(32), reference);
  const double order = std::log2(coarse / fine);
  std::printf("bdf2, steps alternating 1.2 / 0.8: errors %.3e %.3e, observed order %.3f\n", coarse, fine, order);
  EXPECT_GE(order, 1.9);
}

}  // namespace
}  // namespace pneumap::test
