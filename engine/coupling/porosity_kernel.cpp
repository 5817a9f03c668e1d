#include "engine/coupling/porosity_kernel.hpp"

#include "engine/coupling/porosity_paper_3x3.hpp"

namespace pneumap {

std::string_view porosity_kernel_name(PorosityKernel kernel) {
  for (const auto& [name, value] : porosity_kernel_names)
    if (value == kernel) return name;
  return "unknown";
}

PorosityStencil porosity_stencil_of(PorosityKernel kernel) {
  switch (kernel) {
    case PorosityKernel::paper_3x3: return &paper_3x3_cells;
  }
  return &paper_3x3_cells;
}

}  // namespace pneumap
