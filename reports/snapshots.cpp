#include "reports/snapshots.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>

#include "reports/gnuplot.hpp"

namespace pneumap {

std::optional<Figure> snapshot_panels(Database& db, const ReportStudy& study, bool horizontal, const std::string& dir) {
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
  for (std::size_t k = 0; k < study.runs.size(); ++k) {
    const StudyRun& r = study.runs[k];
    if ((r.orientation != "vertical") != horizontal) continue;
    const Snapshot snap = db.run_snapshot(r.id);
    if (snap.particles.empty()) continue;
    // Lying pipes: x along, y across. Standing pipes: across, then up.
    std::string rows = fmt::format("# {} at t = {} s: {} particles\n", r.case_key, number(snap.t), snap.particles.size());
    for (const SnapshotParticle& p : snap.particles)
      rows += horizontal ? fmt::format("{:.6g} {:.6g}\n", p.x, p.y) : fmt::format("{:.6g} {:.6g}\n", p.y, p.x);
    const std::string name = "snapshots/" + file_stem(r.case_key) + ".dat";
    write_file(dir, name, rows);
    panels.push_back({&r, study.pipes[k], name, snap.t, snap.particles.size()});
  }
  if (panels.empty()) return std::nullopt;

  const int n = static_cast<int>(panels.size());
  // Panel sizes in pixels: the pipe to scale, at most 1500 px long.
  const PipeView& first = panels.front().pipe;
  const double aspect = first.length / first.diameter;
  const int along = 1500, across = std::max(24, static_cast<int>(along / aspect));
  const int title_px = 34;
  std::string body = horizontal ? fmt::format("set multiplot layout {},1\n", n) : fmt::format("set multiplot layout 1,{}\n", n);
  body += "unset key\nunset xtics\nunset ytics\nset size ratio -1\nset style fill solid 1.0 noborder\n";
  for (const Panel& p : panels) {
    const StudyRun& r = *p.run;
    const std::string label = r.regime.empty() ? r.status : r.regime;
    const std::string title =
        horizontal ? fmt::format("U = {} m/s, loading {}: {}  (t = {} s, {} particles)", number(r.gas_velocity),
                                 number(r.loading), label, number(p.t), p.particles)
                   : fmt::format("{} m/s\\n{}\\n{}", number(r.gas_velocity), number(r.loading), label);
    const double w = horizontal ? p.pipe.length : p.pipe.diameter, h = horizontal ? p.pipe.diameter : p.pipe.length;
    body += fmt::format(
        "set title \"{}\" font ',{}'\n"
        "set xrange [0:{}]\nset yrange [0:{}]\n"
        "set object 1 rectangle from 0,0 to {},{} fillstyle empty border lc rgb '#444444' lw 1 behind\n"
        "plot '{}' using 1:2:({}) with circles lc rgb '{}'\n",
        title, horizontal ? 10 : 9, number(w), number(h), number(w), number(h), p.data,
        number(0.5 * p.pipe.particle_diameter), style_of(r).colour);
  }
  body += "unset multiplot";
  const int width = horizontal ? along + 60 : n * (across + 90);
  const int height = horizontal ? n * (across + title_px + 14) : along + 110;
  write_file(dir, stem + ".gp",
             fmt::format("# Snapshots of the {} runs of study {} at their last recorded frame, drawn by\n"
                         "# `gnuplot {}.gp` in this folder. Written by pneumap report; restyle freely.\n"
                         "# Data: snapshots/CASE.dat (x y of each particle centre, metres).\n",
                         orientation, study.name, stem) +
                 both_terminals(stem, width, height, body));
  Figure f;
  f.stem = stem;
  f.data = "snapshots/";
  f.title = fmt::format("Snapshots, {} pipe", orientation);
  f.caption = fmt::format("The particles of each {} run at its last recorded frame, the pipe to scale ({} m x {} m), "
                          "coloured by the run's regime.",
                          orientation, number(first.length), number(first.diameter));
  return f;
}

}  // namespace pneumap
