// The coupling's parts that need no gas flow: the porosity of eq. (19) at
// walls and across the periodic end, and the conservation of solid volume.
// The drag laws against their equations: tests/drag_law_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "coupling_fixture.hpp"
#include "engine/coupling/coupling.hpp"

namespace pneumap {
namespace {

using test::d;
using test::R;
using test::CouplingFixture;
using test::particles_at;

TEST(Porosity, InteriorParticleSharesItsVolumeWithNineCells) {
  CouplingFixture f;
  Coupling c(f.grid, f.params);
  const Particles p = particles_at({{0.05, 0.02}});
  c.update_porosity(p, false);
  const int cell = c.cell_of(0.05, 0.02);
  EXPECT_DOUBLE_EQ(c.porosity()[cell], 1 - f.params.particle_volume / (9 * f.cell_volume()));
}

// Against the wall y = 0 the neighbourhood has two rows of three cells:
// the particle's volume is spread over six cells, not diluted over nine.
TEST(Porosity, ParticleAgainstAWallCountsOnlyCellsInside) {
  CouplingFixture f;
  Coupling c(f.grid, f.params);
  const Particles p = particles_at({{0.05, R}});
  c.update_porosity(p, false);
  EXPECT_DOUBLE_EQ(c.porosity()[c.cell_of(0.05, R)], 1 - f.params.particle_volume / (6 * f.cell_volume()));
  // In a corner of closed ends, four cells.
  const Particles corner = particles_at({{R, R}});
  c.update_porosity(corner, false);
  EXPECT_DOUBLE_EQ(c.porosity()[c.cell_of(R, R)], 1 - f.params.particle_volume / (4 * f.cell_volume()));
}

// Across the periodic end, a particle just inside x = length lies in the
// neighbourhood of the first column, as its image does; with closed ends
// it does not.
TEST(Porosity, NeighbourhoodWrapsAcrossThePeriodicEnd) {
  CouplingFixture f;
  Coupling c(f.grid, f.params);
  const double L = f.grid.length();
  const Particles p = particles_at({{L - 1e-3, 0.02}});
  const int first_column = c.cell_of(1e-3, 0.02);
  c.update_porosity(p, true);
  EXPECT_DOUBLE_EQ(c.porosity()[first_column], 1 - f.params.particle_volume / (9 * f.cell_volume()));
  c.update_porosity(p, false);
  EXPECT_DOUBLE_EQ(c.porosity()[first_column], 1.0);
  // The particle's own cell, at the closed end, has a 2 x 3 neighbourhood.
  EXPECT_DOUBLE_EQ(c.porosity()[c.cell_of(L - 1e-3, 0.02)], 1 - f.params.particle_volume / (6 * f.cell_volume()));
}

TEST(Porosity, CellsHoldAllTheSolidVolumeOnce) {
  CouplingFixture f;
  Coupling c(f.grid, f.params);
  std::vector<std::pair<double, double>> xy;
  for (int k = 0; k < 200; ++k) xy.push_back({std::fmod(k * 0.01237, f.grid.length()), R + std::fmod(k * 0.0071, 0.04 - d)});
  xy.push_back({f.grid.length() - 1e-9, 0.04 - R});  // at the far corner
  xy.push_back({0.0, R});                            // at the origin corner
  const Particles p = particles_at(xy);
  c.update_porosity(p, true);
  const double total = std::accumulate(c.solid_volume().begin(), c.solid_volume().end(), 0.0);
  EXPECT_NEAR(total, xy.size() * f.params.particle_volume, 1e-12 * total);
  // and the porosity field the gas sees holds the same solid (no cell is
  // near the floor here)
  double from_porosity = 0;
  for (double eps : c.porosity()) from_porosity += (1 - eps) * f.cell_volume();
  EXPECT_NEAR(from_porosity, total, 1e-9 * total);
}

// Hoomans et al.'s conversion maps the close-packed plane to fcc, and
// leaves an empty cell empty.
TEST(Porosity, HoomansMapsTheHexagonalPlaneToFcc) {
  const double hex_slab = 1 - std::numbers::pi / (2 * std::sqrt(3.0)) * 2.0 / 3.0;  // 0.3954
  EXPECT_NEAR(hoomans_porosity(hex_slab), 1 - std::numbers::pi / (3 * std::sqrt(2.0)), 1e-12);  // 0.2595
  EXPECT_EQ(hoomans_porosity(1.0), 1.0);
  // the two readings meet where 1.5^1.5 c (1 - e)^0.5 = 1: e = 1 - 1/(3.375 c^2)
  const double c = 2 / std::sqrt(std::numbers::pi * std::sqrt(3.0));
  const double meet = 1 - 1 / (3.375 * c * c);
  EXPECT_NEAR(hoomans_porosity(meet), meet, 1e-12);
}

// With gas.porosity_3d: hoomans every cell the gas sees is the conversion
// of the slab's porosity, the dense ones down to its own floor.
TEST(Porosity, TheGasSeesHoomansPorosityWhenAsked) {
  CouplingFixture f;
  Coupling slab(f.grid, f.params);
  CouplingParams hp = f.params;
  hp.porosity_3d = Porosity3d::hoomans;
  Coupling hoomans(f.grid, hp);
  std::vector<std::pair<double, double>> xy;
  for (int k = 0; k < 300; ++k) xy.push_back({0.02 + std::fmod(k * 0.0037, 0.03), R + std::fmod(k * 0.0071, 0.04 - d)});
  xy.insert(xy.end(), 40, {0.09, 0.02});  // one cell past any packing
  const Particles p = particles_at(xy);
  slab.update_porosity(p, false);
  hoomans.update_porosity(p, false);
  int dense = 0, dilute = 0;
  for (std::size_t k = 0; k < slab.porosity().size(); ++k) {
    const double e = slab.porosity()[k];
    const double expected = e <= porosity_floor ? porosity_floor_of(Porosity3d::hoomans)
                                                : std::max(hoomans_porosity(e), porosity_floor_of(Porosity3d::hoomans));
    EXPECT_NEAR(hoomans.porosity()[k], expected, 1e-12) << "cell " << k;
    dense += e < 0.6;
    dilute += e > 0.6 && e < 1;
  }
  EXPECT_GT(dense, 0);
  EXPECT_GT(dilute, 0);
}

TEST(Porosity, DenseCellsStopAtTheFloor) {
  CouplingFixture f;
  Coupling c(f.grid, f.params);
  // 40 particle centres in one cell: far past any packing.
  std::vector<std::pair<double, double>> xy(40, {0.05, 0.02});
  c.update_porosity(particles_at(xy), false);
  EXPECT_DOUBLE_EQ(c.porosity()[c.cell_of(0.05, 0.02)], porosity_floor);
}

}  // namespace
}  // namespace pneumap

#include "engine/simulation.hpp"

namespace pneumap {
namespace {

// "A scene without a gas block allocates no grid": no solver, no coupling,
// no per-particle gas arrays.
TEST(Coupling, SceneWithoutGasAllocatesNoGrid) {
  SceneParams s;
  s.pipe.ends = Ends::closed;
  s.time.dt = 1e-6;
  s.particles.count = 1;
  Simulation sim(s, {{0.5, 0.02, 0, 0, 0}});
  EXPECT_EQ(sim.gas(), nullptr);
  EXPECT_EQ(sim.coupling(), nullptr);
  EXPECT_TRUE(sim.particles().gas_beta.empty());
  EXPECT_TRUE(sim.particles().gas_ux.empty());
  s.gas.enabled = true;
  Simulation with_gas(s, {{0.5, 0.02, 0, 0, 0}});
  ASSERT_NE(with_gas.gas(), nullptr);
  EXPECT_EQ(with_gas.gas()->grid().nx, 250);
  EXPECT_EQ(with_gas.gas()->grid().ny, 10);
  EXPECT_EQ(with_gas.particles().gas_beta.size(), 1u);
}

}  // namespace
}  // namespace pneumap
