#include "reports/time_series.hpp"

#include <fmt/format.h>
#include <map>
#include <vector>

#include "reports/gnuplot.hpp"

namespace pneumap {
namespace {

struct Panel {
  const char* ylabel;
  std::vector<const char*> names;  // series drawn in this panel
};

const std::vector<Panel>& panels() {
  static const std::vector<Panel> p = {
      {"mean solids velocity (m/s)", {"mean_solids_velocity"}},
      {"pressure drop (Pa)", {"pressure_drop"}},
      {"classifier statistics",
       {"suspended_share", "dense_share", "largest_spanning_share", "heap_share", "layer_share", "axial_cv_excess",
        "centroid_height"}},
  };
  return p;
}

}  // namespace

std::optional<Figure> time_series(Database& db, const StudyRun& run, const std::string& dir) {
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  for (const SeriesPoint& p : db.run_series(run.id)) series[p.name].emplace_back(p.t, p.value);
  if (series.empty()) return std::nullopt;

  const std::string stem = file_stem(run.case_key);
  std::string data = fmt::format("# time series of run {} (t value per block): written by pneumap report\n", run.case_key);
  std::map<std::string, int> index;
  int block = 0;
  for (const auto& [name, points] : series) {
    data += fmt::format("{}# block {}: {}\n", block ? "\n\n" : "", block, name);
    for (const auto& [t, v] : points) data += fmt::format("{:.6g} {:.9g}\n", t, v);
    index[name] = block++;
  }
  write_file(dir + "/series", stem + ".dat", data);

  double t0 = 1e300, t1 = -1e300;
  for (const auto& [name, points] : series) {
    t0 = std::min(t0, points.front().first);
    t1 = std::max(t1, points.back().first);
  }
  std::string body = fmt::format("set multiplot layout 3,1 title {}\nset grid lc rgb '#dddddd'\nset xrange [{}:{}]\n",
                                 gnuplot_quote(fmt::format("{}: {} (U = {} m/s, loading {})", run.case_key,
                                                           run.regime.empty() ? run.status : run.regime,
                                                           shown(run.gas_velocity), shown(run.loading))),
                                 number(t0), number(t1 > t0 ? t1 : t0 + 1));
  body += "set key outside right top\nset lmargin 10\nset rmargin 30\n";
  for (std::size_t k = 0; k < panels().size(); ++k) {
    const Panel& panel = panels()[k];
    std::string plot;
    for (const char* name : panel.names) {
      const auto it = index.find(name);
      if (it == index.end()) continue;
      plot += fmt::format("{}'{}.dat' index {} using 1:2 with lines lw 1.5 title '{}'", plot.empty() ? "plot " : ", ",
                          stem, it->second, name);
    }
    body += fmt::format("set ylabel '{}'\n", panel.ylabel);
    body += k + 1 == panels().size() ? "set xlabel 't (s)'\n" : "unset xlabel\n";
    if (plot.empty()) {
      // Nothing recorded for this panel (a scene without gas has no pressure drop).
      body += "set label 1 'not recorded for this run' at graph 0.5, 0.5 center\nset yrange [0:1]\n"
              "plot -1 notitle\nunset label 1\nset autoscale y\n";
    } else {
      body += plot + "\n";
    }
  }
  body += "unset multiplot";
  write_file(dir + "/series", stem + ".gp",
             fmt::format("# Time series of run {}, drawn by `gnuplot {}.gp` in this folder.\n"
                         "# Written by pneumap report; restyle freely. Data: {}.dat (blocks named inside).\n",
                         run.case_key, stem, stem) +
                 both_terminals(stem, 900, 720, body));
  Figure f;
  f.folder = "series";
  f.stem = stem;
  f.data = stem + ".dat";
  f.title = run.case_key;
  f.caption = fmt::format("Mean solids velocity, pressure drop and the classifier's statistics over time for {}.",
                          run.case_key);
  return f;
}

}  // namespace pneumap
