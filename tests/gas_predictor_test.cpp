// The pressure predictor (GasSettings::pressure_predictor): a step whose
// continuity source jumps, as it does when particles cross cell faces,
// converges in fewer outer iterations when its start is first projected
// onto that step's continuity, and to the same fields.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "engine/gas/gas_solver.hpp"
#include "gas_grids.hpp"

namespace pneumap::test {
namespace {

struct BedRun {
  long iterations = 0, predicted = 0;
  long predicted_settling = 0;  // of those, before the particles move
  int unconverged = 0;
  double drop = 0;
  std::vector<double> u, p;
};

// The paper's pipe at 10 m/s over a packed bed (eps 0.45, drag
// coefficient 2e4 N s/m^4, the particles at rest) in its lower three rows
// from x = 0.3 to 0.6 m. Each step four particles in its two lowest rows
// cross a face: as with eq. (19)'s kernel, a share of a particle's volume
// (a ninth: 0.029 of a cell's solid fraction for the 2.8 mm particle in
// the 4 mm x 4 mm x 2.8 mm cell) leaves two cells of one column for the
// same rows of the next.
BedRun run_bed(bool predictor) {
  const GasGrid g = paper_pipe_grid(250);
  GasSettings s;  // air
  s.inlet_velocity = 10.0;
  s.gravity[1] = -9.81;
  s.pressure_predictor = predictor;
  GasSolver gas(g, s);
  gas.start_uniform();
  constexpr double kBed = 2e4, kNinth = 0.029, kDt = 2e-5;
  const int first = 75, last = 150;  // the bed's columns
  for (int j = 0; j < 3; ++j)
    for (int i = first; i < last; ++i) gas.porosity[g.cell(i, j)] = 0.45;
  std::mt19937 crossings(7);
  std::uniform_int_distribution<int> column(first + 1, last - 3);
  BedRun r;
  for (int n = 0; n < 300; ++n) {
    if (n >= 100) {  // the flow set up first; then the particles move
      for (int k = 0; k < 4; ++k) {
        const int i = column(crossings), to = i + (k % 2 ? 1 : -1);
        const int row = static_cast<int>(crossings() % 2);  // the particle's centre row
        for (int j = row; j < row + 2; ++j) {
          gas.porosity[g.cell(i, j)] += kNinth;
          gas.porosity[g.cell(to, j)] -= kNinth;
        }
      }
    }
    for (int c = 0; c < g.nx * g.ny; ++c) {
      const bool bed = gas.porosity[c] < 1.0;
      gas.drag_coefficient[c] = bed ? kBed : 0.0;
      double ux, uy;
      gas.cell_velocity(c % g.nx, c / g.nx, ux, uy);
      gas.drag_x[c] = bed ? kBed * ux : 0.0;
      gas.drag_y[c] = bed ? kBed * uy : 0.0;
    }
    const GasStepReport rep = gas.step(kDt);
    if (n == 99) r.predicted_settling = gas.predicted_starts();
    if (n >= 100) {
      r.iterations += rep.iterations;
      r.unconverged += !rep.converged;
    }
  }
  r.predicted = gas.predicted_starts();
  r.drop = gas.pressure_drop();
  r.u = gas.u;
  r.p = gas.p;
  return r;
}

TEST(GasPredictor, JumpingContinuitySourceConvergesInFewerIterationsToTheSameFields) {
  const BedRun without = run_bed(false), with = run_bed(true);
  double du = 0, dp = 0, pmax = 0;
  for (std::size_t f = 0; f < with.u.size(); ++f) du = std::max(du, std::abs(with.u[f] - without.u[f]));
  for (std::size_t c = 0; c < with.p.size(); ++c) {
    dp = std::max(dp, std::abs(with.p[c] - without.p[c]));
    pmax = std::max(pmax, std::abs(without.p[c]));
  }
  std::printf("outer iterations over 200 steps: %ld without the predictor, %ld with; drop %.6g / %.6g Pa; "
              "largest difference u %.3g m/s, p %.3g Pa of %.3g\n",
              without.iterations, with.iterations, without.drop, with.drop, du, dp, pmax);
  EXPECT_EQ(without.predicted, 0);
  // The predictor runs where the start is far from continuity: in every
  // step whose porosity jumps, and not once the flow has set up over the
  // still bed (the first step has no factorisation to predict with).
  std::printf("predicted starts: %ld while the flow sets up (steps 1-99), %ld with the crossings (100-299)\n",
              with.predicted_settling, with.predicted - with.predicted_settling);
  EXPECT_EQ(with.predicted - with.predicted_settling, 200);
  EXPECT_EQ(with.predicted_settling, 0);
  EXPECT_EQ(without.unconverged, 0);
  EXPECT_EQ(with.unconverged, 0);
  // Fewer iterations: measured 1203 -> 1020 here, and a fifth fewer in
  // the paper's coupled cases (7.0 -> 5.6 a step); without the predictor
  // the two runs are the same and this fails.
  EXPECT_LT(with.iterations, 0.9 * without.iterations);
  // The same fields: both are the discrete solution to residuals of 1e-6
  // of the inlet's fluxes, so they may differ by about a millionth of the
  // flow's velocity and pressure (measured: 7e-9 m/s, 4e-7 Pa of 3270).
  EXPECT_LT(du, 1e-6 * 10.0);
  EXPECT_LT(dp, 1e-6 * pmax);
}

}  // namespace
}  // namespace pneumap::test
