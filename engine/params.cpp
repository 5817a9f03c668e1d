#include "params.hpp"

#include <cmath>
#include <numbers>

namespace pneumap {

double particle_mass(const ParticleParams& p) {
  return p.density * std::numbers::pi * p.diameter * p.diameter * p.diameter / 6.0;
}

double particle_inertia(const ParticleParams& p) {
  const double r = 0.5 * p.diameter;
  return 0.4 * particle_mass(p) * r * r;
}

// Pseudo-3D volumes (the paper's assumption, docs/scene.md): the pipe is length x diameter x thickness,
// a particle is a sphere of its diameter.
static double particle_volume_share(const SceneParams& s) {
  const double d = s.particles.diameter;
  const double v_particle = std::numbers::pi * d * d * d / 6.0;
  const double v_pipe = s.pipe.length * s.pipe.diameter * s.pipe.thickness;
  return v_particle / v_pipe;
}

double loading_of_count(const SceneParams& s, int count) {
  return count * particle_volume_share(s) / max_packing_fraction;
}

int count_of_loading(const SceneParams& s, double loading) {
  return static_cast<int>(std::lround(loading * max_packing_fraction / particle_volume_share(s)));
}

GasGrid gas_grid_of(const SceneParams& s) {
  GasGrid grid;
  grid.h = s.gas.cell;
  grid.nx = static_cast<int>(std::lround(s.pipe.length / grid.h));
  grid.ny = static_cast<int>(std::lround(s.pipe.diameter / grid.h));
  grid.thickness = s.pipe.thickness;
  return grid;
}

}  // namespace pneumap
