#pragma once
// Frames of each flow regime built by construction, with random variation
// in counts, positions, sizes and motion, for testing the classifiers on
// frames no engine made. Structures (heaps, plugs, layers) are packed
// lattices with random spacing and vacancies; suspensions are random
// non-overlapping particles with a chosen height profile. Later frames move
// the structures slowly and the suspension fast, and stir the suspension.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "classifiers/frames.hpp"

namespace pneumap::test {

// The paper's pipe and particles.
inline PipeGeometry paper_pipe(bool horizontal) {
  PipeGeometry p;
  p.horizontal = horizontal;
  p.length = 1.0;
  p.diameter = 0.04;
  p.particle_diameter = 2.8e-3;
  p.periodic = true;
  return p;
}

class FrameBuilder {
 public:
  FrameBuilder(const PipeGeometry& pipe, unsigned seed) : pipe_(pipe), rng_(seed) {
    d_ = pipe.particle_diameter;
    nx_ = std::max(1, static_cast<int>(pipe.length / d_));
    ny_ = std::max(1, static_cast<int>(pipe.diameter / d_));
    grid_.resize(static_cast<std::size_t>(nx_) * ny_);
  }

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double d() const { return d_; }
  const PipeGeometry& pipe() const { return pipe_; }
  int size() const { return static_cast<int>(particles_.size()); }

  // Places a particle unless it would overlap one already there (or leave
  // the pipe across); `structure` particles move together in later frames.
  bool place(double x, double y, double vx, bool structure) {
    x = wrap(x);
    if (y < 0.5 * d_ || y > pipe_.diameter - 0.5 * d_) return false;
    if (overlaps(x, y)) return false;
    grid_[cell(x, y)].push_back(static_cast<int>(particles_.size()));
    particles_.push_back({static_cast<long long>(particles_.size()), x, y, vx, 0.0});
    structure_.push_back(structure);
    return true;
  }

  // A packed lattice (triangular, spacing s in [1.0, 1.03] d, a share of
  // sites left empty) filling x in [x0, x0 + length) (around the periodic
  // end) below the height profile top(x - x0), from the wall at y = 0.
  void packed(double x0, double length, const std::function<double(double)>& top, double vacancy, double vx) {
    const double s = d_ * uniform(1.0, 1.03);
    const double row = s * std::sqrt(3.0) / 2;
    for (int j = 0;; ++j) {
      const double y = 0.5 * d_ + j * row;
      if (y > pipe_.diameter - 0.5 * d_) break;
      for (double u = (j % 2) * 0.5 * s; u < length; u += s) {
        if (y > top(u)) continue;
        if (uniform(0, 1) < vacancy) continue;
        place(x0 + u, y, vx, true);
      }
    }
  }

  // n suspended particles (fewer if the pipe is too full), x uniform, the
  // free height h = (y - d/2)/(D - d) drawn with density proportional to
  // weight(h) <= 1.
  void suspension(int n, const std::function<double(double)>& weight, double vx) {
    for (int placed = 0, tries = 0; placed < n && tries < 200 * n; ++tries) {
      const double h = uniform(0, 1);
      if (uniform(0, 1) > weight(h)) continue;
      const double y = 0.5 * d_ + h * (pipe_.diameter - d_);
      placed += place(uniform(0, pipe_.length), y, vx * uniform(0.8, 1.2), false);
    }
  }

  // Frame k: structures moved by their velocity, suspended particles by
  // theirs and stirred across (a random walk of about half a diameter per
  // frame, reflected at the walls).
  std::vector<Frame> frames(int count, double dt) {
    std::vector<Frame> out;
    std::vector<ParticleRecord> now = particles_;
    for (int k = 0; k < count; ++k) {
      Frame f;
      f.t = k * dt;
      f.particles = now;
      out.push_back(f);
      for (std::size_t i = 0; i < now.size(); ++i) {
        now[i].x = wrap(now[i].x + now[i].vx * dt);
        if (structure_[i]) continue;
        double y = now[i].y + 0.5 * d_ * std::normal_distribution<double>(0, 1)(rng_);
        const double lo = 0.5 * d_, hi = pipe_.diameter - 0.5 * d_;
        if (y < lo) y = 2 * lo - y;
        if (y > hi) y = 2 * hi - y;
        now[i].y = std::clamp(y, lo, hi);
      }
    }
    return out;
  }

