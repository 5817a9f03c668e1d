#include "classifiers/concentration_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "classifiers/thresholds.hpp"

namespace pneumap {

int ConcentrationGrid::column_of(double x) const {
  return std::clamp(static_cast<int>(std::floor(x / hx)), 0, nx - 1);
}

int ConcentrationGrid::row_of(double y) const { return std::clamp(static_cast<int>(std::floor(y / hy)), 0, ny - 1); }

ConcentrationGrid empty_grid(const PipeGeometry& pipe) {
  ConcentrationGrid g;
  const double target = thresholds::cell_size_diameters * pipe.particle_diameter;
  g.ny = std::max(1, static_cast<int>(std::floor(pipe.diameter / target)));
  g.hy = pipe.diameter / g.ny;
  g.nx = std::max(1, static_cast<int>(std::lround(pipe.length / g.hy)));
  g.hx = pipe.length / g.nx;
  g.area_fraction.assign(static_cast<std::size_t>(g.nx) * g.ny, 0.0);
  return g;
}

namespace {

// Cloud-in-cell along one direction: the two cells whose centres bracket
// position s, and the weight of the upper one. `wrap`: cell n-1 neighbours
// cell 0; otherwise a point beyond the outer centres stays in the end cell.
struct Share {
  int lo, hi;
  double w_hi;
};

Share share_of(double s, double h, int n, bool wrap) {
  const double f = s / h - 0.5;
  const int lo = static_cast<int>(std::floor(f));
  const double w = f - lo;
  if (wrap) return {((lo % n) + n) % n, ((lo + 1) % n + n) % n, w};
  if (lo < 0) return {0, 0, 0.0};
  if (lo >= n - 1) return {n - 1, n - 1, 0.0};
  return {lo, lo + 1, w};
}

}  // namespace

ConcentrationGrid area_fraction_grid(const Frame& frame, const PipeGeometry& pipe) {
  ConcentrationGrid g = empty_grid(pipe);
  const double disc = std::numbers::pi / 4 * pipe.particle_diameter * pipe.particle_diameter;
  const double fraction = disc / (g.hx * g.hy);
  for (const ParticleRecord& p : frame.particles) {
    const Share sx = share_of(p.x, g.hx, g.nx, pipe.periodic);
    const Share sy = share_of(p.y, g.hy, g.ny, false);
    auto add = [&](int i, int j, double w) { g.area_fraction[static_cast<std::size_t>(j) * g.nx + i] += w * fraction; };
    add(sx.lo, sy.lo, (1 - sx.w_hi) * (1 - sy.w_hi));
    add(sx.hi, sy.lo, sx.w_hi * (1 - sy.w_hi));
    add(sx.lo, sy.hi, (1 - sx.w_hi) * sy.w_hi);
    add(sx.hi, sy.hi, sx.w_hi * sy.w_hi);
  }
  return g;
}

}  // namespace pneumap
