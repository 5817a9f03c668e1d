#pragma once
// The paper's porosity kernel, eq. (19) (gas.porosity: paper_3x3): a
// particle's volume is spread evenly over the 3 x 3 block of cells around
// the cell that holds its centre, and a cell's porosity is one minus the
// solid it received over its volume. In the interior a cell then sees
// every particle of its nine cells with 1/9 of its volume, which is eq.
// (19) exactly. At a wall (or a closed end) the block has the 6 (or 4)
// cells inside, each with 1/6 (1/4): no volume goes to cells that do not
// exist. Across periodic ends the block wraps, where the particles'
// images are.

#include "engine/coupling/porosity_kernel.hpp"

namespace pneumap {

inline void paper_3x3_cells(const GasGrid& g, double x, double y, bool periodic, CellShares& out) {
  out.clear();
  const int c = cell_holding(g, x, y);
  const int i = c % g.nx, j = c / g.nx;
  for (int dj = -1; dj <= 1; ++dj) {
    const int jj = j + dj;
    if (jj < 0 || jj >= g.ny) continue;
    for (int di = -1; di <= 1; ++di) {
      int ii = i + di;
      if (periodic) ii = (ii + g.nx) % g.nx;
      else if (ii < 0 || ii >= g.nx) continue;
      out.add(g.cell(ii, jj), 1.0);
    }
  }
}

}  // namespace pneumap
