#pragma once
// Dense regions: the dense cells of a concentration grid (area fraction at
// or above thresholds::dense_area_fraction) joined through shared cell
// faces, and across the periodic end when the pipe wraps, so a plug that
// straddles x = 0 is one region. A region's particles are those whose
// centre lies in one of its cells; regions with fewer than
// thresholds::min_region_particles are dropped.

#include <vector>

#include "classifiers/concentration_grid.hpp"
#include "classifiers/frames.hpp"

namespace pneumap {

struct DenseRegion {
  std::vector<int> members;  // indices into frame.particles
  double length = 0;         // m, axial extent of its particles' discs (around the periodic end)
  double height = 0;         // m, thickness of its thickest stretch half a pipe diameter long
                             //   (thresholds::height_window_pipe_diameters), from its particles' discs
  double bottom = 0;         // m, lowest disc edge (y - d/2)
  bool touches_lower = false, touches_upper = false;  // holds a cell of the wall row at y = 0 / y = D
  bool spans() const { return touches_lower && touches_upper; }
};

std::vector<DenseRegion> dense_regions(const Frame& frame, const PipeGeometry& pipe, const ConcentrationGrid& grid);

// The axial extent, in m, of discs of diameter d centred at xs, measured
// around the periodic end when `wrap` (the pipe's length minus the largest
// empty gap), capped at the pipe's length.
double axial_extent(std::vector<double> xs, double d, double length, bool wrap);

}  // namespace pneumap
