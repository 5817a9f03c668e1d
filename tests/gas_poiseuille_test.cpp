// Plane Poiseuille flow through the gas solver: a channel of width D,
// 10 cells across, long enough (10 D) at Re = rho U D / mu = 10 to develop
// fully (entrance length about D), marched to steady state from the
// uniform start. What is compared, where the flow has developed (x = 7 D
// for the profile, 5 D to 8 D for the gradient):
//   - the u faces of one column against u(y) = 6 U (y/D)(1 - y/D) at their
//     heights y = (j + 1/2) h, the parabola of mean velocity U; the error
//     is taken relative to its centre-line value 1.5 U;
//   - the pressure gradient from the cell-centre pressures against
//     -12 mu U / D^2.
// The discrete answer is the parabola whose face values, not whose
// integral, have mean U (the mass flux is their midpoint sum): it lies
// (h/D)^2 / 2 = 0.5 % below the exact one in both figures. 1 % leaves
// that and nothing a wrong term could hide in: a missing eps anywhere is
// 40-67 %, a one-sided wall gradient 2 %.
//
// With porosity: the volume-averaged equations (16)-(17) at uniform eps
// give, for the interstitial velocity u,
//   0 = -eps dP/dx + mu eps u''  ->  u'' = (1/mu) dP/dx,
// the same parabola and the same pressure gradient for the same
// interstitial mean U; what changes is the mass flow, rho eps U D (the
// superficial mean is eps U). Leaving eps out of grad P would give
// 12 mu eps U / D^2, out of the viscous term 12 mu U / (eps D^2), out of
// the inflow a mean of U / eps: each far outside 1 %.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/gas/gas_solver.hpp"

