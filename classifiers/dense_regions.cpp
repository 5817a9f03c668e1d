#include "classifiers/dense_regions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "classifiers/thresholds.hpp"

namespace pneumap {

double axial_extent(std::vector<double> xs, double d, double length, bool wrap) {
  if (xs.empty()) return 0;
  std::sort(xs.begin(), xs.end());
  double extent = xs.back() - xs.front();
  if (wrap) {
    double gap = length - extent;  // the gap across the end
    for (std::size_t k = 1; k < xs.size(); ++k) gap = std::max(gap, xs[k] - xs[k - 1]);
    extent = length - gap;
  }
  return std::min(length, extent + d);
}

namespace {

// Union-find over cells.
struct Components {
  std::vector<int> parent;
  explicit Components(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int root(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[root(a)] = root(b); }
};

}  // namespace

std::vector<DenseRegion> dense_regions(const Frame& frame, const PipeGeometry& pipe, const ConcentrationGrid& g) {
  const int n = g.nx * g.ny;
  std::vector<char> dense(n);
  for (int c = 0; c < n; ++c) dense[c] = g.area_fraction[c] >= thresholds::dense_area_fraction;
  Components cells(n);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int c = j * g.nx + i;
      if (!dense[c]) continue;
      const int right = i + 1 < g.nx ? c + 1 : (pipe.periodic && g.nx > 1 ? j * g.nx : -1);
      if (right >= 0 && dense[right]) cells.join(c, right);
      if (j + 1 < g.ny && dense[c + g.nx]) cells.join(c, c + g.nx);
    }

  // Regions in the order of their first cell, so the result is reproducible.
  std::vector<int> region_of_root(n, -1);
  std::vector<DenseRegion> regions;
  for (int c = 0; c < n; ++c) {
    if (!dense[c]) continue;
    const int r = cells.root(c);
    if (region_of_root[r] < 0) {
      region_of_root[r] = static_cast<int>(regions.size());
      regions.emplace_back();
    }
    DenseRegion& region = regions[region_of_root[r]];
    const int j = c / g.nx;
    region.touches_lower = region.touches_lower || j == 0;
    region.touches_upper = region.touches_upper || j == g.ny - 1;
  }
  for (int k = 0; k < static_cast<int>(frame.particles.size()); ++k) {
    const ParticleRecord& p = frame.particles[k];
    const int c = g.row_of(p.y) * g.nx + g.column_of(p.x);
    if (dense[c]) regions[region_of_root[cells.root(c)]].members.push_back(k);
  }

  const double d = pipe.particle_diameter;
  // Heights are measured over stretches this many columns long.
  const int window = std::clamp(static_cast<int>(std::lround(thresholds::height_window_pipe_diameters *
                                                              pipe.diameter / g.hx)), 1, g.nx);
  std::vector<double> col_lo(g.nx), col_hi(g.nx);
  std::vector<DenseRegion> kept;
  for (DenseRegion& region : regions) {
    if (static_cast<int>(region.members.size()) < thresholds::min_region_particles) continue;
    std::vector<double> xs;
    double lo = pipe.diameter;
    std::fill(col_lo.begin(), col_lo.end(), pipe.diameter);
    std::fill(col_hi.begin(), col_hi.end(), -1.0);
    for (int k : region.members) {
      const ParticleRecord& p = frame.particles[k];
      xs.push_back(p.x);
      lo = std::min(lo, p.y);
      const int i = g.column_of(p.x);
      col_lo[i] = std::min(col_lo[i], p.y);
      col_hi[i] = std::max(col_hi[i], p.y);
    }
    region.length = axial_extent(std::move(xs), d, pipe.length, pipe.periodic);
    region.bottom = std::max(0.0, lo - 0.5 * d);
    // The thickest stretch: the mean over `window` neighbouring columns of
    // each column's thickness (0 where the region is absent), so a single
    // cell standing out of a layer does not make it a heap.
    const int span = pipe.periodic ? g.nx : g.nx - window + 1;
    for (int start = 0; start < std::max(1, span); ++start) {
      double sum = 0;
      for (int w = 0; w < window; ++w) {
        const int i = (start + w) % g.nx;
        if (col_hi[i] >= 0) sum += col_hi[i] - col_lo[i] + d;
      }
      region.height = std::max(region.height, sum / window);
    }
    region.height = std::min(pipe.diameter, region.height);
    kept.push_back(std::move(region));
  }
  return kept;
}

}  // namespace pneumap
