#include "classifiers/frames.hpp"

#include <cmath>
#include <fmt/format.h>

namespace pneumap {

std::string outside_pipe(const ParticleRecord& p, const PipeGeometry& pipe) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.vx) || !std::isfinite(p.vy))
    return fmt::format("particle {} has a value that is not finite", p.id);
  if (p.x < 0 || p.x > pipe.length)
    return fmt::format("particle {} at x = {:g} m is outside the pipe's length (0 <= x <= {:g} m)", p.id, p.x,
                       pipe.length);
  if (p.y < 0 || p.y > pipe.diameter)
    return fmt::format("particle {} at y = {:g} m is outside the pipe's walls (0 <= y <= {:g} m)", p.id, p.y,
                       pipe.diameter);
  return "";
}

}  // namespace pneumap