namespace pneumap::test {
namespace {

constexpr int kCells = 10;     // across the channel
constexpr double kD = 1.0;     // m
constexpr double kU = 1.0;     // m/s, mean interstitial velocity at the inlet
constexpr double kMu = 0.1;    // Pa s
constexpr double kRho = 1.0;   // kg/m^3: Re = 10

struct Channel {
  double eps = 1.0;
  double drag_x = 0;          // N/m^3, uniform
  double drag_coefficient = 0;  // N s/m^4, uniform
  double gravity[2] = {0, 0};
};

GasSolver developed(const Channel& c) {
  GasGrid g;
  g.ny = kCells;
  g.h = kD / kCells;
  g.nx = 10 * kCells;
  g.thickness = 0.01;
  GasSettings s;
  s.density = kRho;
  s.viscosity = kMu;
  s.inlet_velocity = kU;
  s.gravity[0] = c.gravity[0];
  s.gravity[1] = c.gravity[1];
  s.tolerance = 1e-10;  // solver error far below the 0.5 % of the discretisation
  s.max_iterations = 5000;
  GasSolver gas(g, s);
  std::fill(gas.porosity.begin(), gas.porosity.end(), c.eps);
  std::fill(gas.drag_x.begin(), gas.drag_x.end(), c.drag_x);
  std::fill(gas.drag_coefficient.begin(), gas.drag_coefficient.end(), c.drag_coefficient);
  gas.start_uniform();
  // Implicit steps of 20 s, twice the viscous time D^2 rho / mu and the
  // transit time 10 D / U, until a step changes no velocity by 1e-10 U.
  std::vector<double> before;
  for (int n = 0; n < 50; ++n) {
    before = gas.u;
    const GasStepReport r = gas.step(20.0);
    EXPECT_TRUE(r.converged) << "step " << n;
    double change = 0;
    for (std::size_t f = 0; f < before.size(); ++f) change = std::max(change, std::abs(gas.u[f] - before[f]));
    if (change < 1e-10 * kU) break;
  }
  return gas;
}

// Largest |u - parabola| / (1.5 U) over the column of u faces at x = 7 D.
double profile_error(const GasSolver& gas) {
  const GasGrid& g = gas.grid();
  const int i = 7 * kCells;
  double worst = 0;
  for (int j = 0; j < g.ny; ++j) {
    const double y = (j + 0.5) * g.h;
    const double exact = 6.0 * kU * (y / kD) * (1.0 - y / kD);
    worst = std::max(worst, std::abs(gas.u[g.u_face(i, j)] - exact) / (1.5 * kU));
  }
  return worst;
}

// dP/dx from the cell centres 5 D and 8 D downstream, on each row; the
// rows agree in developed flow, the middle one is returned.
double pressure_gradient(const GasSolver& gas) {
  const GasGrid& g = gas.grid();
  const int i1 = 5 * kCells, i2 = 8 * kCells, j = g.ny / 2;
  return (gas.p[g.cell(i2, j)] - gas.p[g.cell(i1, j)]) / ((i2 - i1) * g.h);
}

constexpr double kPoiseuilleGradient = -12.0 * kMu * kU / (kD * kD);

TEST(GasPoiseuille, ParabolaAndPressureGradient) {
  const GasSolver gas = developed({});
  const double err = profile_error(gas), grad = pressure_gradient(gas);
  std::printf("eps 1: profile error %.3e of 1.5 U, dP/dx %.6f vs %.6f (ratio %.5f)\n", err, grad,
              kPoiseuilleGradient, grad / kPoiseuilleGradient);
  EXPECT_LT(err, 0.01);
  EXPECT_NEAR(grad / kPoiseuilleGradient, 1.0, 0.01);
}

TEST(GasPoiseuille, UniformPorosityKeepsTheInterstitialAnswer) {
  const double eps = 0.6;
  const GasSolver gas = developed({.eps = eps});
  const double err = profile_error(gas), grad = pressure_gradient(gas);
  std::printf("eps 0.6: profile error %.3e of 1.5 U, dP/dx %.6f vs %.6f (ratio %.5f)\n", err, grad,
              kPoiseuilleGradient, grad / kPoiseuilleGradient);
  EXPECT_LT(err, 0.01);
  EXPECT_NEAR(grad / kPoiseuilleGradient, 1.0, 0.01);
  // The mass flow through the developed section is rho eps U D per unit
  // depth: the superficial velocity is eps U. Continuity holds to round-off.
  const GasGrid& g = gas.grid();
  double flow = 0;
  for (int j = 0; j < g.ny; ++j) flow += kRho * eps * gas.u[g.u_face(7 * kCells, j)] * g.h;
  EXPECT_NEAR(flow / (kRho * eps * kU * kD), 1.0, 1e-9);
  EXPECT_NEAR(gas.inflow_rate(), kRho * eps * kU * kD * g.thickness, 1e-12);
}

// The interphase source: a uniform drag F on the particles (the gas feels
// -F) is balanced by pressure, 0 = -eps dP/dx + mu eps u'' - F, so
// dP/dx = -12 mu U / D^2 - F / eps and the profile stays the parabola.
// Here F / eps equals the friction gradient: a drag without the 1/eps
// (F instead of F / eps) or with the wrong sign misses by 20 % or more.
TEST(GasPoiseuille, DragIsAPressureDropOverPorosity) {
  const double eps = 0.6, F = -eps * kPoiseuilleGradient;  // F / eps = 12 mu U / D^2
  const GasSolver gas = developed({.eps = eps, .drag_x = F});
  const double expected = kPoiseuilleGradient - F / eps;
  const double err = profile_error(gas), grad = pressure_gradient(gas);
  std::printf("drag %.3f N/m^3: profile error %.3e, dP/dx %.6f vs %.6f (ratio %.5f)\n", F, err, grad, expected,
              grad / expected);
  EXPECT_LT(err, 0.01);
  EXPECT_NEAR(grad / expected, 1.0, 0.01);
}

// The semi-implicit drag term -K (u - u_sampled) vanishes once the flow
// is steady: the developed state is the explicit one. 1e-8 is the
// marching criterion's reach, far below any real effect of K (K = 5 would
// shift the gradient by K U / eps = 8 Pa/m if it acted on u itself).
TEST(GasPoiseuille, ImplicitDragCoefficientLeavesTheSteadyStateAlone) {
  const double eps = 0.6, F = 0.5;
  const GasSolver explicit_drag = developed({.eps = eps, .drag_x = F});
  const GasSolver implicit_drag = developed({.eps = eps, .drag_x = F, .drag_coefficient = 5.0});
  double du = 0, dp = 0;
  for (std::size_t f = 0; f < explicit_drag.u.size(); ++f)
    du = std::max(du, std::abs(explicit_drag.u[f] - implicit_drag.u[f]));
  for (std::size_t c = 0; c < explicit_drag.p.size(); ++c)
    dp = std::max(dp, std::abs(explicit_drag.p[c] - implicit_drag.p[c]));
  std::printf("implicit drag: max |du| %.3e m/s, max |dp| %.3e Pa\n", du, dp);
  EXPECT_LT(du, 1e-8 * kU);
  EXPECT_LT(dp, 1e-8 * std::abs(kPoiseuilleGradient) * 10 * kD);
}

// rho eps g: gravity along the channel adds rho g_x to dP/dx; across it,
// the pressure is hydrostatic, -eps dP/dy + rho eps g_y = 0 face by face,
// so dP/dy = rho g_y exactly (solver tolerance only: 1e-6), and the
// outlet's hydrostatic profile leaves the parabola undisturbed. Gravity
// weighted by eps on one side only (rho g against eps grad P) would give
// rho g / eps, 67 % off.
TEST(GasPoiseuille, GravityIsHydrostatic) {
  const double eps = 0.6, gx = -2.0, gy = -9.81;
  const GasSolver gas = developed({.eps = eps, .gravity = {gx, gy}});
  const GasGrid& g = gas.grid();
  const double err = profile_error(gas);
  const double friction = pressure_gradient(gas) - kRho * gx;
  double worst_dpdy = 0;
  for (int i = 5 * kCells; i <= 8 * kCells; ++i)
    for (int j = 0; j + 1 < g.ny; ++j) {
      const double dpdy = (gas.p[g.cell(i, j + 1)] - gas.p[g.cell(i, j)]) / g.h;
      worst_dpdy = std::max(worst_dpdy, std::abs(dpdy / (kRho * gy) - 1.0));
    }
  double dpdx, dpdy;
  gas.pressure_gradient_at(6.3 * kD, 0.37 * kD, dpdx, dpdy);
  std::printf("gravity: profile error %.3e, dP/dx - rho g_x %.6f vs %.6f, worst dP/dy / (rho g_y) - 1 %.2e, "
              "pressure_gradient_at (%.4f, %.4f)\n",
              err, friction, kPoiseuilleGradient, worst_dpdy, dpdx, dpdy);
  EXPECT_LT(err, 0.01);
  EXPECT_NEAR(friction / kPoiseuilleGradient, 1.0, 0.01);
  EXPECT_LT(worst_dpdy, 1e-6);
  EXPECT_NEAR(dpdy / (kRho * gy), 1.0, 1e-6);
  EXPECT_NEAR((dpdx - kRho * gx) / kPoiseuilleGradient, 1.0, 0.01);
}

// velocity_at interpolates bilinearly between the faces and the walls:
// at a face's own point it returns the face value, at the wall no slip,
// and across the developed section it follows the parabola to the
// discretisation's 0.5 % plus what straight lines between faces h apart
// miss of a parabola, h^2/8 |u''| = h^2/8 12 U/D^2 = 1.0 % of 1.5 U: 2 %.
TEST(GasPoiseuille, VelocityAtFollowsTheFaces) {
  const GasSolver gas = developed({});
  const GasGrid& g = gas.grid();
  const int i = 7 * kCells;
  double ux, uy;
  gas.velocity_at(i * g.h, 3.5 * g.h, ux, uy);
  EXPECT_DOUBLE_EQ(ux, gas.u[g.u_face(i, 3)]);
  gas.velocity_at(i * g.h, 0.0, ux, uy);
  EXPECT_DOUBLE_EQ(ux, 0.0);
  gas.velocity_at(i * g.h, kD, ux, uy);
  EXPECT_DOUBLE_EQ(ux, 0.0);
  double worst = 0;
  for (int k = 0; k <= 40; ++k) {
    const double y = kD * k / 40.0;
    gas.velocity_at(i * g.h + 0.3 * g.h, y, ux, uy);
    worst = std::max(worst, std::abs(ux - 6.0 * kU * y / kD * (1 - y / kD)) / (1.5 * kU));
    EXPECT_LT(std::abs(uy), 1e-6 * kU);
  }
  EXPECT_LT(worst, 0.02);
  double cx, cy;
  gas.cell_velocity(i, 4, cx, cy);
  EXPECT_DOUBLE_EQ(cx, 0.5 * (gas.u[g.u_face(i, 4)] + gas.u[g.u_face(i + 1, 4)]));
}

}  // namespace
}  // namespace pneumap::test
