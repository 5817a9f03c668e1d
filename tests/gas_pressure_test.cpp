// The pressure-correction solver (engine/gas/gas_pressure.hpp) on its own:
// a direct solve, so A x must reproduce b to round-off. A is built from
// the solver's own inputs (the east and north couplings and the fixed
// diagonal) exactly as gas_pressure.hpp states it, for pipe-like grids
// (p' = 0 beyond the last column) of several lengths, odd and even, and
// for a closed box with one pinned cell. A wrong block, a wrong coupling
// between the two halves of the sweep or a lost pin would leave a
// residual far above round-off: 1e-12 of the largest source is a few
// hundred ulps of the sums involved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <vector>

#include "engine/gas/gas_pressure.hpp"

namespace pneumap::gas_detail {
namespace {

struct Case {
  int nx, ny;
  bool pinned;  // closed box: cell 0 held at 0, no fixed faces
};

// Couplings that vary over the grid, as a bed's porosity makes them.
double coupling(int i, int j, int which) { return 1e-6 * (1.0 + 0.5 * std::sin(0.7 * i + 1.3 * j + which)); }

double residual_of(const Case& k) {
  PressureCorrection pc(k.nx, k.ny);
  const int n = k.nx * k.ny;
  for (int j = 0; j < k.ny; ++j)
    for (int i = 0; i < k.nx; ++i) {
      const int c = i + k.nx * j;
      pc.a_east[c] = i + 1 < k.nx ? coupling(i, j, 0) : 0.0;
      pc.a_north[c] = j + 1 < k.ny ? coupling(i, j, 1) : 0.0;
      pc.a_fixed[c] = !k.pinned && i + 1 == k.nx ? coupling(i, j, 2) : 0.0;
    }
  if (k.pinned) pc.pinned = 0;
  pc.factorize();
  EXPECT_TRUE(pc.ok());
  std::vector<double> b(n), x(n);
  for (int c = 0; c < n; ++c) b[c] = 1e-4 * std::cos(0.37 * c) * (1 + (c % 7 == 0));
  if (k.pinned) b[0] = 0.0;
  pc.solve(b, x);
  // A x with a pinned cell: its row is x = 0, and its couplings are cut
  // from its neighbours, which keep them on their diagonals.
  auto cut = [&](int c, int d) { return k.pinned && (c == 0 || d == 0); };
  double worst = 0, largest = 0;
  for (int j = 0; j < k.ny; ++j)
    for (int i = 0; i < k.nx; ++i) {
      const int c = i + k.nx * j;
      largest = std::max(largest, std::abs(b[c]));
      if (k.pinned && c == 0) {
        worst = std::max(worst, std::abs(x[c]) * 1e-6);
        continue;
      }
      double diag = pc.a_fixed[c], off = 0;
      auto link = [&](int d, double a) {
        diag += a;
        if (!cut(c, d)) off += a * x[d];
      };
      if (i + 1 < k.nx) link(c + 1, pc.a_east[c]);
      if (i > 0) link(c - 1, pc.a_east[c - 1]);
      if (j + 1 < k.ny) link(c + k.nx, pc.a_north[c]);
      if (j > 0) link(c - k.nx, pc.a_north[c - k.nx]);
      worst = std::max(worst, std::abs(diag * x[c] - off - b[c]));
    }
  return worst / largest;
}

TEST(GasPressure, DirectSolveReproducesItsSourceToRoundOff) {
  for (const Case k : {Case{2, 2, false}, Case{3, 5, false}, Case{250, 10, false}, Case{251, 10, false},
                       Case{40, 9, false}, Case{64, 64, true}, Case{7, 3, true}}) {
    const double r = residual_of(k);
    std::printf("%d x %d%s: residual %.2e of the largest source\n", k.nx, k.ny, k.pinned ? " pinned" : "", r);
    EXPECT_LT(r, 1e-12) << k.nx << " x " << k.ny << (k.pinned ? " pinned" : "");
  }
}

}  // namespace
}  // namespace pneumap::gas_detail
