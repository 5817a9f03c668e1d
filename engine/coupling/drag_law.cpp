#include "engine/coupling/drag_law.hpp"

#include "engine/coupling/drag_di_felice.hpp"
#include "engine/coupling/drag_gidaspow.hpp"
#include "engine/coupling/drag_wen_yu.hpp"

namespace pneumap {

std::string_view drag_law_name(DragLaw law) {
  for (const auto& [name, value] : drag_law_names)
    if (value == law) return name;
  return "unknown";
}

DragCoefficient drag_coefficient_of(DragLaw law) {
  switch (law) {
    case DragLaw::di_felice: return &di_felice_beta;
    case DragLaw::wen_yu: return &wen_yu_beta;
    case DragLaw::gidaspow: return &gidaspow_beta;
  }
  return &di_felice_beta;
}

}  // namespace pneumap
