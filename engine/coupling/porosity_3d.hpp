#pragma once
// From the particles in the plane to the porosity the gas sees
// (gas.porosity_3d). The paper's pseudo-3D reading gives each cell a
// depth of one particle diameter and counts the spheres' volume in it
// (slab: eps = 1 - sum V_p / (h^2 d)); a close-packed plane is then
// 1 - 0.9069 * 2/3 = 0.40 porous, where real packed beds are 0.26-0.45.
// Hoomans et al. (1996) instead take the plane's area fraction
// 1 - eps_2D (each sphere's disc, pi d^2 / 4, over h^2: 3/2 of the slab's
// solid fraction) and map it so that the hexagonal plane becomes the fcc
// crystal (0.2595):
//
//   eps_3D = 1 - (2 / sqrt(pi sqrt 3)) (1 - eps_2D)^(3/2).
//
// Dilute cells become more porous (slab 0.95 -> 0.982, 0.80 -> 0.859),
// the two readings meet near 0.60, and a packed bed becomes denser to the
// gas (0.40 -> 0.268), the drag of eqs. 7-11 growing with it. With hoomans the cells' solid no longer
// adds up to the particles' volume: the conversion is of the packing, not
// of the volume.

#include <cmath>
#include <numbers>

#include "engine/name_table.hpp"

namespace pneumap {

enum class Porosity3d { slab, hoomans };

inline constexpr NameTable<Porosity3d, 2> porosity_3d_names = {{
    {"slab", Porosity3d::slab},        // the paper's pseudo-3D slab of depth d
    {"hoomans", Porosity3d::hoomans},  // Hoomans et al. (1996), from the area fraction
}};

// eps_3D from the slab porosity of a cell.
inline double hoomans_porosity(double slab_porosity) {
  const double area_fraction = 1.5 * (1.0 - slab_porosity);
  if (area_fraction <= 0.0) return 1.0;
  const double c = 2.0 / std::sqrt(std::numbers::pi * std::sqrt(3.0));
  return 1.0 - c * std::pow(area_fraction, 1.5);
}

// The floor below which a cell's porosity is not taken (coupling.hpp): it
// keeps eps^-chi finite when a cell's count fluctuates past any real
// packing. Slab: below the close-packed plane's 0.40. Hoomans: below fcc's
// 0.26.
constexpr double porosity_floor_of(Porosity3d p) { return p == Porosity3d::slab ? 0.35 : 0.2; }

}  // namespace pneumap
