#include "engine/coupling/drag_law.hpp"

#include "engine/coupling/drag_di_felice.hpp"
#include "engine/coupling/drag_gidaspow.hpp"
#include "engine/coupling/drag_wen_yu.hpp"

namespace pneumap {

DragCoefficient drag_coefficient_of(DragLaw law) {
  switch (law) {
    case DragLaw::di_felice: return &di_felice_beta;
    case DragLaw::wen_yu: return &wen_yu_beta;
    case DragLaw::gidaspow: return &gidaspow_beta;
  }
  return &di_felice_beta;
}

}  // namespace pneumap
