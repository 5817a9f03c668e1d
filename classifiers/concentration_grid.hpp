#pragma once
// Solids concentration on a grid of square-ish cells about two particle
// diameters wide (thresholds::cell_size_diameters) that divide the pipe
// exactly. Each particle's disc area is shared among the four nearest cell
// centres by cloud-in-cell weights: across the periodic end when the pipe
// wraps, and kept inside at the walls, so the total is exactly the solids'
// area.

#include <vector>

#include "classifiers/frames.hpp"

namespace pneumap {

struct ConcentrationGrid {
  int nx = 0, ny = 0;     // cells along and across
  double hx = 0, hy = 0;  // m
  std::vector<double> area_fraction;  // disc area / cell area, index j * nx + i

  double at(int i, int j) const { return area_fraction[static_cast<std::size_t>(j) * nx + i]; }
  // The cell that holds a point (clamped into the pipe).
  int column_of(double x) const;
  int row_of(double y) const;
};

// The grid's shape for a pipe (no particles yet).
ConcentrationGrid empty_grid(const PipeGeometry& pipe);

ConcentrationGrid area_fraction_grid(const Frame& frame, const PipeGeometry& pipe);

}  // namespace pneumap
