#include "reports/time_series.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <vector>

#include "reports/gnuplot.hpp"

namespace pneumap {
namespace {

// A series as the database names it, and as the figure's legend says it.
struct Series {
  const char* name;
  const char* words;
};

struct Panel {
  const char* ylabel;
  std::vector<Series> series;  // drawn in this panel
};

const std::vector<Panel>& panels() {
  static const std::vector<Panel> p = {
      {"mean solids velocity (m/s)", {{"mean_solids_velocity", "mean axial velocity of the solids"}}},
      {"pressure drop (Pa)", {{"pressure_drop", "pressure drop along the pipe"}}},
      {"share of the solids",
       {{"suspended_share", "suspended share"},
        {"dense_share", "share in dense regions"},
        {"largest_spanning_share", "share in the largest cluster spanning the pipe"},
        {"heap_share", "share in heaps on the lower wall"},
        {"layer_share", "share in the layer on the lower wall"},
        {"axial_cv_excess", "axial non-uniformity (variation beyond Poisson scatter)"},
        {"centroid_height", "height of the solids' centroid (0 lower wall, 1 upper)"}}},
  };
  return p;
}

// The y range of a panel: the values' own, unless the start-up (the
// pressure drop's first 0.2 s after the gas starts reach hundreds of times
// its steady value) would flatten the rest: then the 2nd to 98th
// percentile of the later half of the points, padded, and a note of the
// full range. "" = let gnuplot scale it.
std::string robust_range(const std::vector<double>& in_time_order, std::string& note) {
  note.clear();
  if (in_time_order.size() < 20) return "";
  std::vector<double> late(in_time_order.begin() + in_time_order.size() / 2, in_time_order.end());
  std::vector<double> v = in_time_order;
  std::sort(v.begin(), v.end());
  std::sort(late.begin(), late.end());
  const double lo = late[late.size() * 2 / 100], hi = late[late.size() * 98 / 100];
  const double full = v.back() - v.front(), core = hi - lo;
  if (!(full > 3 * core) || core <= 0) return "";
  note = fmt::format("outside the range shown: {:.3g} to {:.3g}", v.front(), v.back());
  return fmt::format("[{:.6g}:{:.6g}]", lo - 0.15 * core, hi + 0.15 * core);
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
    std::vector<double> values;
    for (const Series& one : panel.series) {
      const auto it = index.find(one.name);
      if (it == index.end()) continue;
      for (const auto& [t, v] : series[one.name]) values.push_back(v);
      plot += fmt::format("{}'{}.dat' index {} using 1:2 with lines lw 1.5 title {}", plot.empty() ? "plot " : ", ",
                          stem, it->second, gnuplot_quote(one.words));
    }
    body += fmt::format("set ylabel '{}'\n", panel.ylabel);
    body += k + 1 == panels().size() ? "set xlabel 'time (s)'\n" : "unset xlabel\n";
    if (plot.empty()) {
      // Nothing recorded for this panel (a scene without gas has no pressure drop).
      body += "set label 1 'not recorded for this run' at graph 0.5, 0.5 center\nset yrange [0:1]\n"
              "plot -1 notitle\nunset label 1\nset autoscale y\n";
    } else {
      std::string note;
      // Clipping is for one series in time order (the classifier's shares stay in [0, 1]).
      const std::string range = panel.series.size() == 1 ? robust_range(values, note) : std::string();
      if (!range.empty())
        body += fmt::format("set yrange {}\nset label 2 '{}' at graph 0.01, 0.93 left font ',8'\n", range, note);
      body += plot + "\n";
      if (!range.empty()) body += "set autoscale y\nunset label 2\n";
    }
  }
  body += "unset multiplot";
  write_file(dir + "/series", stem + ".gp",
             figure_script("Time series of run " + run.case_key, stem, stem + ".dat (blocks named inside)", 900, 720,
                           body));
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
