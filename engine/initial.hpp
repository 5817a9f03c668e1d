#pragma once
// Initial particle placement: a block lattice, random and poured places, and the checks
// that every listed or read particle lies inside the pipe and overlaps none.

#include <stdexcept>
#include <string>
#include <vector>

#include "params.hpp"

namespace pneumap {

struct PlacementError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Places s.particles.count particles for init block, random or poured; returns
// s.particles.list for list and file. Throws PlacementError when the
// particles cannot be placed (block longer than the pipe, random too dense).
std::vector<ParticleInit> place_particles(const SceneParams& s);

// init: poured. The particles are rained into the pipe from random places
// (random sequential addition) over the length, from x = 0, that holds
// them at this solid area fraction across the whole diameter: loose enough
// that every particle finds a place within a few tries (random sequential
// addition of disks jams only at 0.547), so each falls from its own
// height and the heap they settle into before the gas starts is
// disordered, unlike the block's lattice, yet lies at the same end.
inline constexpr double poured_area_fraction = 0.35;
double poured_length(const SceneParams& s);  // m, at most the pipe's length

struct PlacementProblem {
  int index;            // row of the offending particle
  int other = -1;       // the particle it overlaps, if any
  std::string message;
};

// Particles outside the pipe (walls at y = R .. D - R; end walls at
// x = R .. L - R unless the ends are periodic from t = 0) and overlapping
// pairs, found with a cell grid.
std::vector<PlacementProblem> check_placement(const SceneParams& s,
                                              const std::vector<ParticleInit>& particles);

// Whether the ends are periodic at t = 0.
bool periodic_at_start(const SceneParams& s);

}  // namespace pneumap
