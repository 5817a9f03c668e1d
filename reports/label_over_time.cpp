#include "reports/label_over_time.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <set>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "reports/gnuplot.hpp"
#include "reports/sensitivity.hpp"
#include "study/input/scene_file.hpp"
#include "study/input/study_file.hpp"
#include "study/run/classify_frames.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

struct Row {
  const StudyRun* run;
  double gas_start;
  std::vector<Classification> windows;
};

// "unclassified 0.5-0.8, dunes 0.8-2.0": the labels, runs of one joined.
std::string sequence(const std::vector<Classification>& w, double& last_change) {
  std::string out;
  std::size_t k = 0;
  last_change = w.front().window_start;
  while (k < w.size()) {
    std::size_t end = k;
    while (end + 1 < w.size() && w[end + 1].regime == w[k].regime) ++end;
    out += fmt::format("{}{} {}-{}", out.empty() ? "" : ", ", w[k].regime, shown(w[k].window_start),
                       shown(w[end].window_end));
    last_change = w[k].window_start;
    k = end + 1;
  }
  return out;
}

}  // namespace

std::optional<Figure> label_over_time(const ReportStudy& study, const std::string& spec, const std::string& db_dir,
                                      bool horizontal, const std::string& dir) {
  std::vector<Row> rows;
  std::vector<std::string> unread;  // runs whose frames.csv is there but could not be read
  for (const StudyRun& r : study.runs) {
    if ((r.orientation != "vertical") != horizontal || r.status != "done" || r.output_dir.empty()) continue;
    const std::string frames = (fs::path(db_dir) / r.output_dir / "frames.csv").string();
    if (!fs::exists(frames)) continue;
    try {
      // Relative paths in the scene (particles.file) start at its case folder, where the runner wrote it.
      const SceneParams scene = scene_from_yaml(YAML::Load(r.scene), "the stored scene of " + r.case_key,
                                                (fs::path(db_dir) / r.output_dir).string());
      const double start = default_classify_from(scene);
      rows.push_back({&r, start, labels_over_time(frames, pipe_geometry(scene), start, label_window_s)});
    } catch (const std::exception&) {
      // A case folder that no longer matches its row (moved, rewritten,
      // truncated by a killed run) is left out of this figure, not
      // guessed at, and the caption says so.
      unread.push_back(r.case_key);
    }
  }
  if (rows.empty()) return std::nullopt;

  const std::string stem = std::string("label-over-time-") + (horizontal ? "horizontal" : "vertical");
  std::string data = fmt::format("# label over time, study {}: row t_mid half_width colour(rgb int) regime case\n",
                                 study.name);
  std::string ytics;
  std::set<std::string> seen;
  double t0 = 1e300, t1 = -1e300;
  Figure f;
  f.table = {{"case", "label (its window)", "labels over time, each 0.1 s window alone (s)", "last change (s)"}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& row = rows[k];
    // Rows from the top in the study's order.
    const int y = static_cast<int>(rows.size() - k);
    for (const Classification& w : row.windows) {
      const double a = w.window_start, b = w.window_end + 0.5 * (w.frames > 1 ? (w.window_end - w.window_start) / (w.frames - 1) : 0);
      const RegimeStyle& st = style_of_regime(w.regime);
      data += fmt::format("{} {:.6g} {:.6g} {} {} {}\n", y, 0.5 * (a + b), 0.5 * (b - a),
                          std::stol(std::string(st.colour + 1), nullptr, 16), w.regime, file_stem(row.run->case_key));
      seen.insert(w.regime);
      t0 = std::min(t0, a);
      t1 = std::max(t1, b);
    }
    // The row's name: its variant (a sensitivity study's choice), the map's
    // point and its seed.
    const std::string& key = row.run->case_key;
    const std::string variant = variant_of(key);
    const std::size_t seed = key.find("seed=");
    ytics += fmt::format("{}{} {}", ytics.empty() ? "" : ", ",
                         gnuplot_quote(fmt::format("{}{} m/s, {}{}", variant.empty() ? "" : variant + ": ",
                                                   shown(row.run->gas_velocity), shown(row.run->loading),
                                                   seed != std::string::npos ? ", " + key.substr(seed) : std::string())),
                         y);
    double last_change = 0;
    const std::string seq = sequence(row.windows, last_change);
    f.table.push_back({row.run->case_key, row.run->regime.empty() ? row.run->status : row.run->regime, seq,
                       last_change <= row.windows.front().window_start ? "none"
                                                                       : fmt::format("{} ({} after the gas)", shown(last_change),
                                                                                     shown(last_change - row.gas_start))});
  }
  write_file(dir, stem + ".dat", data);

  const int n = static_cast<int>(rows.size());
  const int height = std::max(300, 120 + 16 * n);
  std::string body = fmt::format(
      "set title {}\nset xlabel 'time (s)'\nset xrange [{}:{}]\nset yrange [0.4:{}]\nset ytics ({}) font ',8'\n"
      "set grid xtics lc rgb '#dddddd'\nset style fill solid 1.0 noborder\nset key outside right top\nset lmargin 45\n",
      gnuplot_quote(fmt::format("Study {}: each {} s window labelled alone ({} pipe)", study.name, shown(label_window_s),
                                horizontal ? "horizontal" : "vertical")),
      number(t0), number(t1 > t0 ? t1 : t0 + 1), n + 0.6, ytics);
  if (const std::optional<double> from = study_classify_from(spec))
    body += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead lw 2 dt 2 lc rgb '#000000'\n"
                        "set tmargin 4\nset label 'classify.from' at {0},graph 1 left offset 0.4,0.6 font ',8'\n",
                        number(*from));
  body += fmt::format("plot '{}.dat' using 2:1:3:(0.4):4 with boxxyerror lc rgb variable notitle", stem);
  for (const RegimeStyle& s : regime_styles())
    if (seen.count(s.name)) body += fmt::format(", NaN with boxes lc rgb '{}' title '{}'", s.colour, s.name);
  body += "\n";
  write_file(dir, stem + ".gp", figure_script("label over time of study " + study.name, stem, stem + ".dat", 1300,
                                              height, body));
  f.stem = stem;
  f.data = stem + ".dat";
  f.title = fmt::format("Label over time ({})", horizontal ? "horizontal" : "vertical");
  f.caption = fmt::format(
      "Each run's frames from the gas start on, cut into {} s windows, each labelled alone by the classifier that "
      "labels the run from its one window (dashed: the study's classify.from). When the label settles is when the "
      "paper's figures can be compared with it.",
      shown(label_window_s));
  if (!unread.empty())
    f.caption += fmt::format(" Left out, their frames.csv unreadable against their stored scene: {}{}.",
                             fmt::join(unread.begin(), unread.begin() + std::min<std::size_t>(unread.size(), 5), ", "),
                             unread.size() > 5 ? fmt::format(" and {} more", unread.size() - 5) : "");
  return f;
}

}  // namespace pneumap
