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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/gas/gas_solver.hpp"

namespace pneumap::test {
namespace {

const char* const kGhiaFile = PNEUMAP_SOURCE_DIR "/docs/reference/ghia-1982-re100.csv";

struct GhiaPoint {
  bool u_line;   // u at x = 0.5 (coord is y), or v at y = 0.5 (coord is x)
  double coord;
  double velocity;
};

std::vector<GhiaPoint> read_ghia() {
  std::vector<GhiaPoint> points;
  std::ifstream in(kGhiaFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("line,", 0) == 0) continue;
    std::stringstream fields(line);
    std::string name, coord, velocity;
    std::getline(fields, name, ',');
    std::getline(fields, coord, ',');
    std::getline(fields, velocity, ',');
    const double c = std::stod(coord);
    if (c <= 0.0 || c >= 1.0) continue;  // the walls: no slip holds there by construction
    points.push_back({name == "u_at_x0.5", c, std::stod(velocity)});
  }
  return points;
}

// Largest |velocity - Ghia| over the points, steady state on an n x n grid.
double error_against_ghia(int n, const std::vector<GhiaPoint>& ghia) {
  GasGrid g;
  g.nx = g.ny = n;
  g.h = 1.0 / n;
  g.thickness = 1.0;
  GasSettings s;
  s.boundary = GasBoundary::lid_driven_cavity;
  s.density = 1.0;
  s.viscosity = 0.01;
  s.lid_velocity = 1.0;
  // A steady problem at large dt: strong velocity relaxation is safe, the
  // pressure needs a light hand (Patankar's guidance, measured quickest).
  s.relax_velocity = 0.9;
  s.relax_pressure = 0.1;
  s.tolerance = 1e-8;  // velocities settle to ~1e-6 U, far below the 0.02
  s.max_iterations = 20000;
  GasSolver gas(g, s);
  gas.start_uniform();
  // dt = 100 is 100 lid transits and the viscous time L^2 rho / mu: each
  // step is nearly the steady solve; march until a step changes nothing.
  std::vector<double> before;
  for (int k = 0; k < 20; ++k) {
    before = gas.u;
    const GasStepReport r = gas.step(100.0);
    EXPECT_TRUE(r.converged && r.finite) << n << " x " << n << ", step " << k;
    double change = 0;
    for (std::size_t f = 0; f < before.size(); ++f) change = std::max(change, std::abs(gas.u[f] - before[f]));
    if (change < 1e-7) break;
  }
  double worst = 0;
  for (const GhiaPoint& q : ghia) {
    double ux, uy;
    if (q.u_line) {
      gas.velocity_at(0.5, q.coord, ux, uy);
      worst = std::max(worst, std::abs(ux - q.velocity));
    } else {
      gas.velocity_at(q.coord, 0.5, ux, uy);
      worst = std::max(worst, std::abs(uy - q.velocity));
    }
  }
  // Closed box: nothing flows in or out, and the discrete continuity holds
  // to round-off in every cell.
  EXPECT_EQ(gas.inflow_rate(), 0.0);
  EXPECT_LT(gas.mass_imbalance(), 1e-12);
  return worst;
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
