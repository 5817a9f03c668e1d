// The porosity kernels (engine/coupling/porosity_kernel.hpp), each for
// itself: a particle's shares sum to one, they stay inside the grid, the
// solid volume is conserved over the grid at walls and across periodic
// ends, and paper_3x3 gives eq. (19) in the interior. The coupling's use
// of them: tests/coupling_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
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
#include "engine/coupling/porosity_smooth.hpp"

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
                         ::testing::Values(PorosityKernel::paper_3x3, PorosityKernel::smooth),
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

// Every cell's fraction of one particle at (x, y), zero where it has none.
std::vector<double> fractions_at(PorosityStencil kernel, const GasGrid& g, double x, double y, bool periodic) {
  std::vector<double> w(static_cast<std::size_t>(g.nx) * g.ny, 0.0);
  CellShares s;
  kernel(g, x, y, periodic, s);
  for (int k = 0; k < s.count; ++k) w[s.cell[k]] += s.fraction(k);
  return w;
}

double largest_change(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t c = 0; c < a.size(); ++c) m = std::max(m, std::abs(a[c] - b[c]));
  return m;
}

// Pairs of positions 2e-9 h apart on either side of a face: in the
// interior (a column face, a row face), at the faces where the footprint
// starts to reach the wall and the closed end, in the corner, and across
// the periodic end (x = length - 1e-9 h and x = 1e-9 h are 2e-9 h apart).
struct Crossing {
  double x0, y0, x1, y1;
  bool periodic;
};

std::vector<Crossing> face_crossings(const GasGrid& g) {
  const double h = g.h, e = 1e-9 * h, L = g.length(), W = g.width();
  return {{5 * h - e, 0.021, 5 * h + e, 0.021, false}, {0.051, 2 * h - e, 0.051, 2 * h + e, false},
          {0.051, h - e, 0.051, h + e, false},         {0.051, W - h - e, 0.051, W - h + e, false},
          {h - e, 0.021, h + e, 0.021, false},         {L - h - e, 0.021, L - h + e, 0.021, false},
          {h - e, h - e, h + e, h + e, false},         {L - e, 0.021, e, 0.021, true}};
}

// A move of 2e-9 h changes a weight by at most 1e-9 per direction moved
// (the slope is 1 / (2 h), the other direction's factor at most 1); 4e-9
// is the diagonal move in the corner with a factor 2 to spare. paper_3x3
// jumps by a ninth at the same faces: the check tells the kernels apart.
TEST(SmoothKernel, WeightsAreContinuousAcrossCellFaces) {
  const CouplingFixture f;
  for (const Crossing& c : face_crossings(f.grid)) {
    const auto a = fractions_at(&smooth_cells, f.grid, c.x0, c.y0, c.periodic);
    const auto b = fractions_at(&smooth_cells, f.grid, c.x1, c.y1, c.periodic);
    EXPECT_LT(largest_change(a, b), 4e-9) << c.x0 << ", " << c.y0 << " -> " << c.x1 << ", " << c.y1;
  }
  const Crossing interior = face_crossings(f.grid)[0];
  EXPECT_GT(largest_change(fractions_at(&paper_3x3_cells, f.grid, interior.x0, interior.y0, false),
                           fractions_at(&paper_3x3_cells, f.grid, interior.x1, interior.y1, false)),
            0.1);
}

// Everywhere, not only at the faces tried above: along a diagonal through
// the whole grid, walls and ends included, in steps of h / 1000, no weight
// changes by more than the slope allows, (|dx| + |dy|) / (2 h), plus 1e-12
// for the rounding of x / h.
TEST(SmoothKernel, WeightsAreLipschitzAlongTheGrid) {
  const CouplingFixture f;
  const GasGrid& g = f.grid;
  const double dx = 1e-3 * g.h, dy = dx * g.width() / g.length();
  for (bool periodic : {false, true}) {
    auto before = fractions_at(&smooth_cells, g, 0, 0, periodic);
    double worst = 0;
    for (int k = 1; k * dx < g.length(); ++k) {
      const auto now = fractions_at(&smooth_cells, g, k * dx, k * dy, periodic);
      worst = std::max(worst, largest_change(before, now));
      before = now;
    }
    EXPECT_LT(worst, (dx + dy) / (2 * g.h) + 1e-12) << (periodic ? "periodic" : "closed");
  }
}

// At a wall nothing is cut off: the mirrored weights sum to one before the
// normalisation, and a particle touching the wall (s = R / h) keeps
// (2 - s) / 2 of itself in the wall row. Across the periodic end the first
// column holds s / 2 of a particle in the last, at a closed end the last
// column keeps it. 1e-15: sums of three products of halves.
TEST(SmoothKernel, VolumeAtWallsAndAcrossThePeriodicEnd) {
  const CouplingFixture f;
  const GasGrid& g = f.grid;
  CellShares s;
  for (const auto& [x, y] : awkward_positions(g))
    for (bool periodic : {false, true}) {
      smooth_cells(g, x, y, periodic, s);
      EXPECT_NEAR(s.total, 1.0, 1e-15) << x << ", " << y;
    }
  auto row_share = [&](const std::vector<double>& w, int j) {
    double sum = 0;
    for (int i = 0; i < g.nx; ++i) sum += w[g.cell(i, j)];
    return sum;
  };
  auto column_share = [&](const std::vector<double>& w, int i) {
    double sum = 0;
    for (int j = 0; j < g.ny; ++j) sum += w[g.cell(i, j)];
    return sum;
  };
  const double sw = R / g.h;
  EXPECT_NEAR(row_share(fractions_at(&smooth_cells, g, 0.051, R, false), 0), (2 - sw) / 2, 1e-15);
  EXPECT_NEAR(row_share(fractions_at(&smooth_cells, g, 0.051, g.width() - R, false), g.ny - 1), (2 - sw) / 2,
              1e-15);
  const double x = g.length() - 0.1 * g.h;  // s = 0.9 in the last column
  const auto wrapped = fractions_at(&smooth_cells, g, x, 0.021, true);
  EXPECT_NEAR(column_share(wrapped, 0), 0.45, 1e-12);
  EXPECT_NEAR(column_share(wrapped, g.nx - 1), 0.5, 1e-12);
  EXPECT_NEAR(column_share(wrapped, g.nx - 2), 0.05, 1e-12);
  const auto closed = fractions_at(&smooth_cells, g, x, 0.021, false);
  EXPECT_NEAR(column_share(closed, 0), 0.0, 1e-15);
  EXPECT_NEAR(column_share(closed, g.nx - 1), 0.95, 1e-12);
}

