#include "engine/coupling/porosity_kernel.hpp"

#include "engine/coupling/porosity_paper_3x3.hpp"
#include "engine/coupling/porosity_smooth.hpp"

namespace pneumap {

PorosityStencil porosity_stencil_of(PorosityKernel kernel) {
  switch (kernel) {
    case PorosityKernel::paper_3x3: return &paper_3x3_cells;
    case PorosityKernel::smooth: return &smooth_cells;
  }
  return &paper_3x3_cells;
}

}  // namespace pneumap
