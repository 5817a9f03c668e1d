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
  // The cell holding the centre (cell_holding's, as its column and row:
  // no integer division on this path, which runs per particle per fluid step).
  const int i = std::clamp(static_cast<int>(std::floor(x / g.h)), 0, g.nx - 1);
  const int j = std::clamp(static_cast<int>(std::floor(y / g.h)), 0, g.ny - 1);
  for (int dj = -1; dj <= 1; ++dj) {
    const int jj = j + dj;
    if (jj < 0 || jj >= g.ny) continue;
    for (int di = -1; di <= 1; ++di) {
      int ii = i + di;  // -1 .. nx
      if (ii < 0 || ii >= g.nx) {
        if (!periodic) continue;
        ii += ii < 0 ? g.nx : -g.nx;  // wrapped across the periodic ends
      }
      out.add(g.cell(ii, jj), 1.0);
    }
  }
}

}  // namespace pneumap
