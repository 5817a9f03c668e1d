#pragma once

// What the gas takes for the drag it exerts over a fluid step's DEM
// sub-steps (gas.drag_reaction; engine/coupling/coupling.cpp, feed_gas).
// A fluid step feeds the gas the drag of its moment, beta (u_new - v0)
// (implicit in u), and the particles then feel beta (u_new - v) over the
// sub-steps that follow, v moving with every collision and with the drag
// itself: a particle whose response time m / beta is not long against
// the fluid step (a bed's, a particle in the inlet's jet) gains less or
// more than the gas gave.
//   start: the gas takes the reaction at the step's start velocities and
//     nothing else (eq. 18 at the moment of the exchange); the momentum
//     the phases exchange balances to O(fluid_dt) only.
//   conserved: at its next step the gas also takes what the particles'
//     drag over the sub-steps differed by, sum (f - f_0) dt over the next
//     step's length, where each particle is then: the two phases exchange
//     the same momentum, one fluid step late, the inlet's half cell and
//     the gas's sampling of its own change apart (gas.drag_imbalance_window).

#include "engine/name_table.hpp"

namespace pneumap {

enum class DragReaction { start, conserved };

inline constexpr NameTable<DragReaction, 2> drag_reaction_names = {{
    {"start", DragReaction::start},
    {"conserved", DragReaction::conserved},
}};

}  // namespace pneumap
