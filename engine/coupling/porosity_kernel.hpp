#pragma once
// Porosity kernels (gas.porosity): how a particle's volume is shared among
// the gas cells (eq. 19), and, with the same weights, how the particle
// samples a cell field (the pressure gradient), so that the force the
// particles feel is what the gas gives up and the mixture's momentum
// balances (engine/coupling/coupling.cpp).
//
// A kernel, for a particle centred at (x, y), lists the cells it
// contributes to with a weight each (CellShares). The weights need not sum
// to one: the coupling divides by their sum. A kernel near a wall or a
// closed end lists only the cells inside, and the normalisation, done once
// here for every kernel, keeps all the particle's volume in the grid.
// Across periodic ends a kernel wraps the column index.
//
// The kernel is picked once, as a function pointer: it runs once per
// particle per fluid step, not in the DEM sub-steps.
//
// A new kernel: its header beside porosity_paper_3x3.hpp, a value in
// PorosityKernel, its name in porosity_kernel_names, a case in
// porosity_kernel.cpp, and its tests (tests/porosity_kernel_test.cpp).

#include <algorithm>
#include <array>

#include "engine/name_table.hpp"
#include <cmath>
#include <string_view>
#include <utility>

#include "engine/gas/gas_solver.hpp"

namespace pneumap {

enum class PorosityKernel { paper_3x3, smooth };

inline constexpr NameTable<PorosityKernel, 2> porosity_kernel_names = {{
    {"paper_3x3", PorosityKernel::paper_3x3},  // eq. 19: the 3 x 3 cells around the particle's own
    {"smooth", PorosityKernel::smooth},        // the same block, weights continuous in the position
}};

inline std::string_view porosity_kernel_name(PorosityKernel kernel) {
  return name_of(porosity_kernel_names, kernel);
}

// How each particle's drag reaches the gas (eq. 18) and which porosity its
// drag law sees (gas.drag_exchange; engine/coupling/coupling.hpp).
//   cell: eq. (18) as written, the drag summed into the cell that holds
//     the particle's centre, and that cell's porosity seen.
//   kernel: the porosity kernel's cells and weights for both: the drag
//     shared among the cells the particle's volume went to, and the
//     porosity seen their weighted mean. With a kernel continuous in the
//     position (smooth) nothing the gas receives jumps as a centre crosses
//     a face.
enum class DragExchange { cell, kernel };

inline constexpr NameTable<DragExchange, 2> drag_exchange_names = {{
    {"cell", DragExchange::cell},
    {"kernel", DragExchange::kernel},
}};

// Which moment's porosity a gas step takes as its new one (gas.porosity_time;
// engine/simulation.cpp, fluid_step). A gas step runs from t_n to t_n+1
// implicitly: its momentum and continuity (eqs. 16-17) are those of t_n+1.
//   start: the particles' porosity at t_n, the moment the step is taken
//     (eq. 19 at the moment of the exchange): the gas then sees the solid
//     one fluid step late, in its continuity's d(eps)/dt as in its
//     momentum.
//   end: the porosity of the particles moved on to t_n+1 along their
//     present velocities, x + v fluid_dt: the solid where the gas step's
//     end finds it, to O(fluid_dt^2). The drag law still sees the
//     porosity at t_n, where the particles are.
enum class PorosityTime { start, end };

inline constexpr NameTable<PorosityTime, 2> porosity_time_names = {{
    {"start", PorosityTime::start},
    {"end", PorosityTime::end},
}};

// The cells one particle contributes to, and their weights.
struct CellShares {
  static constexpr int max_cells = 16;  // room for a 4 x 4 stencil
  int count = 0;
  std::array<int, max_cells> cell{};
  std::array<double, max_cells> weight{};
  double total = 0;  // sum of the weights

  void clear() { count = 0, total = 0; }
  void add(int c, double w) {
    cell[count] = c;
    weight[count] = w;
    total += w;
    ++count;
  }
  // The fraction of the particle that cell k holds; these sum to 1.
  double fraction(int k) const { return weight[k] / total; }
};

using PorosityStencil = void (*)(const GasGrid& grid, double x, double y, bool periodic, CellShares& out);

PorosityStencil porosity_stencil_of(PorosityKernel kernel);

// The cell that holds the point (x, y); a point on or past the outer edge
// counts in the edge cell.
inline int cell_holding(const GasGrid& g, double x, double y) {
  const int i = std::clamp(static_cast<int>(std::floor(x / g.h)), 0, g.nx - 1);
  const int j = std::clamp(static_cast<int>(std::floor(y / g.h)), 0, g.ny - 1);
  return g.cell(i, j);
}

}  // namespace pneumap
