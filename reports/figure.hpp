#pragma once
// A figure of a report: STEM.png and STEM.svg drawn by STEM.gp from its
// data (STEM.dat), all in one folder, so a user can restyle and redraw it
// with `gnuplot STEM.gp` there.

#include <string>
#include <vector>

namespace pneumap {

struct Figure {
  std::string folder;   // relative to the report's folder
  std::string stem;
  std::string title;
  std::string caption;  // a sentence for index.html
  std::string data;     // its data, relative to `folder` (a file or a folder)
  // A table shown under the figure: a header row, then the rows; none when empty.
  std::vector<std::vector<std::string>> table;
};

// Writes `text` to DIR/NAME; throws std::runtime_error when it cannot.
void write_file(const std::string& dir, const std::string& name, const std::string& text);

// The two terminals every figure is drawn with: the script's `plot` lines
// (PLOT) are run once for the PNG and once for the SVG, at this size.
std::string both_terminals(const std::string& stem, int width, int height, const std::string& plot);
// The same with a different body for the SVG (where gnuplot's circles are
// many-sided polygons, and a figure of thousands of particles wants points).
std::string both_terminals(const std::string& stem, int width, int height, const std::string& png_plot,
                           const std::string& svg_plot);

// A figure's whole script: the header that says what it draws (`what`, e.g.
// "stability map of study S"), how to redraw it and where its data is
// (`data`, e.g. "STEM.dat (blocks named inside)"), then both terminals.
std::string figure_script(const std::string& what, const std::string& stem, const std::string& data, int width,
                          int height, const std::string& plot);

// In gnuplot's svg terminal at font size 10, a point of size 1 is a circle
// of this radius in pixels (0.375 x the font size).
inline constexpr double svg_point_radius_px = 3.75;

}  // namespace pneumap
