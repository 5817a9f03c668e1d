#pragma once
// The lid-driven square cavity at Re = 100 (U = 1, side 1, rho = 1,
// mu = 0.01) for the gas solver's tests, and Ghia, Ghia & Shin's (1982)
// centre-line velocities (docs/reference/ghia-1982-re100.csv) to compare
// its steady state with.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gas/gas_solver.hpp"

namespace pneumap::test {

inline const char* const kGhiaFile = PNEUMAP_SOURCE_DIR "/docs/reference/ghia-1982-re100.csv";

inline GasGrid cavity_grid(int n) {
  GasGrid g;
  g.nx = g.ny = n;
  g.h = 1.0 / n;
  g.thickness = 1.0;
  return g;
}

// The solver's defaults (PISO, unrelaxed) on the cavity at Re = 100.
inline GasSettings cavity_settings() {
  GasSettings s;
  s.boundary = GasBoundary::lid_driven_cavity;
  s.density = 1.0;
  s.viscosity = 0.01;
  s.lid_velocity = 1.0;
  return s;
}

// For the steady state, marched by long steps: strong velocity relaxation
// is safe, the pressure needs a light hand (Patankar's guidance, measured
// quickest); the velocities settle to ~1e-6 U.
inline GasSettings steady_cavity_settings() {
  GasSettings s = cavity_settings();
  s.relax_velocity = 0.9;
  s.relax_pressure = 0.1;
  s.tolerance = 1e-8;
  s.max_iterations = 20000;
  return s;
}

// dt = 100 is 100 lid transits and the viscous time L^2 rho / mu: each
// step is nearly the steady solve; march until a step changes nothing.
inline void march_to_steady(GasSolver& gas) {
  gas.start_uniform();
  std::vector<double> before;
  for (int k = 0; k < 20; ++k) {
    before = gas.u;
    const GasStepReport r = gas.step(100.0);
    EXPECT_TRUE(r.converged && r.finite) << gas.grid().nx << " x " << gas.grid().ny << ", step " << k;
    double change = 0;
    for (std::size_t f = 0; f < before.size(); ++f) change = std::max(change, std::abs(gas.u[f] - before[f]));
    if (change < 1e-7) break;
  }
}

struct GhiaPoint {
  bool u_line;   // u at x = 0.5 (coord is y), or v at y = 0.5 (coord is x)
  double coord;
  double velocity;
};

// Every tabulated point inside the cavity (no slip holds at the walls by
// construction); empty where the file is missing.
inline std::vector<GhiaPoint> read_ghia() {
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
    if (c <= 0.0 || c >= 1.0) continue;
    points.push_back({name == "u_at_x0.5", c, std::stod(velocity)});
  }
  return points;
}

// Largest |velocity - Ghia| over the points, the solver's field read with
// velocity_at.
inline double largest_ghia_error(const GasSolver& gas, const std::vector<GhiaPoint>& ghia) {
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
  return worst;
}

// A cavity's velocity fields at some moment, and the largest difference
// of two, face by face (the time-stepping tests' error).
struct Fields {
  std::vector<double> u, v;
};

inline double largest_difference(const Fields& a, const Fields& b) {
  double worst = 0;
  for (std::size_t f = 0; f < a.u.size(); ++f) worst = std::max(worst, std::abs(a.u[f] - b.u[f]));
  for (std::size_t f = 0; f < a.v.size(); ++f) worst = std::max(worst, std::abs(a.v[f] - b.v[f]));
  return worst;
}

}  // namespace pneumap::test
