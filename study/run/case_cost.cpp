#include "study/run/case_cost.hpp"

#include <algorithm>
#include <cmath>

namespace pneumap {

double estimated_case_seconds(const SceneParams& s) {
  const double steps = s.time.dt > 0 ? s.time.duration / s.time.dt : 0.0;
  double seconds = kSecondsPerParticleStep * s.particles.count * steps;
  if (s.gas.enabled && s.gas.cell > 0 && s.time.fluid_cfl > 0) {
    const GasGrid grid = gas_grid_of(s);
    const double cells = static_cast<double>(grid.nx) * grid.ny;
    const double gas_time = std::max(0.0, s.time.duration - s.gas.start);
    const double fluid_steps = s.time.fluid_dt_auto
                                   ? gas_time * std::abs(s.gas.velocity) / (s.time.fluid_cfl * s.gas.cell)
                                   : gas_time / s.time.fluid_dt;
    seconds += kSecondsPerCellStep * cells * fluid_steps;
  }
  return seconds;
}

}  // namespace pneumap
