#include "reports/snapshots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "reports/gnuplot.hpp"

namespace pneumap {

namespace {

// A perceptually even scale: slow dark blue, through cyan, green and yellow, to fast red.
const char* speed_palette = "set palette defined (0 '#30123b', 1 '#3e6fd8', 2 '#1ac7c2', 3 '#a4fc3c', 4 '#fbb938', 5 '#e3440a')\n";

}  // namespace

std::optional<Figure> snapshot_panels(Database& db, const ReportStudy& study, bool horizontal, const std::string& dir,
                                      SnapshotColour colour) {
  const bool by_speed = colour == SnapshotColour::speed;
  const std::string orientation = horizontal ? "horizontal" : "vertical";
  const std::string stem = "snapshots-" + orientation;
  struct Panel {
    const StudyRun* run;
    PipeView pipe;
    std::string data;
    double t;
    std::size_t particles;
  };
  std::vector<Panel> panels;
  double top_speed = 0;  // m/s, over every panel: one scale for all
  for (std::size_t k = 0; k < study.runs.size(); ++k) {
    const StudyRun& r = study.runs[k];
    if ((r.orientation != "vertical") != horizontal) continue;
    const Snapshot snap = db.run_snapshot(r.id);
    if (snap.particles.empty()) continue;
    // Lying pipes: x along, y across. Standing pipes: across, then up.
    std::string rows = fmt::format("# {} at t = {} s: {} particles; columns: {}, speed (m/s)\n", r.case_key,
                                   number(snap.t), snap.particles.size(),
                                   horizontal ? "x along, y across (m)" : "y across, x up (m)");
    for (const SnapshotParticle& p : snap.particles) {
      const double speed = std::hypot(p.vx, p.vy);
      top_speed = std::max(top_speed, speed);
      rows += horizontal ? fmt::format("{:.6g} {:.6g} {:.4g}\n", p.x, p.y, speed)
                         : fmt::format("{:.6g} {:.6g} {:.4g}\n", p.y, p.x, speed);
    }
    const std::string name = "snapshots/" + file_stem(r.case_key) + ".dat";
    write_file(dir, name, rows);
    panels.push_back({&r, study.pipes[k], name, snap.t, snap.particles.size()});
  }
  if (panels.empty()) return std::nullopt;

  const int n = static_cast<int>(panels.size());
  // Each pipe to scale: `along` pixels for its length, `across_k` for its
  // diameter, placed by explicit screen margins so that a particle's radius
  // in pixels is known. Panels follow one another from the top (lying) or
  // the left (standing).
  const int along = 1500;
  const int title_px = horizontal ? 22 : 48, gap = horizontal ? 10 : 40, edge = 20;
  const int bar_px = by_speed ? 110 : 0;  // room on the right for the speed scale
  std::vector<int> across(n);
  int stacked = gap;
  for (int k = 0; k < n; ++k) {
    across[k] = std::max(8, static_cast<int>(std::lround(panels[k].pipe.diameter * along / panels[k].pipe.length)));
    stacked += across[k] + gap + (horizontal ? title_px : 0);
  }
  const int width = (horizontal ? along + 2 * edge : stacked) + bar_px;
  const int height = horizontal ? stacked : along + title_px + 2 * edge;
  auto body = [&](bool svg) {
    std::string b = "set multiplot\nunset key\nunset xtics\nunset ytics\nset style fill solid 1.0 noborder\n";
    if (by_speed) {
      // One speed scale for every panel, drawn once at the right.
      const double bar_x = width - bar_px + 20, bar_y = edge, bar_h = height - 2 * edge - title_px;
      b += speed_palette;
      b += fmt::format("set cbrange [0:{}]\nset cblabel 'particle speed (m/s)'\nset cbtics\n"
                       "set colorbox vertical user origin screen {:.5f},{:.5f} size screen {:.5f},{:.5f}\n",
                       number(top_speed > 0 ? top_speed : 1.0), bar_x / width, bar_y / height, 18.0 / width,
                       bar_h / height);
    }
    int offset = gap;  // pixels used by the panels before this one
    for (int k = 0; k < n; ++k) {
      const Panel& p = panels[k];
      const StudyRun& r = *p.run;
      const std::string label = r.regime.empty() ? r.status : r.regime;
      const std::string title =
          horizontal ? fmt::format("U = {} m/s, loading {}: {}  (t = {} s, {} particles)", shown(r.gas_velocity),
                                   shown(r.loading), label, shown(p.t), p.particles)
                     : fmt::format("{} m/s\\nloading {}\\n{}", shown(r.gas_velocity), shown(r.loading), label);
      const double w = horizontal ? p.pipe.length : p.pipe.diameter, h = horizontal ? p.pipe.diameter : p.pipe.length;
      // The plot box in pixels from the bottom left.
      const double x0 = horizontal ? edge : offset, x1 = horizontal ? edge + along : offset + across[k];
      const double y1 = horizontal ? height - offset - title_px : height - title_px - edge;
      const double y0 = horizontal ? y1 - across[k] : edge;
      offset += across[k] + gap + (horizontal ? title_px : 0);
      const double px_per_m = along / p.pipe.length;
      const double radius = 0.5 * p.pipe.particle_diameter;
      b += fmt::format(
          "set lmargin at screen {:.5f}\nset rmargin at screen {:.5f}\nset bmargin at screen {:.5f}\n"
          "set tmargin at screen {:.5f}\n"
          "set title \"{}\" font ',{}'\n"
          "set xrange [0:{}]\nset yrange [0:{}]\n"
          "set object 1 rectangle from 0,0 to {},{} fillstyle empty border lc rgb '#444444' lw 1 behind\n",
          x0 / width, x1 / width, y0 / height, y1 / height, title, horizontal ? 10 : 9, number(w), number(h),
          number(w), number(h));
      if (by_speed && k > 0) b += "unset colorbox\n";
      const std::string ink = by_speed ? std::string("lc palette") : fmt::format("lc rgb '{}'", style_of(r).colour);
      b += svg ? fmt::format("plot '{}' using 1:2{} with points pt 7 ps {:.4f} {}\n", p.data, by_speed ? ":3" : "",
                             radius * px_per_m / svg_point_radius_px, ink)
               : fmt::format("plot '{}' using 1:2:({}){} with circles {}\n", p.data, number(radius),
                             by_speed ? ":3" : "", ink);
    }
    return b + "unset multiplot";
  };
  write_file(dir, stem + ".gp",
             fmt::format("# Snapshots of the {} runs of study {} at their last recorded frame, drawn by\n"
                         "# `gnuplot {}.gp` in this folder. Written by pneumap report; restyle freely.\n"
                         "# Data: snapshots/CASE.dat (each particle centre in metres, and its speed in m/s).\n",
                         orientation, study.name, stem) +
                 both_terminals(stem, width, height, body(false), body(true)));
  Figure f;
  f.stem = stem;
  f.data = "snapshots/";
  f.title = fmt::format("Snapshots, {} pipe", orientation);
  f.caption = fmt::format("The particles of each {} run at its last recorded frame, the pipe to scale ({} m x {} m), "
                          "{}.",
                          orientation, number(panels.front().pipe.length), number(panels.front().pipe.diameter),
                          by_speed ? fmt::format("each particle coloured by its speed, one scale for all (0 to {} m/s)",
                                                 shown(top_speed))
                                   : std::string("coloured by the run's regime, as in every figure of this report"));
  return f;
}

}  // namespace pneumap
