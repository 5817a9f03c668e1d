#include "classifiers/regime.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "classifiers/thresholds.hpp"

namespace pneumap {
namespace {

namespace th = thresholds;

std::string pct(double share) { return fmt::format("{:.0f} %", 100 * share); }

bool lasting(double persistence) { return std::isnan(persistence) || persistence >= th::min_persistence; }

// Nearly all in suspension and spread along the pipe: homogeneous or dispersed.
bool spread_suspension(const FrameStatistics& s) {
  return s.suspended_share >= th::suspension_min_share && s.axial_cv_excess <= th::spread_max_axial_cv_excess;
}

Decision decide_vertical(const FrameStatistics& s, double persistence) {
  if (s.largest_spanning_share >= th::plug_min_share && lasting(persistence))
    return {"plug", fmt::format("{} of the solids in one dense cluster across the pipe", pct(s.largest_spanning_share))};
  if (spread_suspension(s))
    return {"dispersed", fmt::format("{} in suspension, axial variation {:.2f} beyond random",
                                     pct(s.suspended_share), s.axial_cv_excess)};
  return {"unclassified",
          fmt::format("largest cluster across the pipe {}, {} in suspension, axial variation {:.2f}: neither a plug "
                      "nor a spread suspension",
                      pct(s.largest_spanning_share), pct(s.suspended_share), s.axial_cv_excess)};
}

Decision decide_horizontal(const FrameStatistics& s, double persistence) {
  if (s.largest_spanning_share >= th::plug_min_share && lasting(persistence))
    return {"slug", fmt::format("{} of the solids in one dense cluster spanning the cross-section",
                                pct(s.largest_spanning_share))};
  // On the lower wall, the heaps or the layer carry more: dunes or stratified.
  if (s.heap_share >= th::dunes_min_heap_share && s.heap_share >= s.layer_share && s.heap_cover < th::dunes_max_cover &&
      s.suspended_share >= th::dunes_min_suspended_share && lasting(persistence))
    return {"dunes", fmt::format("{} of the solids in {:.3g} heaps on the lower wall covering {} of it, {} in "
                                 "suspension",
                                 pct(s.heap_share), static_cast<double>(s.heaps), pct(s.heap_cover),
                                 pct(s.suspended_share))};
  const bool thins_upwards = std::isnan(s.suspension_centroid) ||
                             s.suspended_share * s.particles < th::min_region_particles ||
                             s.suspension_centroid < th::layer_max_suspension_centroid;
  if (s.layer_share >= th::layer_min_share && s.layer_cover >= th::layer_min_cover &&
      s.layer_share > s.heap_share && thins_upwards)
    return {"stratified", fmt::format("{} of the solids in a layer {:.1f} d deep along {} of the lower wall, "
                                      "suspension centroid at {:.2f} of the height",
                                      pct(s.layer_share), s.layer_thickness, pct(s.layer_cover),
                                      std::isnan(s.suspension_centroid) ? 0.0 : s.suspension_centroid)};
  // The same layer read from the transverse concentration: saltating
  // particles near the wall, touching or not.
  const bool thins_above_band = std::isnan(s.above_band_centroid) ||
                                (1 - s.wall_band_share) * s.particles < th::min_region_particles ||
                                s.above_band_centroid < th::layer_max_suspension_centroid;
  if (s.wall_band_share >= th::layer_min_share &&
      s.wall_band_share >= th::wall_band_min_excess * s.wall_band_uniform_share &&
      s.wall_band_cover >= th::layer_min_cover && s.wall_band_step >= th::wall_band_min_step &&
      s.wall_band_share > s.heap_share && thins_above_band)
    return {"stratified", fmt::format("{} of the solids within {:.0f} d of the lower wall ({:.1f} times a uniform "
                                      "suspension's share there, {:.1f} times the band above) along {} of it, the "
                                      "rest's centroid at {:.2f} of the height above",
                                      pct(s.wall_band_share), th::wall_band_diameters,
                                      s.wall_band_share / s.wall_band_uniform_share, s.wall_band_step,
                                      pct(s.wall_band_cover),
                                      std::isnan(s.above_band_centroid) ? 0.0 : s.above_band_centroid)};
  if (spread_suspension(s))
    return {"homogeneous", fmt::format("{} in suspension, axial variation {:.2f} beyond random",
                                       pct(s.suspended_share), s.axial_cv_excess)};
  return {"unclassified",
          fmt::format("spanning cluster {}, heaps {} (cover {}), layer {} (cover {}), suspension {}: no regime's "
                      "definition fits",
                      pct(s.largest_spanning_share), pct(s.heap_share), pct(s.heap_cover), pct(s.layer_share),
                      pct(s.layer_cover), pct(s.suspended_share))};
}

// Mean over frames of one statistic, leaving out frames where it is NaN.
template <class Get>
double mean_of(const std::vector<FrameStatistics>& frames, Get get) {
  double sum = 0;
  int n = 0;
  for (const FrameStatistics& f : frames) {
    const double v = get(f);
    if (std::isnan(v)) continue;
    sum += v;
    ++n;
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

void add_profile(std::vector<double>& sum, const std::vector<double>& p, double w) {
  sum.resize(std::max(sum.size(), p.size()), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) sum[k] += w * p[k];
}

}  // namespace

Decision decide_regime(const FrameStatistics& s, double persistence, const PipeGeometry& pipe) {
  if (s.particles < th::min_particles)
    return {"unclassified", fmt::format("{} particles: fewer than {} make no pattern", s.particles, th::min_particles)};
  return pipe.horizontal ? decide_horizontal(s, persistence) : decide_vertical(s, persistence);
}

void RegimeClassifier::add(const Frame& frame) {
  if (!frames_.empty() && frame.t < frames_.back().t)
    throw std::invalid_argument(fmt::format("frame at t = {:g} s comes after t = {:g} s: frames must be in time "
                                            "order", frame.t, frames_.back().t));
  FrameStatistics s = frame_statistics(frame, pipe_);
  if (!frames_.empty()) {
    const std::vector<long long>& before = frames_.back().dense_ids;
    std::vector<long long> both;
    std::set_intersection(before.begin(), before.end(), s.dense_ids.begin(), s.dense_ids.end(),
                          std::back_inserter(both));
    persisting_ += static_cast<long long>(both.size());
    dense_before_ += static_cast<long long>(before.size());
  }
  // Only the previous frame's ids are needed from here on.
  if (!frames_.empty()) frames_.back().dense_ids.clear();
  frames_.push_back(std::move(s));
}

Classification RegimeClassifier::result() const {
  if (frames_.empty()) throw std::logic_error("no frame to classify");
  Classification c;
  c.frames = frames();
  c.window_start = frames_.front().t;
  c.window_end = frames_.back().t;
  c.persistence = dense_before_ > 0 ? static_cast<double>(persisting_) / static_cast<double>(dense_before_)
                                    : std::numeric_limits<double>::quiet_NaN();

  FrameStatistics& m = c.mean;
  const double w = 1.0 / c.frames;
  m.t = c.window_end;
  m.particles = static_cast<int>(std::lround(mean_of(frames_, [](auto& f) { return double(f.particles); })));
  for (const FrameStatistics& f : frames_) {
    add_profile(m.axial_profile, f.axial_profile, w);
    add_profile(m.transverse_profile, f.transverse_profile, w);
  }
#define PNEUMAP_MEAN(field) m.field = mean_of(frames_, [](const FrameStatistics& f) { return double(f.field); })
  PNEUMAP_MEAN(axial_cv);
  PNEUMAP_MEAN(axial_cv_excess);
  PNEUMAP_MEAN(centroid_height);
  PNEUMAP_MEAN(mean_axial_velocity);
  PNEUMAP_MEAN(dense_share);
  PNEUMAP_MEAN(largest_region_share);
  PNEUMAP_MEAN(region_length);
  PNEUMAP_MEAN(region_height);
  PNEUMAP_MEAN(spanning_share);
  PNEUMAP_MEAN(largest_spanning_share);
  PNEUMAP_MEAN(heap_share);
  PNEUMAP_MEAN(heap_cover);
  PNEUMAP_MEAN(bed_share);
  PNEUMAP_MEAN(layer_share);
  PNEUMAP_MEAN(layer_cover);
  PNEUMAP_MEAN(layer_thickness);
  PNEUMAP_MEAN(suspended_share);
  PNEUMAP_MEAN(suspension_centroid);
  PNEUMAP_MEAN(wall_band_share);
  PNEUMAP_MEAN(wall_band_uniform_share);
  PNEUMAP_MEAN(wall_band_cover);
  PNEUMAP_MEAN(wall_band_step);
  PNEUMAP_MEAN(above_band_centroid);
#undef PNEUMAP_MEAN
  const double mean_regions = mean_of(frames_, [](const FrameStatistics& f) { return double(f.regions); });
  const double mean_heaps = mean_of(frames_, [](const FrameStatistics& f) { return double(f.heaps); });
  m.regions = static_cast<int>(std::lround(mean_regions));
  m.heaps = static_cast<int>(std::lround(mean_heaps));

  const Decision window = decide_regime(m, c.persistence, pipe_);
  int agree = 0;
  for (const FrameStatistics& f : frames_) agree += decide_regime(f, c.persistence, pipe_).regime == window.regime;
  c.confidence = static_cast<double>(agree) / c.frames;
  c.regime = window.regime;
  c.reason = window.reason;
  if (c.confidence < th::min_agreement && c.regime != "unclassified") {
    c.reason = fmt::format("{} from the window's means ({}), but only {} of its frames agree", c.regime,
                           window.reason, pct(c.confidence));
    c.regime = "unclassified";
  }

  c.statistics = {{"classified_frames", static_cast<double>(c.frames)},
                  {"window_start", c.window_start},
                  {"window_end", c.window_end},
                  {"particles_classified", mean_of(frames_, [](auto& f) { return double(f.particles); })},
                  {"confidence", c.confidence},
                  {"axial_cv", m.axial_cv},
                  {"axial_cv_excess", m.axial_cv_excess},
                  {"centroid_height", m.centroid_height},
                  {"mean_axial_velocity", m.mean_axial_velocity},
                  {"dense_regions", mean_regions},
                  {"dense_share", m.dense_share},
                  {"largest_region_share", m.largest_region_share},
                  {"region_length_over_D", m.region_length},
                  {"region_height_over_D", m.region_height},
                  {"spanning_share", m.spanning_share},
                  {"largest_spanning_share", m.largest_spanning_share},
                  {"persistence", c.persistence},
                  {"suspended_share", m.suspended_share},
                  {"suspension_centroid", m.suspension_centroid}};
  if (pipe_.horizontal) {
    const std::pair<std::string, double> wall[] = {{"heaps", mean_heaps},
                                                   {"heap_share", m.heap_share},
                                                   {"heap_cover", m.heap_cover},
                                                   {"bed_share", m.bed_share},
                                                   {"layer_share", m.layer_share},
                                                   {"layer_cover", m.layer_cover},
                                                   {"layer_thickness_over_d", m.layer_thickness},
                                                   {"wall_band_share", m.wall_band_share},
                                                   {"wall_band_uniform_share", m.wall_band_uniform_share},
                                                   {"wall_band_cover", m.wall_band_cover},
                                                   {"wall_band_step", m.wall_band_step},
                                                   {"above_band_centroid", m.above_band_centroid}};
    c.statistics.insert(c.statistics.end(), std::begin(wall), std::end(wall));
  }

  for (const FrameStatistics& f : frames_) {
    c.series.push_back({"suspended_share", f.t, f.suspended_share});
    c.series.push_back({"dense_share", f.t, f.dense_share});
    c.series.push_back({"largest_spanning_share", f.t, f.largest_spanning_share});
    c.series.push_back({"dense_regions", f.t, static_cast<double>(f.regions)});
    c.series.push_back({"axial_cv_excess", f.t, f.axial_cv_excess});
    c.series.push_back({"centroid_height", f.t, f.centroid_height});
    if (pipe_.horizontal) {
      c.series.push_back({"heap_share", f.t, f.heap_share});
      c.series.push_back({"layer_share", f.t, f.layer_share});
    }
  }
  return c;
}

}  // namespace pneumap
