#pragma once
// Gas grids for the solver's own tests: the paper's pipe, 4 mm cells, 10
// across the 40 mm bore, a slab one particle diameter (2.8 mm) deep.

#include "engine/gas/gas_solver.hpp"

namespace pneumap::test {

inline GasGrid paper_pipe_grid(int nx) {
  GasGrid g;
  g.nx = nx;
  g.ny = 10;
  g.h = 4e-3;
  g.thickness = 2.8e-3;
  return g;
}

}  // namespace pneumap::test
