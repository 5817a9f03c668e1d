#pragma once
// A porosity kernel whose weights are continuous in the particle's
// position (gas.porosity: smooth). paper_3x3 moves a ninth of a
// particle's volume from one column of cells to another the instant its
// centre crosses a face; the gas, incompressible, answers each such jump
// with a pressure pulse. Here no weight jumps.
//
// The weight is a tensor product, w(cell) = wx(column) * wy(row). In each
// direction it is the overlap of a top-hat of width 2 h, centred on the
// particle, with the cells, over 2 h. With s = x / h - i the centre's
// place in the cell i that holds it (0 <= s < 1), the top-hat covers
// [x - h, x + h], and
//   w(i - 1) = (1 - s) / 2,   w(i) = 1 / 2,   w(i + 1) = s / 2,
// which sum to one. As the centre reaches the face (s -> 1) the weights of
// i - 1, i, i + 1 go to 0, 1/2, 1/2; just past it, in cell i + 1 with
// s = 0, the weights of i, i + 1, i + 2 are 1/2, 1/2, 0: the same. The
// footprint is the 3 x 3 block around the centre's cell, and the weights
// are piecewise linear in x and y with slope 1 / (2 h).
//
// At a wall (and a closed end) the part of the top-hat beyond it is
// mirrored back: the weight of the missing cell goes to the wall cell,
// w(0) = (2 - s) / 2, w(1) = s / 2 for a centre in the wall cell. The
// top-hat reaches beyond the wall only while the centre is in the wall
// cell, and the weight it folds back, (1 - s) / 2, vanishes as the centre
// leaves that cell: the weights stay continuous everywhere, and they sum
// to one with nothing cut off, so the kernel interface's normalisation
// changes nothing. Mirroring, rather than cutting the missing cell off and
// renormalising, is what images of the particles across the wall would
// give: centres of uniform density make a uniform porosity up to the wall
// (exactly for a bed that is its own mirror image there, on average over
// the positions for any other); cutting the missing cell off and
// renormalising would give the wall cells ln 2 + 1/4 = 0.94 of the
// interior's solid.
// Across periodic ends the column index wraps.

#include "engine/coupling/porosity_kernel.hpp"

namespace pneumap {

// One direction's cells and weights: at most three, each cell once.
struct SmoothAxis {
  int count = 0;
  int index[3] = {};
  double weight[3] = {};

  void add(int c, double w) {
    for (int k = 0; k < count; ++k)
      if (index[k] == c) {  // a mirrored or wrapped cell already listed
        weight[k] += w;
        return;
      }
    index[count] = c;
    weight[count] = w;
    ++count;
  }
};

// The top-hat over the cells 0 .. n - 1 of width h along one direction;
// u is the coordinate. wrap: the direction is periodic.
inline SmoothAxis smooth_axis(double u, double h, int n, bool wrap) {
  const int i = std::clamp(static_cast<int>(std::floor(u / h)), 0, n - 1);
  // A centre on or past the outer edge (x = length) counts in the edge
  // cell, as cell_holding has it; clamping s keeps its weights in [0, 1].
  const double s = std::clamp(u / h - i, 0.0, 1.0);
  SmoothAxis a;
  const double w[3] = {0.5 * (1 - s), 0.5, 0.5 * s};
  for (int k = 0; k < 3; ++k) {
    int c = i + k - 1;
    if (c < 0 || c >= n) {  // c is -1 or n
      if (wrap) c += c < 0 ? n : -n;
      else c = i;  // the mirror image of the cell beyond is the edge cell itself
    }
    a.add(c, w[k]);
  }
  return a;
}

inline void smooth_cells(const GasGrid& g, double x, double y, bool periodic, CellShares& out) {
  out.clear();
  const SmoothAxis ax = smooth_axis(x, g.h, g.nx, periodic);
  const SmoothAxis ay = smooth_axis(y, g.h, g.ny, false);
  for (int b = 0; b < ay.count; ++b)
    for (int a = 0; a < ax.count; ++a) out.add(g.cell(ax.index[a], ay.index[b]), ax.weight[a] * ay.weight[b]);
}

}  // namespace pneumap
