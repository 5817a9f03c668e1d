// The lid-driven square cavity at Re = 100 (U = 1, side 1, rho = 1,
// mu = 0.01) through the public API, marched by implicit steps to steady
// state, against Ghia, Ghia & Shin (1982), Tables I and II: u along the
// vertical centre line x = 0.5 and v along the horizontal one y = 0.5
// (docs/reference/ghia-1982-re100.csv), at every tabulated point inside
// the cavity, the solver's field read with velocity_at.
//
// Measured (largest |error| over both lines, in U; 128 x 128 is a 1-minute
// run, not part of the test):
//   16 x 16: 0.0433   32 x 32: 0.0212   64 x 64: 0.0106   128 x 128: 0.0071
// 64 x 64 is the coarsest grid the requirement allows and meets 0.02 with
// room; 32 x 32 would not. First-order upwind's truncation error is
// O(h) (its numerical viscosity |u| h / 2), and it dominates the O(h^2)
// of central diffusion, of interpolation and of Ghia's own second-order
// 129 x 129 solution (about 1e-3 U, a tenth of ours at 64): the error
// halves with h, rate 1.03 and 1.00 over 16-32-64. From 64 to 128 it
// drops to 0.6: our error there (0.007, on v near the downstream wall,
// x = 0.91-0.95) meets the few 1e-3 by which Ghia's tabulated v there
// differs from the limit our own grids converge to, so the rate is
// measured where the comparison still sees our own error.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

#include "gas_cavity.hpp"

namespace pneumap::test {
namespace {

// Largest |velocity - Ghia| over the points, steady state on an n x n grid.
double error_against_ghia(int n, const std::vector<GhiaPoint>& ghia) {
  GasSolver gas(cavity_grid(n), steady_cavity_settings());
  march_to_steady(gas);
  // Closed box: nothing flows in or out, and the discrete continuity holds
  // to round-off in every cell.
  EXPECT_EQ(gas.inflow_rate(), 0.0);
  EXPECT_LT(gas.mass_imbalance(), 1e-12);
  return largest_ghia_error(gas, ghia);
}

class GasCavity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::ifstream(kGhiaFile)) return;
    ghia_ = read_ghia();
    for (int n : {16, 32, 64}) error_[n] = error_against_ghia(n, ghia_);
    std::printf("cavity Re 100, largest |error| against Ghia: 16: %.4f  32: %.4f  64: %.4f\n", error_[16],
                error_[32], error_[64]);
  }
  void SetUp() override {
    // The reference table is part of the repository: without it the
    // solver is unchecked, which is a failure, not a skip.
    if (ghia_.empty()) FAIL() << "Ghia data not found or empty at " << kGhiaFile;
  }
  static std::vector<GhiaPoint> ghia_;
  static std::map<int, double> error_;
};
std::vector<GhiaPoint> GasCavity::ghia_;
std::map<int, double> GasCavity::error_;

// 0.02 U, the requirement: at 64 x 64 the measured 0.011 is the scheme's
// own first-order error; an error in the convection or the lid's wall
// term is several times larger.
TEST_F(GasCavity, CentreLinesMatchGhiaAt64) {
  ASSERT_EQ(ghia_.size(), 30u);
  EXPECT_LT(error_[64], 0.02);
}

// MFEM-style: the measured rate over successive halvings exceeds the
// expected order less a tolerance. Expected 1 (first-order upwind, see
// the top of the file); 0.2 allows the O(h^2) terms their share on grids
// this coarse (measured 1.03 and 1.00). A scheme of order 1/2, or one
// whose error stalls, fails.
TEST_F(GasCavity, ErrorFallsAtFirstOrder) {
  const double expected = 1.0, tolerance = 0.2;
  const double rate_coarse = std::log2(error_[16] / error_[32]);
  const double rate_fine = std::log2(error_[32] / error_[64]);
  std::printf("cavity convergence rate: 16-32 %.3f, 32-64 %.3f\n", rate_coarse, rate_fine);
  EXPECT_GT(rate_coarse, expected - tolerance);
  EXPECT_GT(rate_fine, expected - tolerance);
}

}  // namespace
}  // namespace pneumap::test