 private:
  double wrap(double x) const {
    x = std::fmod(x, pipe_.length);
    return x < 0 ? x + pipe_.length : x;
  }
  std::size_t cell(double x, double y) const {
    const int i = std::clamp(static_cast<int>(x / pipe_.length * nx_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(y / pipe_.diameter * ny_), 0, ny_ - 1);
    return static_cast<std::size_t>(j) * nx_ + i;
  }
  bool overlaps(double x, double y) const {
    const int i0 = std::clamp(static_cast<int>(x / pipe_.length * nx_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>(y / pipe_.diameter * ny_), 0, ny_ - 1);
    for (int dj = -1; dj <= 1; ++dj) {
      const int j = j0 + dj;
      if (j < 0 || j >= ny_) continue;
      for (int di = -1; di <= 1; ++di) {
        const int i = ((i0 + di) % nx_ + nx_) % nx_;
        for (int q : grid_[static_cast<std::size_t>(j) * nx_ + i]) {
          double dx = std::abs(particles_[q].x - x);
          dx = std::min(dx, pipe_.length - dx);
          const double dy = particles_[q].y - y;
          if (dx * dx + dy * dy < 0.999 * d_ * d_) return true;
        }
      }
    }
    return false;
  }

  PipeGeometry pipe_;
  std::mt19937 rng_;
  double d_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> grid_;
  std::vector<ParticleRecord> particles_;
  std::vector<bool> structure_;
};

inline double flat(double) { return 1.0; }

// The most particles a suspension with height density weight(h) (peak 1)
// may hold and stay dilute: a disc-area fraction of at most 0.2 where it
// is densest, so what the generators call suspension is one.
inline int dilute_limit(const PipeGeometry& pipe, const std::function<double(double)>& weight) {
  double integral = 0;
  for (int k = 0; k < 1000; ++k) integral += weight((k + 0.5) / 1000) / 1000;
  const double disc = std::numbers::pi / 4 * pipe.particle_diameter * pipe.particle_diameter;
  return static_cast<int>(0.2 * pipe.length * (pipe.diameter - pipe.particle_diameter) * integral / disc);
}

// --- The regimes --------------------------------------------------------
// Each returns `count` frames 0.01 s apart.

// Homogeneous (horizontal) or dispersed (vertical): a uniform suspension of
// 150-1200 particles moving at 5-20 m/s.
inline std::vector<Frame> uniform_suspension(const PipeGeometry& pipe, unsigned seed, int count = 6) {
  FrameBuilder b(pipe, seed);
  b.suspension(b.integer(150, 1200), flat, b.uniform(5, 20));
  return b.frames(count, 0.01);
}

// Stratified: a layer one or two particles deep along 80-100 % of the
// lower wall (its gaps at random), under a suspension of 0.2-0.8 times the
// layer's count (at most what stays dilute) thinning upwards exponentially
// (scale 0.15-0.4 of the height).
inline std::vector<Frame> stratified_layer(const PipeGeometry& pipe, unsigned seed, int count = 6) {
  FrameBuilder b(pipe, seed);
  const double cover = b.uniform(0.8, 1.0), top = b.d() * (b.integer(0, 1) == 0 ? 0.6 : 1.5);
  const int gaps = b.integer(1, 4);
  const double gap = (1 - cover) * pipe.length / gaps, piece = cover * pipe.length / gaps;
  const double x0 = b.uniform(0, pipe.length), v_layer = b.uniform(0.1, 1.0);
  for (int g = 0; g < gaps; ++g)
    b.packed(x0 + g * (piece + gap), piece, [&](double) { return top; }, b.uniform(0.0, 0.1), v_layer);
  const double scale = b.uniform(0.15, 0.4);
  const auto thinning = [&](double h) { return std::exp(-h / scale); };
  b.suspension(std::min(static_cast<int>(b.size() * b.uniform(0.2, 0.8)), test::dilute_limit(pipe, thinning)),
               thinning, b.uniform(5, 15));
  return b.frames(count, 0.01);
}

// Homogeneous with gravity's gradient: a suspension of 300-1200 particles
// thinning upwards smoothly, exp(-h / scale) with scale 0.3-0.45 of the
// height (between the two 2 d bands by the wall a factor of 1.4-1.65), at
// 10-25 m/s: 30-40 % of it within 2 d of the lower wall, but no step there.
inline std::vector<Frame> thinning_suspension(const PipeGeometry& pipe, unsigned seed, int count = 6) {
  FrameBuilder b(pipe, seed);
  const double scale = b.uniform(0.3, 0.45);
  const auto thinning = [&](double h) { return std::exp(-h / scale); };
  b.suspension(std::min(b.integer(300, 1200), test::dilute_limit(pipe, thinning)), thinning, b.uniform(10, 25));
  return b.frames(count, 0.01);
}

// Stratified without contacts: 200-500 saltating particles within two
// diameters of the lower wall, none touching another or the wall (centres
// at least 1.15 d apart and 0.15-2 d above where they would rest), along
// the whole pipe, under a suspension of 0.2-0.6 times their count thinning
// upwards exponentially (scale 0.15-0.3 of the height). Held in their
// band over the frames (they hop along it, not out of it).
inline std::vector<Frame> saltating_layer(const PipeGeometry& pipe, unsigned seed, int count = 6) {
  FrameBuilder b(pipe, seed);
  const double d = b.d();
  const int want = b.integer(200, 500);
  const double v = b.uniform(2, 8);
  std::vector<std::pair<double, double>> placed;
  for (int tries = 0; static_cast<int>(placed.size()) < want && tries < 200 * want; ++tries) {
    const double x = b.uniform(0, pipe.length), y = 0.5 * d + d * b.uniform(0.15, 2.0);
    bool apart = true;
    for (const auto& [px, py] : placed) {
      double dx = std::abs(px - x);
      dx = std::min(dx, pipe.length - dx);
      if (dx * dx + (py - y) * (py - y) < 1.15 * 1.15 * d * d) {
        apart = false;
        break;
      }
    }
    if (apart && b.place(x, y, v * b.uniform(0.8, 1.2), true)) placed.push_back({x, y});
  }
  const double scale = b.uniform(0.15, 0.3);
  const auto thinning = [&](double h) { return std::exp(-h / scale); };
  b.suspension(std::min(static_cast<int>(b.size() * b.uniform(0.2, 0.6)), test::dilute_limit(pipe, thinning)),
               thinning, b.uniform(5, 15));
  return b.frames(count, 0.01);
}

// Dunes: 2-3 separate heaps on the lower wall, each 3-5 D long and
// 0.4-0.7 D high (triangular or rounded), covering at most 60 % of the
// pipe, under a dilute suspension of 0.7-1.5 times the heaps' count, uniform
// or thinning.
inline std::vector<Frame> dunes(const PipeGeometry& pipe, unsigned seed, int count = 6) {
  FrameBuilder b(pipe, seed);
  const double D = pipe.diameter, L = pipe.length;
  const int heaps = b.integer(2, 3);
  double x = b.uniform(0, L);
  double used = 0;
  for (int k = 0; k < heaps; ++k) {
    const double base = std::min(b.uniform(3, 5) * D, 0.6 * L / heaps);
    const double height = b.uniform(0.4, 0.7) * D;
    const bool rounded = b.integer(0, 1) == 1;
    b.packed(x, base,
             [&](double u) {
               const double s = 1 - std::abs(2 * u / base - 1);  // 0 at the ends, 1 in the middle
               return height * (rounded ? std::sqrt(std::max(0.0, s)) : s);
             },
             b.uniform(0.0, 0.08), b.uniform(0.2, 2.0));
    used += base;
    x += base + (L - 0.6 * L) / heaps * b.uniform(0.5, 1.0) + (0.6 * L / heaps - base);
  }
  const int in_heaps = b.size();
  const bool thins = b.integer(0, 1) == 1;
  const auto profile = [&](double h) { return thins ? std::exp(-h / 0.6) : 1.0; };
  b.suspension(std::min(static_cast<int>(in_heaps * b.uniform(0.7, 1.5)), test::dilute_limit(pipe, profile)),
               profile, b.uniform(5, 15));
  return b.frames(count, 0.01);
}

// Slug (horizontal) or plug (vertical): one packed block filling the
// cross-section, 3-8 D long, holding most of the 800-2000 particles, the
// rest in suspension (and, horizontally, perhaps a thin layer). With
// `straddle` the block crosses the periodic end.
inline std::vector<Frame> plug(const PipeGeometry& pipe, unsigned seed, bool straddle, int count = 6) {
  FrameBuilder b(pipe, seed);
  const double D = pipe.diameter, L = pipe.length;
  const double length = b.uniform(3, 8) * D;
  const double x0 = straddle ? L - b.uniform(0.2, 0.8) * length : b.uniform(0, L - length);
  b.packed(x0, length, [&](double) { return D; }, b.uniform(0.0, 0.08), b.uniform(0.5, 3.0));
  const int in_plug = b.size();
  const int rest = static_cast<int>(in_plug * b.uniform(0.1, 0.6));
  if (pipe.horizontal && b.integer(0, 1) == 1) {
    b.packed(x0 + length + 2 * b.d(), b.uniform(0.1, 0.3) * L, [&](double) { return 0.6 * b.d(); }, 0.05, 0.3);
    b.suspension(std::max(0, rest - (b.size() - in_plug)), flat, b.uniform(5, 15));
  } else {
    b.suspension(rest, flat, b.uniform(5, 15));
  }
  return b.frames(count, 0.01);
}

}  // namespace pneumap::test
