#include "classifiers/wall_bed.hpp"

#include <algorithm>
#include <cmath>

#include "classifiers/thresholds.hpp"

namespace pneumap {

WallBed lower_wall_bed(const Frame& frame, const PipeGeometry& pipe) {
  const int n = static_cast<int>(frame.particles.size());
  const double d = pipe.particle_diameter;
  const double touch = (1 + thresholds::contact_gap_diameters) * d;
  WallBed bed{std::vector<char>(n, 0), std::vector<char>(n, 0)};

  // Particles binned in cells at least `touch` wide: contacts are with the
  // 3 x 3 cells around.
  const int nx = std::max(1, static_cast<int>(std::floor(pipe.length / touch)));
  const int ny = std::max(1, static_cast<int>(std::floor(pipe.diameter / touch)));
  const double hx = pipe.length / nx, hy = pipe.diameter / ny;
  std::vector<std::vector<int>> cell(static_cast<std::size_t>(nx) * ny);
  auto cx = [&](double x) { return std::clamp(static_cast<int>(x / hx), 0, nx - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>(y / hy), 0, ny - 1); };
  for (int k = 0; k < n; ++k) cell[cy(frame.particles[k].y) * nx + cx(frame.particles[k].x)].push_back(k);

  std::vector<int> front;
  for (int k = 0; k < n; ++k)
    if (frame.particles[k].y - 0.5 * d <= thresholds::contact_gap_diameters * d) {
      bed.on_wall[k] = bed.in_bed[k] = 1;
      front.push_back(k);
    }
  while (!front.empty()) {
    const int k = front.back();
    front.pop_back();
    const ParticleRecord& p = frame.particles[k];
    const int i0 = cx(p.x), j0 = cy(p.y);
    for (int dj = -1; dj <= 1; ++dj) {
      const int j = j0 + dj;
      if (j < 0 || j >= ny) continue;
      for (int di = -1; di <= 1; ++di) {
        int i = i0 + di;
        if (i < 0 || i >= nx) {
          if (!pipe.periodic) continue;
          i = (i + nx) % nx;
        }
        for (int q : cell[j * nx + i]) {
          if (bed.in_bed[q]) continue;
          double dx = std::abs(frame.particles[q].x - p.x);
          if (pipe.periodic) dx = std::min(dx, pipe.length - dx);
          const double dy = frame.particles[q].y - p.y;
          if (dx * dx + dy * dy <= touch * touch) {
            bed.in_bed[q] = 1;
            front.push_back(q);
          }
        }
      }
    }
  }
  return bed;
}

}  // namespace pneumap
