#pragma once
// The coupling tests' grid and particles: Table 1's particle in a 25 x 10
// grid of 4 mm cells, pseudo-3D depth one diameter, and particles placed
// by hand (no DEM).

#include <numbers>
#include <utility>
#include <vector>

#include "engine/coupling/coupling.hpp"
#include "engine/particles.hpp"

namespace pneumap::test {

constexpr double d = 2.8e-3, R = 0.5 * d;

struct CouplingFixture {
  GasGrid grid;
  CouplingParams params;
  CouplingFixture() {
    grid.nx = 25;
    grid.ny = 10;
    grid.h = 4e-3;
    grid.thickness = d;
    params.gas_density = 1.205;
    params.gas_viscosity = 1.8e-5;
    params.radius = R;
    params.particle_volume = std::numbers::pi * d * d * d / 6;
  }
  double cell_volume() const { return grid.cell_volume(); }
};

inline Particles particles_at(const std::vector<std::pair<double, double>>& xy) {
  Particles p;
  p.resize(xy.size());
  for (std::size_t k = 0; k < xy.size(); ++k) {
    p.x[k] = xy[k].first;
    p.y[k] = xy[k].second;
    p.id[k] = static_cast<int>(k);
  }
  return p;
}

}  // namespace pneumap::test
