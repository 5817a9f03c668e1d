// Discrete continuity, eq. (16), through a transient: a pipe whose
// porosity field changes every fluid step (a dense blob, eps down to 0.4,
// that moves and breathes), with drag sources on the blob. After every
// step the largest cell imbalance
//   rho (eps - eps_old) h^2 t / dt + rho t h sum_faces(eps_f u_f n)
// is below 1e-8 of the inflow rate, both as the solver reports it
// (mass_imbalance) and as this test computes it from the public fields,
// with the documented face porosity (the average of the two cells beside
// a face, a boundary face its cell's). The pressure correction enforces
// it directly, so the solver leaves round-off only (~1e-15); 1e-8 is that
// with room, while the porosity change alone, if d(eps)/dt were left out,
// would be of order 1e-2 of the inflow in the blob's cells (checked too),
// and a flux with the wrong face porosity 1e-3 or more.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/gas/gas_solver.hpp"
#include "gas_grids.hpp"

namespace pneumap::test {
namespace {

// The largest |imbalance| (kg/s) from the fields alone.
double own_imbalance(const GasSolver& gas, const std::vector<double>& eps_old, double dt) {
  const GasGrid& g = gas.grid();
  const double rho = gas.settings().density, t = g.thickness, h = g.h;
  const auto& eps = gas.porosity;
  auto eps_u = [&](int i, int j) {  // face x = i h of row j
    if (i == 0) return eps[g.cell(0, j)];
    if (i == g.nx) return eps[g.cell(g.nx - 1, j)];
    return 0.5 * (eps[g.cell(i - 1, j)] + eps[g.cell(i, j)]);
  };
  auto eps_v = [&](int i, int j) {
    if (j == 0) return eps[g.cell(i, 0)];
    if (j == g.ny) return eps[g.cell(i, g.ny - 1)];
    return 0.5 * (eps[g.cell(i, j - 1)] + eps[g.cell(i, j)]);
  };
  double worst = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int c = g.cell(i, j);
      const double storage = rho * (eps[c] - eps_old[c]) * h * h * t / dt;
      const double out = rho * t * h *
                         (eps_u(i + 1, j) * gas.u[g.u_face(i + 1, j)] - eps_u(i, j) * gas.u[g.u_face(i, j)] +
                          eps_v(i, j + 1) * gas.v[g.v_face(i, j + 1)] - eps_v(i, j) * gas.v[g.v_face(i, j)]);
      worst = std::max(worst, std::abs(storage + out));
    }
  return worst;
}

TEST(GasContinuity, HeldAfterEveryStepOfATransient) {
  const GasGrid g = paper_pipe_grid(60);
  GasSettings s;  // air
  s.inlet_velocity = 10.0;
  s.gravity[1] = -9.81;
  GasSolver gas(g, s);
  const double dt = 1e-4;
  gas.start_uniform();

  std::vector<double> eps_old(gas.porosity.size(), 1.0);
  double largest_storage = 0, worst_reported = 0, worst_own = 0;
  for (int n = 0; n < 200; ++n) {
    const double time = n * dt;
    // The blob: centre drifting downstream at 5 m/s and across, radius
    // breathing; the first step starts from the uniform field, so the
    // solver's first step has no porosity history of its own to lean on.
    const double xc = 0.05 + 5.0 * time, yc = 0.02 + 0.008 * std::sin(300 * time);
    const double radius = 0.012 + 0.004 * std::sin(500 * time);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = (i + 0.5) * g.h, y = (j + 0.5) * g.h;
        const double r = std::hypot(x - xc, y - yc) / radius;
        const double solid = r < 1 ? 0.6 * (1 - r * r) : 0.0;
        const int c = g.cell(i, j);
        gas.porosity[c] = 1.0 - solid;
        const double beta = 2e4 * solid;  // N s/m^4: a packed bed's order
        double ux, uy;
        gas.cell_velocity(i, j, ux, uy);
        gas.drag_x[c] = beta * ux;
        gas.drag_y[c] = beta * uy;
        gas.drag_coefficient[c] = beta;
      }
    if (n == 0) eps_old = gas.porosity;  // the solver's rule for its first step
    for (int c = 0; c < static_cast<int>(eps_old.size()); ++c)
      largest_storage = std::max(largest_storage, s.density * std::abs(gas.porosity[c] - eps_old[c]) * g.h * g.h *
                                                      g.thickness / dt);
    const GasStepReport r = gas.step(dt);
    ASSERT_TRUE(r.converged && r.finite) << "step " << n;
    const double inflow = gas.inflow_rate();
    const double own = own_imbalance(gas, eps_old, dt);
    worst_reported = std::max(worst_reported, gas.mass_imbalance() / inflow);
    worst_own = std::max(worst_own, own / inflow);
    EXPECT_LT(gas.mass_imbalance(), 1e-8 * inflow) << "step " << n;
    EXPECT_LT(own, 1e-8 * inflow) << "step " << n;
    eps_old = gas.porosity;
  }
  std::printf("continuity over 200 steps: reported %.2e, recomputed %.2e of the inflow; "
              "the porosity change alone is up to %.2e of it\n",
              worst_reported, worst_own, largest_storage / gas.inflow_rate());
  EXPECT_GT(largest_storage, 1e-3 * gas.inflow_rate());  // the test has teeth
}

}  // namespace
}  // namespace pneumap::test
