// The porosity kernels (engine/coupling/porosity_kernel.hpp), each for
// itself: a particle's shares sum to one, they stay inside the grid, the
// solid volume is conserved over the grid at walls and across periodic
// ends, and paper_3x3 gives eq. (19) in the interior. The coupling's use
// of them: tests/coupling_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "coupling_fixture.hpp"
#include "study/input/scene_file.hpp"
#include "temp_folder.hpp"
#include "engine/coupling/porosity_kernel.hpp"
#include "engine/coupling/porosity_paper_3x3.hpp"

namespace pneumap::test {
namespace {

// Positions that reach every case: the interior, each wall, the corners
// of closed ends, the last column at x = length, a point exactly on a
// cell face.
std::vector<std::pair<double, double>> awkward_positions(const GasGrid& g) {
  const double L = g.length(), W = g.width();
  std::vector<std::pair<double, double>> xy = {
      {0.05, 0.02}, {0.05, R}, {0.05, W - R}, {R, 0.02}, {L - R, 0.02}, {R, R},
      {L - 1e-9, W - R}, {0.0, R}, {2 * g.h, 3 * g.h}};
  for (int k = 0; k < 200; ++k) xy.push_back({std::fmod(k * 0.01237, L), R + std::fmod(k * 0.0071, W - d)});
  return xy;
}

class PorosityKernelTest : public ::testing::TestWithParam<PorosityKernel> {};

// 1e-14: a sum of at most 16 fractions of order 1.
TEST_P(PorosityKernelTest, SharesSumToOneInsideTheGrid) {
  const CouplingFixture f;
  const PorosityStencil kernel = porosity_stencil_of(GetParam());
  CellShares s;
  for (bool periodic : {false, true})
    for (const auto& [x, y] : awkward_positions(f.grid)) {
      kernel(f.grid, x, y, periodic, s);
      ASSERT_GT(s.count, 0);
      double sum = 0;
      std::set<int> cells;
      for (int k = 0; k < s.count; ++k) {
        EXPECT_GE(s.cell[k], 0);
        EXPECT_LT(s.cell[k], f.grid.nx * f.grid.ny);
        EXPECT_GE(s.weight[k], 0);
        cells.insert(s.cell[k]);
        sum += s.fraction(k);
      }
      EXPECT_EQ(cells.size(), static_cast<std::size_t>(s.count)) << "a cell listed twice at " << x << ", " << y;
      EXPECT_NEAR(sum, 1.0, 1e-14) << x << ", " << y << (periodic ? " periodic" : "");
    }
}

// The solid the cells receive is the particles' volume, with closed and
// with periodic ends. 1e-12 relative: 200 sums of shares.
TEST_P(PorosityKernelTest, SolidVolumeIsConservedOverTheGrid) {
  const CouplingFixture f;
  const PorosityStencil kernel = porosity_stencil_of(GetParam());
  const auto xy = awkward_positions(f.grid);
  const double Vp = f.params.particle_volume;
  for (bool periodic : {false, true}) {
    std::vector<double> solid(static_cast<std::size_t>(f.grid.nx) * f.grid.ny, 0.0);
    CellShares s;
    for (const auto& [x, y] : xy) {
      kernel(f.grid, x, y, periodic, s);
      for (int k = 0; k < s.count; ++k) solid[s.cell[k]] += Vp * s.fraction(k);
    }
    const double total = std::accumulate(solid.begin(), solid.end(), 0.0);
    EXPECT_NEAR(total, xy.size() * Vp, 1e-12 * total) << (periodic ? "periodic" : "closed");
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, PorosityKernelTest,
                         ::testing::Values(PorosityKernel::paper_3x3),
                         [](const auto& info) { return std::string(porosity_kernel_name(info.param)); });

// Eq. (19): a cell's porosity is 1 - (the volume of the particles in its
// nine nearest cells) / (9 dV). Particles scattered over the interior,
// counted here by their cells, against the kernel's shares summed.
TEST(PaperKernel, InteriorPorosityIsEquation19) {
  const CouplingFixture f;
  const GasGrid& g = f.grid;
  const double Vp = f.params.particle_volume, dV = g.cell_volume();
  std::vector<std::pair<double, double>> xy;
  for (int k = 0; k < 120; ++k) xy.push_back({0.02 + std::fmod(k * 0.00731, 0.06), 0.012 + std::fmod(k * 0.0037, 0.016)});
  std::vector<double> solid(static_cast<std::size_t>(g.nx) * g.ny, 0.0);
  CellShares s;
  for (const auto& [x, y] : xy) {
    paper_3x3_cells(g, x, y, false, s);
    EXPECT_EQ(s.count, 9);
    for (int k = 0; k < s.count; ++k) solid[s.cell[k]] += Vp * s.fraction(k);
  }
  for (int j = 2; j < g.ny - 2; ++j)
    for (int i = 2; i < g.nx - 2; ++i) {
      int k_in_nine = 0;
      for (const auto& [x, y] : xy)
        if (std::abs(static_cast<int>(std::floor(x / g.h)) - i) <= 1 &&
            std::abs(static_cast<int>(std::floor(y / g.h)) - j) <= 1)
          ++k_in_nine;
      const double eq19 = 1 - k_in_nine * Vp / (9 * dV);
      EXPECT_NEAR(1 - solid[g.cell(i, j)] / dV, eq19, 1e-12) << i << ", " << j;
    }
}

// At a wall the block keeps the cells inside (six, four in a corner of
// closed ends); across the periodic end it wraps to the first column.
TEST(PaperKernel, BlockAtWallsAndAcrossThePeriodicEnd) {
  const CouplingFixture f;
  const GasGrid& g = f.grid;
  CellShares s;
  paper_3x3_cells(g, 0.05, R, false, s);
  EXPECT_EQ(s.count, 6);
  paper_3x3_cells(g, R, R, false, s);
  EXPECT_EQ(s.count, 4);
  paper_3x3_cells(g, g.length() - 1e-3, 0.02, false, s);
  EXPECT_EQ(s.count, 6);
  paper_3x3_cells(g, g.length() - 1e-3, 0.02, true, s);
  EXPECT_EQ(s.count, 9);
  const int first_column = cell_holding(g, 1e-3, 0.02);
  bool reaches_first_column = false;
  for (int k = 0; k < s.count; ++k) reaches_first_column |= s.cell[k] == first_column;
  EXPECT_TRUE(reaches_first_column);
  for (int k = 0; k < s.count; ++k) EXPECT_DOUBLE_EQ(s.fraction(k), 1.0 / 9);
}

TEST(PorosityKernelNames, NamesAndSelection) {
  EXPECT_EQ(porosity_stencil_of(PorosityKernel::paper_3x3), &paper_3x3_cells);
  for (const auto& [name, kernel] : porosity_kernel_names) EXPECT_EQ(porosity_kernel_name(kernel), name);
}

// gas.porosity: paper_3x3 is read; another name is refused at its line
// and key, with the choices.
TEST(PorosityKernelNames, SceneKeyChoosesTheKernel) {
  TempFolder dir;
  const std::string base = "pipe:\n  orientation: horizontal\nparticles:\n  count: 10\ngas:\n  velocity: 5\n";
  EXPECT_EQ(load_scene(dir.write("good.yaml", base + "  porosity: paper_3x3\n")).gas.porosity,
            PorosityKernel::paper_3x3);
  try {
    load_scene(dir.write("bad.yaml", base + "  porosity: smooth\n"));
    ADD_FAILURE() << "gas.porosity: smooth was accepted";
  } catch (const SceneInputError& e) {
    ASSERT_EQ(e.errors.size(), 1u);
    EXPECT_EQ(e.errors[0].key, "gas.porosity");
    EXPECT_EQ(e.errors[0].line, 7);
    EXPECT_NE(e.errors[0].message.find("paper_3x3"), std::string::npos) << e.errors[0].message;
  }
}

}  // namespace
}  // namespace pneumap::test