// A uniform bed, one particle per cell off the cell centres, through the
// coupling: both kernels give every interior cell (two cells in from the
// walls and ends, where paper_3x3's blocks are all whole) 1 - V_p / dV.
// 1e-12: sums of a few dozen shares.
TEST(SmoothKernel, UniformBedHasThePaperPorosity) {
  CouplingFixture f;
  const GasGrid& g = f.grid;
  std::vector<std::pair<double, double>> xy;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) xy.push_back({(i + 0.3) * g.h, (j + 0.6) * g.h});
  const Particles p = particles_at(xy);
  const double uniform = 1 - f.params.particle_volume / g.cell_volume();
  std::vector<double> eps[2];
  for (int k : {0, 1}) {
    f.params.porosity = k == 0 ? PorosityKernel::paper_3x3 : PorosityKernel::smooth;
    Coupling c(g, f.params);
    c.update_porosity(p, false);
    eps[k] = c.porosity();
  }
  for (int j = 2; j < g.ny - 2; ++j)
    for (int i = 2; i < g.nx - 2; ++i) {
      EXPECT_NEAR(eps[0][g.cell(i, j)], uniform, 1e-12) << "paper_3x3 at " << i << ", " << j;
      EXPECT_NEAR(eps[1][g.cell(i, j)], uniform, 1e-12) << "smooth at " << i << ", " << j;
    }
}

// The mirror at the walls and closed ends: a bed that is its own mirror
// image there (four particles a cell, at 0.3 and 0.7 of a cell along, 0.2
// and 0.8 across) gets the same solid in every cell, the wall and end
// cells included; paper_3x3 gives a wall cell 3/6 + 3/9 of the interior's.
// The solid, not the porosity: four particles overfill a cell of this
// pseudo-3D grid, where the porosity would sit at its floor. 1e-12 relative.
TEST(SmoothKernel, MirrorKeepsASymmetricBedUniformAtWallsAndEnds) {
  CouplingFixture f;
  const GasGrid& g = f.grid;
  std::vector<std::pair<double, double>> xy;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (double a : {0.3, 0.7})
        for (double b : {0.2, 0.8}) xy.push_back({(i + a) * g.h, (j + b) * g.h});
  const Particles p = particles_at(xy);
  const double per_cell = 4 * f.params.particle_volume;
  std::vector<double> solid[2], eps;
  for (int k : {0, 1}) {
    f.params.porosity = k == 0 ? PorosityKernel::paper_3x3 : PorosityKernel::smooth;
    Coupling(g, f.params).compute_porosity(p, false, solid[k], eps);
  }
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      EXPECT_NEAR(solid[1][g.cell(i, j)], per_cell, 1e-12 * per_cell) << "smooth at " << i << ", " << j;
  EXPECT_NEAR(solid[0][g.cell(5, 0)], (3.0 / 6 + 3.0 / 9) * per_cell, 1e-12 * per_cell);
}

TEST(PorosityKernelNames, NamesAndSelection) {
  EXPECT_EQ(porosity_stencil_of(PorosityKernel::paper_3x3), &paper_3x3_cells);
  EXPECT_EQ(porosity_stencil_of(PorosityKernel::smooth), &smooth_cells);
  for (const auto& [name, kernel] : porosity_kernel_names) EXPECT_EQ(porosity_kernel_name(kernel), name);
}

// gas.porosity: paper_3x3 and smooth are read; another name is refused at
// its line and key, with the choices.
TEST(PorosityKernelNames, SceneKeyChoosesTheKernel) {
  TempFolder dir;
  const std::string base = "pipe:\n  orientation: horizontal\nparticles:\n  count: 10\ngas:\n  velocity: 5\n";
  EXPECT_EQ(load_scene(dir.write("good.yaml", base + "  porosity: paper_3x3\n")).gas.porosity,
            PorosityKernel::paper_3x3);
  EXPECT_EQ(load_scene(dir.write("smooth.yaml", base + "  porosity: smooth\n")).gas.porosity,
            PorosityKernel::smooth);
  try {
    load_scene(dir.write("bad.yaml", base + "  porosity: gaussian\n"));
    ADD_FAILURE() << "gas.porosity: gaussian was accepted";
  } catch (const SceneInputError& e) {
    ASSERT_EQ(e.errors.size(), 1u);
    EXPECT_EQ(e.errors[0].key, "gas.porosity");
    EXPECT_EQ(e.errors[0].line, 7);
    EXPECT_NE(e.errors[0].message.find("paper_3x3"), std::string::npos) << e.errors[0].message;
    EXPECT_NE(e.errors[0].message.find("smooth"), std::string::npos) << e.errors[0].message;
  }
}

}  // namespace
}  // namespace pneumap::test
