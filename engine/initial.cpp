#include "initial.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <unordered_map>

namespace pneumap {

bool periodic_at_start(const SceneParams& s) {
  return s.pipe.ends == Ends::periodic ||
         (s.pipe.ends == Ends::closed_until_gas && s.gas.enabled && s.gas.start <= 0.0);
}

namespace {

std::string fmt_m(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

// A square lattice of spacing s*d filling the width from x = 0 onwards, the
// columns centred across the pipe. A seeded jitter of up to (s - 1) d / 4 in
// each direction breaks the lattice's symmetry (a perfect square stack
// settles as unphysical straight columns) and never makes two particles touch.
std::vector<ParticleInit> place_block(const SceneParams& s) {
  const double d = s.particles.diameter;
  const double pitch = s.particles.spacing * d;
  const double width = s.pipe.diameter;
  const int across = static_cast<int>(std::floor((width - d) / pitch + 1e-9)) + 1;
  const int n = s.particles.count;
  const int rows = (n + across - 1) / across;
  const double x_first = std::max(0.5 * pitch, 0.5 * d);
  const double needed = x_first + (rows - 1) * pitch + 0.5 * d;
  if (needed > s.pipe.length)
    throw PlacementError("a block of " + std::to_string(n) + " particles, " + std::to_string(across) +
                         " across at spacing " + std::to_string(s.particles.spacing) + " d, needs " +
                         fmt_m(needed) + " of pipe; the pipe is " + fmt_m(s.pipe.length) +
                         " long (lower the spacing or the count, or use init: random)");
  const double y_first = 0.5 * (width - (across - 1) * pitch);
  const double jitter = 0.25 * (s.particles.spacing - 1.0) * d;
  std::mt19937_64 rng(s.particles.seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<ParticleInit> out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) {
    ParticleInit p;
    p.x = x_first + (k / across) * pitch;
    p.y = y_first + (k % across) * pitch;
    if (jitter > 0) {
      p.x += u(rng);
      p.y += u(rng);
    }
    // Keep the first row clear of the end wall and the outer columns of the
    // side walls whatever the jitter drew.
    p.x = std::max(p.x, 0.5 * d);
    p.y = std::clamp(p.y, 0.5 * d, width - 0.5 * d);
    out.push_back(p);
  }
  return out;
}

// A cell grid of side >= d over the pipe; each cell keeps the particles
// placed in it, so an overlap test looks at 9 cells, never at all pairs.
class PlacementGrid {
 public:
  PlacementGrid(const SceneParams& s, bool periodic)
      : d_(s.particles.diameter), length_(s.pipe.length), periodic_(periodic) {
    nx_ = std::max(1, static_cast<int>(std::floor(s.pipe.length / d_)));
    ny_ = std::max(1, static_cast<int>(std::floor(s.pipe.diameter / d_)));
    hx_ = s.pipe.length / nx_;
    hy_ = s.pipe.diameter / ny_;
    cells_.resize(static_cast<size_t>(nx_) * ny_);
  }
  int cell_x(double x) const { return std::clamp(static_cast<int>(std::floor(x / hx_)), 0, nx_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>(std::floor(y / hy_)), 0, ny_ - 1); }

  // The first placed particle that overlaps (x, y) by more than `tol` d, or -1.
  int overlapping(const std::vector<ParticleInit>& ps, double x, double y, double tol) const {
    const int cx = cell_x(x), cy = cell_y(y);
    const double reach = d_ * (1.0 - tol);
    for (int dy = -1; dy <= 1; ++dy) {
      const int iy = cy + dy;
      if (iy < 0 || iy >= ny_) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        int ix = cx + dx;
        if (periodic_) ix = (ix + nx_) % nx_;
        else if (ix < 0 || ix >= nx_) continue;
        for (int k : cells_[static_cast<size_t>(iy) * nx_ + ix]) {
          double ddx = ps[k].x - x;
          if (periodic_) ddx -= length_ * std::round(ddx / length_);
          const double ddy = ps[k].y - y;
          if (ddx * ddx + ddy * ddy < reach * reach) return k;
        }
      }
    }
    return -1;
  }
  void add(int k, double x, double y) { cells_[static_cast<size_t>(cell_y(y)) * nx_ + cell_x(x)].push_back(k); }

 private:
  double d_, length_;
  bool periodic_;
  int nx_ = 1, ny_ = 1;
  double hx_ = 1, hy_ = 1;
  std::vector<std::vector<int>> cells_;
};

// Random sequential addition inside the pipe, over x in [0, length)
// (the whole pipe unless poured_length says less).
std::vector<ParticleInit> place_random(const SceneParams& s, double length) {
  const double d = s.particles.diameter, r = 0.5 * d;
  const bool periodic = periodic_at_start(s) && length >= s.pipe.length;
  const double x_lo = periodic ? 0.0 : r, x_hi = periodic ? length : length - r;
  const double y_lo = r, y_hi = s.pipe.diameter - r;
  std::mt19937_64 rng(s.particles.seed);
  std::uniform_real_distribution<double> ux(x_lo, x_hi), uy(y_lo, y_hi);
  PlacementGrid grid(s, periodic);
  std::vector<ParticleInit> out;
  out.reserve(s.particles.count);
  constexpr int tries_per_particle = 10000;
  for (int k = 0; k < s.particles.count; ++k) {
    int t = 0;
    for (; t < tries_per_particle; ++t) {
      const double x = ux(rng), y = uy(rng);
      if (grid.overlapping(out, x, y, 0.0) >= 0) continue;
      ParticleInit p;
      p.x = x;
      p.y = y;
      grid.add(k, x, y);
      out.push_back(p);
      break;
    }
    if (t == tries_per_particle)
      throw PlacementError("random placement found no free place for particle " + std::to_string(k + 1) +
                           " of " + std::to_string(s.particles.count) + " after " +
                           std::to_string(tries_per_particle) +
                           " tries: the pipe is too full for random placement (use init: block)");
  }
  return out;
}

}  // namespace

double poured_length(const SceneParams& s) {
  const double d = s.particles.diameter;
  const double area = s.particles.count * std::numbers::pi / 4 * d * d;
  return std::min(s.pipe.length, area / (poured_area_fraction * s.pipe.diameter));
}

std::vector<ParticleInit> place_particles(const SceneParams& s) {
  switch (s.particles.init) {
    case InitKind::block: return place_block(s);
    case InitKind::random: return place_random(s, s.pipe.length);
    case InitKind::poured: return place_random(s, poured_length(s));
    case InitKind::list:
    case InitKind::file: return s.particles.list;
  }
  return {};
}

std::vector<PlacementProblem> check_placement(const SceneParams& s, const std::vector<ParticleInit>& ps) {
  std::vector<PlacementProblem> problems;
  const double d = s.particles.diameter, r = 0.5 * d;
  const bool periodic = periodic_at_start(s);
  // A relative tolerance: particles read back from a frames file of a
  // settled bed touch with overlaps of a fraction of a percent of d.
  constexpr double overlap_tolerance = 0.02;
  const double slack = overlap_tolerance * d;
  PlacementGrid grid(s, periodic);
  for (int k = 0; k < static_cast<int>(ps.size()); ++k) {
    const ParticleInit& p = ps[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.vx) || !std::isfinite(p.vy) ||
        !std::isfinite(p.omega)) {
      problems.push_back({k, -1, "non-finite position or velocity"});
      continue;
    }
    const bool in_y = p.y >= r - slack && p.y <= s.pipe.diameter - r + slack;
    const bool in_x = periodic ? (p.x >= 0.0 && p.x < s.pipe.length)
                               : (p.x >= r - slack && p.x <= s.pipe.length - r + slack);
    if (!in_x || !in_y) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "particle at (%.6g, %.6g) m is outside the pipe: centres must lie in x %s, y [%.6g, %.6g]",
                    p.x, p.y, periodic ? "[0, length)" : "[R, length - R]", r, s.pipe.diameter - r);
      problems.push_back({k, -1, buf});
      continue;
    }
    const int other = grid.overlapping(ps, p.x, p.y, overlap_tolerance);
    if (other >= 0) {
      problems.push_back({k, other, "particle overlaps particle " + std::to_string(other + 1) + " (row " +
                                        std::to_string(other + 1) + ")"});
      continue;
    }
    grid.add(k, p.x, p.y);
  }
  return problems;
}

}  // namespace pneumap
