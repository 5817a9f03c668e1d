// The gas's convective face values (gas.convection, engine/gas/
// limited_linear.hpp and gas_solver.hpp).
//
// 1. The limited linear face value on its own, in the 1D advection
//    h dx_k/dt = F (x_{k-1} - x_k) + (the limited part's net inflow), F = 1,
//    on a periodic line (two ghost nodes each side), SSP-RK3 at a Courant
//    number of 0.4 (TVD for van Leer's limiter under forward Euler up to
//    0.5, and RK3 keeps it): its observed order on smooth profiles, and no
//    new extrema across a step.
// 2. In the gas solver: the lid-driven cavity at Re = 100 against Ghia,
//    Ghia & Shin (1982), as tests/gas_cavity_test.cpp does with upwind.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/gas/gas_solver.hpp"
#include "engine/gas/limited_linear.hpp"
#include "gas_cavity.hpp"

namespace pneumap::test {
namespace {

using Profile = double (*)(double);

// One period of advection at unit speed on [0, 1) in n cells; returns the
// nodes (cell centres) at t = 1, when the exact solution is the start.
// unlimited: the plain linear face value (central), for contrast.
std::vector<double> advect_one_period(Profile start, int n, bool limited, bool unlimited = false) {
  const double h = 1.0 / n, courant = 0.4, dt_target = courant * h;
  const int steps = static_cast<int>(std::ceil(1.0 / dt_target));
  const double dt = 1.0 / steps;
  const int g = 2, ni = n + 2 * g;
  std::vector<double> x(ni), out(ni), x1(ni), x2(ni);
  for (int k = 0; k < n; ++k) x[k + g] = start((k + 0.5) * h);
  auto ghosts = [&](std::vector<double>& y) {
    for (int k = 0; k < g; ++k) {
      y[k] = y[n + k];           // the two before the first are the last two
      y[n + g + k] = y[g + k];   // the two after the last are the first two
    }
  };
  auto rate = [&](std::vector<double>& y, std::vector<double>& dydt) {
    ghosts(y);
    std::fill(out.begin(), out.end(), 0.0);
    if (limited)
      gas_detail::limited_linear_sources(
          y.data(), ni, 1, [](int, int) { return 1.0; }, [](int, int) { return 0.0; }, out.data());
    if (unlimited)
      for (int k = 1; k + 1 < ni; ++k) {  // F (u_face - u_U) = (u_D - u_U) / 2 on every face
        const double extra = 0.5 * (y[k + 1] - y[k]);
        out[k] -= extra;
        out[k + 1] += extra;
      }
    dydt.assign(ni, 0.0);
    for (int k = g; k < n + g; ++k) dydt[k] = ((y[k - 1] - y[k]) + out[k]) / h;
  };
  std::vector<double> r(ni);
  for (int s = 0; s < steps; ++s) {  // Shu & Osher's SSP-RK3
    rate(x, r);
    for (int k = 0; k < ni; ++k) x1[k] = x[k] + dt * r[k];
    rate(x1, r);
    for (int k = 0; k < ni; ++k) x2[k] = 0.75 * x[k] + 0.25 * (x1[k] + dt * r[k]);
    rate(x2, r);
    for (int k = 0; k < ni; ++k) x[k] = x[k] / 3.0 + 2.0 / 3.0 * (x2[k] + dt * r[k]);
  }
  return std::vector<double>(x.begin() + g, x.begin() + g + n);
}

double l1_error(Profile exact, int n, bool limited) {
  const std::vector<double> x = advect_one_period(exact, n, limited);
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += std::abs(x[k] - exact((k + 0.5) / n));
  return sum / n;
}

double sine(double s) { return std::sin(2 * std::numbers::pi * s); }
// A front and its return, each about a tenth of the period wide (resolved
// by 5 cells at the coarsest grid), between two plateaus.
double smooth_front(double s) { return std::tanh(3 * std::sin(2 * std::numbers::pi * s)); }
double step(double s) { return s > 0.25 && s < 0.75 ? 1.0 : 0.0; }

std::vector<double> orders(Profile p, bool limited, const char* name) {
  std::vector<double> e, o;
  for (int n : {50, 100, 200, 400, 800}) e.push_back(l1_error(p, n, limited));
  for (std::size_t k = 1; k < e.size(); ++k) o.push_back(std::log2(e[k - 1] / e[k]));
  std::printf("%s %s: L1 error at 50..800 cells %.3e %.3e %.3e %.3e %.3e, observed order %.3f %.3f %.3f %.3f\n",
              limited ? "limited_linear" : "upwind", name, e[0], e[1], e[2], e[3], e[4], o[0], o[1], o[2], o[3]);
  return o;
}

// Second order on smooth profiles, once they are resolved: at least 1.8
// over the last two halvings (200 -> 400 -> 800 cells). The limiter clips
// each extremum to upwind over about a cell, which costs L1 less than 0.2
// of an order (measured 2.0 on both). The front is short of its asymptote
// at 50 cells (5 across it: 1.4 from 50 to 100). Upwind is first order
// there (at most 1.1), so the test tells the two apart.
TEST(LimitedLinear, SecondOrderOnSmoothProfiles) {
  for (Profile p : {&sine, &smooth_front}) {
    const std::vector<double> o = orders(p, true, p == &sine ? "sine" : "smooth front");
    EXPECT_GE(o[2], 1.8);
    EXPECT_GE(o[3], 1.8);
  }
  const std::vector<double> up = orders(&sine, false, "sine");
  EXPECT_LT(up[3], 1.1);
}

// Bounded: a step advected for one period keeps within [0, 1] (to
// round-off) where the unlimited linear value overshoots by far more.
TEST(LimitedLinear, NoNewExtremaAcrossAStep) {
  const std::vector<double> x = advect_one_period(&step, 200, true);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  std::printf("limited_linear step: min %.3e, max 1 + %.3e\n", *lo, *hi - 1.0);
  EXPECT_GE(*lo, -1e-12);
  EXPECT_LE(*hi, 1.0 + 1e-12);
  // The same run with the unlimited linear value: new extrema appear
  // (the contrast that shows the limiter is what keeps the bounds).
  const std::vector<double> c = advect_one_period(&step, 200, false, true);
  const auto [clo, chi] = std::minmax_element(c.begin(), c.end());
  std::printf("unlimited linear step: min %.3e, max 1 + %.3e\n", *clo, *chi - 1.0);
  EXPECT_GT(*chi - 1.0, 0.05);
}

// The cavity: largest |error| against Ghia over the centre lines, at
// steady state, as gas_cavity_test.cpp measures it.
double cavity_error(int n, GasConvection convection) {
  const std::vector<GhiaPoint> ghia = read_ghia();
  EXPECT_EQ(ghia.size(), 30u) << kGhiaFile;
  GasSettings s = steady_cavity_settings();
  s.convection = convection;
  GasSolver gas(cavity_grid(n), s);
  march_to_steady(gas);
  return largest_ghia_error(gas, ghia);
}

// Second order in the solver: on 32 x 32 the limited scheme is closer to
// Ghia than upwind is on 64 x 64 (upwind's O(h) error there, 0.0106, is
// the cavity test's measured figure; a limited scheme that fell back to
// upwind would give upwind's 0.021 at 32).
TEST(LimitedLinear, CavityAt32BeatsUpwindAt64) {
  const double limited = cavity_error(32, GasConvection::limited_linear);
  const double upwind = cavity_error(64, GasConvection::upwind);
  std::printf("cavity Re 100, largest |error| against Ghia: limited_linear 32 x 32 %.4f, upwind 64 x 64 %.4f\n",
              limited, upwind);
  EXPECT_LT(limited, upwind);
}

}  // namespace
}  // namespace pneumap::test
