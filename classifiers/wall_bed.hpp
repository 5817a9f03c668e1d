#pragma once
// The bed on the lower wall of a horizontal pipe: the particles that touch
// the wall at y = 0, and those joined to them by chains of touching
// particles (centres closer than (1 + thresholds::contact_gap_diameters) d,
// across the periodic end when the pipe wraps). These move by traction
// along the wall; the others are carried by the gas or by each other.

#include <vector>

#include "classifiers/frames.hpp"

namespace pneumap {

struct WallBed {
  std::vector<char> in_bed;     // per particle of the frame
  std::vector<char> on_wall;    // touching the lower wall itself
};

WallBed lower_wall_bed(const Frame& frame, const PipeGeometry& pipe);

}  // namespace pneumap
