#include "classifiers/frame_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "classifiers/concentration_grid.hpp"
#include "classifiers/dense_regions.hpp"
#include "classifiers/thresholds.hpp"
#include "classifiers/wall_bed.hpp"

namespace pneumap {
namespace {

// Mean and coefficients of variation of a profile of counts.
void axial_variation(const std::vector<double>& profile, FrameStatistics& s) {
  const double n = static_cast<double>(profile.size());
  double mean = 0, var = 0;
  for (double c : profile) mean += c / n;
  for (double c : profile) var += (c - mean) * (c - mean) / n;
  if (mean <= 0) return;
  const double cv2 = var / (mean * mean);
  s.axial_cv = std::sqrt(cv2);
  s.axial_cv_excess = std::sqrt(std::max(0.0, cv2 - 1.0 / mean));  // Poisson: var = mean
}

double free_height(const PipeGeometry& pipe, double y) {
  const double d = pipe.particle_diameter;
  return pipe.diameter > d ? (y - 0.5 * d) / (pipe.diameter - d) : 0.5;
}

}  // namespace

FrameStatistics frame_statistics(const Frame& frame, const PipeGeometry& pipe) {
  for (const ParticleRecord& p : frame.particles)
    if (const std::string why = outside_pipe(p, pipe); !why.empty()) throw std::invalid_argument(why);

  FrameStatistics s;
  s.t = frame.t;
  const int n = static_cast<int>(frame.particles.size());
  s.particles = n;
  const double d = pipe.particle_diameter, D = pipe.diameter, L = pipe.length;

  // Profiles.
  const int na = std::max(1, static_cast<int>(std::lround(L / (thresholds::axial_bin_pipe_diameters * D))));
  const int nt = std::max(1, static_cast<int>(std::lround(D / d)));
  s.axial_profile.assign(na, 0.0);
  s.transverse_profile.assign(nt, 0.0);
  double centroid = 0, vx = 0;
  for (const ParticleRecord& p : frame.particles) {
    s.axial_profile[std::clamp(static_cast<int>(p.x / L * na), 0, na - 1)] += 1;
    s.transverse_profile[std::clamp(static_cast<int>(p.y / D * nt), 0, nt - 1)] += 1;
    centroid += free_height(pipe, p.y);
    vx += p.vx;
  }
  s.suspension_centroid = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) return s;
  s.centroid_height = centroid / n;
  s.mean_axial_velocity = vx / n;
  axial_variation(s.axial_profile, s);

  // Dense regions.
  const ConcentrationGrid grid = area_fraction_grid(frame, pipe);
  const std::vector<DenseRegion> regions = dense_regions(frame, pipe, grid);
  std::vector<char> in_region(n, 0), in_heap_or_span(n, 0);
  double lengths = 0, heights = 0, heap_length = 0;
  int heap_members = 0;
  for (const DenseRegion& r : regions) {
    const int m = static_cast<int>(r.members.size());
    for (int k : r.members) in_region[k] = 1;
    s.largest_region_share = std::max(s.largest_region_share, static_cast<double>(m) / n);
    lengths += r.length / D;
    heights += r.height / D;
    if (r.spans()) {
      s.spanning_share += static_cast<double>(m) / n;
      s.largest_spanning_share = std::max(s.largest_spanning_share, static_cast<double>(m) / n);
    }
    const bool heap = pipe.horizontal && r.touches_lower && !r.spans() &&
                      r.height >= thresholds::heap_min_height_diameters * d;
    if (heap) {
      ++s.heaps;
      heap_members += m;
      heap_length += r.length;
    }
    if (heap || r.spans())
      for (int k : r.members) in_heap_or_span[k] = 1;
  }
  s.regions = static_cast<int>(regions.size());
  if (s.regions > 0) {
    s.region_length = lengths / s.regions;
    s.region_height = heights / s.regions;
  }
  s.heap_share = static_cast<double>(heap_members) / n;
  s.heap_cover = std::min(1.0, heap_length / L);

  // The bed on the lower wall and the layer in it.
  std::vector<char> in_bed(n, 0);
  if (pipe.horizontal) {
    const WallBed bed = lower_wall_bed(frame, pipe);
    in_bed = bed.in_bed;
    int bed_n = 0, layer_n = 0, layer_on_wall = 0;
    std::vector<double> layer_top(na, -1.0);
    for (int k = 0; k < n; ++k) {
      if (!bed.in_bed[k]) continue;
      ++bed_n;
      if (in_heap_or_span[k]) continue;
      ++layer_n;
      layer_on_wall += bed.on_wall[k];
      const ParticleRecord& p = frame.particles[k];
      double& top = layer_top[std::clamp(static_cast<int>(p.x / L * na), 0, na - 1)];
      top = std::max(top, p.y + 0.5 * d);
    }
    s.bed_share = static_cast<double>(bed_n) / n;
    s.layer_share = static_cast<double>(layer_n) / n;
    s.layer_cover = std::min(1.0, layer_on_wall * d / L);
    double tops = 0;
    int bins = 0;
    for (double top : layer_top)
      if (top > 0) {
        tops += top;
        ++bins;
      }
    if (bins > 0) s.layer_thickness = tops / bins / d;
  }

  // The band along the lower wall, and how the rest stands above it.
  if (pipe.horizontal && D > d) {
    const double band = thresholds::wall_band_diameters * d, free = D - d;
    int in_band = 0, next_band = 0, above = 0;
    double above_height = 0;
    std::vector<char> bin_has(na, 0);
    for (const ParticleRecord& p : frame.particles) {
      const double lift = p.y - 0.5 * d;  // above where it would rest on the wall
      if (lift <= band) {
        ++in_band;
        bin_has[std::clamp(static_cast<int>(p.x / L * na), 0, na - 1)] = 1;
      } else if (free > band) {
        next_band += lift <= 2 * band;
        ++above;
        above_height += (lift - band) / (free - band);
      }
    }
    s.wall_band_share = static_cast<double>(in_band) / n;
    s.wall_band_uniform_share = std::min(1.0, band / free);
    s.wall_band_cover = static_cast<double>(std::count(bin_has.begin(), bin_has.end(), 1)) / na;
    s.wall_band_step = static_cast<double>(in_band) / std::max(next_band, 1);
    s.above_band_centroid = above > 0 ? above_height / above : std::numeric_limits<double>::quiet_NaN();
  }

  // Suspension.
  int suspended = 0;
  double suspended_height = 0;
  for (int k = 0; k < n; ++k) {
    if (in_region[k]) s.dense_ids.push_back(frame.particles[k].id);
    if (in_region[k] || in_bed[k]) continue;
    ++suspended;
    suspended_height += free_height(pipe, frame.particles[k].y);
  }
  s.dense_share = static_cast<double>(s.dense_ids.size()) / n;
  s.suspended_share = static_cast<double>(suspended) / n;
  if (suspended > 0) s.suspension_centroid = suspended_height / suspended;
  std::sort(s.dense_ids.begin(), s.dense_ids.end());
  return s;
}

}  // namespace pneumap
