#pragma once
// The concentration statistics of one frame, from positions (and the axial
// velocity) alone. Shares are fractions of the frame's particles; lengths
// are in pipe diameters D unless named otherwise.

#include <vector>

#include "classifiers/frames.hpp"

namespace pneumap {

struct FrameStatistics {
  double t = 0;
  int particles = 0;

  // Profiles: particles per bin; each sums to `particles`.
  std::vector<double> axial_profile;       // bins one pipe diameter long, around the periodic end
  std::vector<double> transverse_profile;  // bins about one particle diameter across, from y = 0
  double axial_cv = 0;          // standard deviation / mean of the axial profile
  double axial_cv_excess = 0;   // sqrt(max(0, cv^2 - 1/mean)): the part beyond Poisson scatter
  double centroid_height = 0;   // mean (y - d/2) / (D - d): 0 on the wall at y = 0, 1 on the other, 0.5 uniform
  double mean_axial_velocity = 0;  // m/s, the solids' mean vx

  // Dense regions (dense_regions.hpp).
  int regions = 0;
  double dense_share = 0;             // in any dense region
  double largest_region_share = 0;
  double region_length = 0;           // mean over the regions, / D
  double region_height = 0;           // mean over the regions, / D
  double spanning_share = 0;          // in regions that span the cross-section
  double largest_spanning_share = 0;  // in the largest region that spans it

  // Horizontal pipes: what lies on the lower wall (wall_bed.hpp).
  int heaps = 0;              // dense regions on the lower wall, taller than a layer, not spanning
  double heap_share = 0;
  double heap_cover = 0;      // the heaps' summed length / pipe length
  double bed_share = 0;       // on the lower wall or joined to it through contacts
  double layer_share = 0;     // in the bed but not in a heap or a spanning region
  double layer_cover = 0;     // layer particles touching the wall x d / pipe length
  double layer_thickness = 0; // mean top of the layer over the bins it is in, / d

  // Horizontal pipes, from the transverse concentration alone, whether the
  // particles touch or not: the band within thresholds::wall_band_diameters
  // of the lower wall (centres at most that far above where they would
  // rest on it).
  double wall_band_share = 0;          // in the band
  double wall_band_uniform_share = 0;  // what a uniform suspension puts there: band / free height
  double wall_band_cover = 0;          // axial bins (one D long) holding band particles / all bins
  double wall_band_step = 0;           // band count / that of the next band as deep above it (an empty one counted as 1)
  double above_band_centroid = 0;      // mean free height above the band of the others, 0..1; NaN when none

  // Suspension: neither in a dense region nor in the bed.
  double suspended_share = 0;
  double suspension_centroid = 0;  // as centroid_height, of the suspended particles; NaN when none

  std::vector<long long> dense_ids;  // sorted ids of the particles in dense regions

  // Every field above, for a run's checkpoint (engine/state_archive.hpp).
  template <class Archive>
  void checkpoint(Archive& a) {
    a.io(t), a.io(particles), a.io(axial_profile), a.io(transverse_profile), a.io(axial_cv), a.io(axial_cv_excess);
    a.io(centroid_height), a.io(mean_axial_velocity);
    a.io(regions), a.io(dense_share), a.io(largest_region_share), a.io(region_length), a.io(region_height);
    a.io(spanning_share), a.io(largest_spanning_share);
    a.io(heaps), a.io(heap_share), a.io(heap_cover), a.io(bed_share), a.io(layer_share), a.io(layer_cover);
    a.io(layer_thickness);
    a.io(wall_band_share), a.io(wall_band_uniform_share), a.io(wall_band_cover), a.io(wall_band_step);
    a.io(above_band_centroid);
    a.io(suspended_share), a.io(suspension_centroid);
    a.io(dense_ids);
  }
};

// Throws std::invalid_argument when a particle lies outside the pipe.
FrameStatistics frame_statistics(const Frame& frame, const PipeGeometry& pipe);

}  // namespace pneumap
