#pragma once
// The contact loops: particle-particle over the neighbour list and
// particle-wall over the particles near a wall. Each is a template over the
// normal law and the terms a scene may leave out; the engine picks one
// instantiation when the run is built (select_pair_kernel), so a term the
// scene does not use costs nothing per contact and no call is made per pair.

#include <cstdint>

#include "engine/contact/contact_model.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace pneumap {

struct ContactContext {
  ContactModel pair;
  ContactModel wall;
  double radius = 0;  // m, R
  double dt = 0;      // s
  double length = 0;  // m, pipe length (periodic image distance)
  double width = 0;   // m, pipe diameter
  int threads = 1;    // OpenMP threads of the pair loop (sim --threads)
  // Rough pipe walls (ContactTerms::rough_walls; wall_roughness.hpp): the
  // standard deviation of the virtual wall's inclination (rad), the seed
  // of its draws and the step being taken (their counter).
  double wall_roughness = 0;
  std::uint64_t roughness_seed = 0;
  long step = 0;
};

// What the contact stages saw in a step: the stability watch reads it.
struct ContactWatch {
  double max_overlap = 0;
  long sliding_contacts = 0;        // contacts at the Coulomb limit in the step
  double wall_fx = 0, wall_fy = 0;  // N, total force of the walls on the particles
};

using PairKernel = void (*)(Particles&, NeighbourList&, const ContactContext&, ContactWatch&);
using WallKernel = void (*)(Particles&, NeighbourList&, const ContactContext&, ContactWatch&);

// Which optional terms a contact kernel carries.
struct ContactTerms {
  bool tangential = false;  // Coulomb friction (and the tangential spring's history)
  bool cohesion = false;
  bool rolling = false;     // eq. (12)
  bool onset = false;       // eq. (13)
  bool central_dashpot = false;  // time.dashpot_velocity: central (dashpot_velocity.hpp)
  bool rough_walls = false;      // wall kernels only: wall.roughness > 0 (wall_roughness.hpp)
};

PairKernel select_pair_kernel(const ContactModel& law, const ContactTerms& terms, bool periodic);
WallKernel select_wall_kernel(const ContactModel& law, const ContactTerms& terms, bool end_walls);

// The kernel tables of one law, one translation unit each (kernels_<law>.cpp).
template <class Law>
PairKernel pair_kernel_of(unsigned bits);
template <class Law>
WallKernel wall_kernel_of(unsigned bits);

}  // namespace pneumap
