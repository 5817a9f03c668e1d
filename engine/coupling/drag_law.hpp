#pragma once
// The drag laws a scene selects (gas.drag), their names, and the choice of
// one when the coupling is built. Each law gives the per-particle drag
// coefficient beta (kg/s): the gas pulls a particle with f = beta (u - v),
// u the interstitial gas velocity at the particle, v the particle's.
//
// The law is picked once, as a function pointer: beta is evaluated once
// per particle per fluid step (engine/coupling/coupling.cpp prepare_drag), and the
// DEM sub-steps only multiply the stored beta by the slip.
//
// A new law: its header beside these (beta with the signature below), a
// value in DragLaw, its name in drag_law_names, a case in drag_law.cpp,
// and its tests (tests/drag_law_test.cpp).

#include <array>

#include "engine/name_table.hpp"
#include <string_view>
#include <utility>

namespace pneumap {

enum class DragLaw { di_felice, wen_yu, gidaspow };

inline constexpr NameTable<DragLaw, 3> drag_law_names = {{
    {"di_felice", DragLaw::di_felice},  // Di Felice (1994), the paper's eqs. 7-11
    {"wen_yu", DragLaw::wen_yu},        // Wen & Yu (1966)
    {"gidaspow", DragLaw::gidaspow},    // Ergun (1952) below eps = 0.8, Wen & Yu above
}};

inline std::string_view drag_law_name(DragLaw law) { return name_of(drag_law_names, law); }

// beta (kg/s) from the gas density (kg/m^3) and viscosity (Pa s), the
// particle radius (m), the porosity it sees and the slip |u - v| (m/s).
using DragCoefficient = double (*)(double rho_f, double mu_f, double radius, double porosity, double slip);

DragCoefficient drag_coefficient_of(DragLaw law);

}  // namespace pneumap
