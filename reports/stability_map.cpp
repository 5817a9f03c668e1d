#include "reports/stability_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "engine/stability.hpp"
#include "reports/gnuplot.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {
namespace {

constexpr const char* stiffness_path = "contact.stiffness";
constexpr const char* dt_path = "time.dt";

// The value of `path` in a case key ("contact.stiffness=5000;time.dt=1e-07").
std::optional<double> key_value(const std::string& case_key, const std::string& path) {
  std::stringstream ss(case_key);
  for (std::string part; std::getline(ss, part, ';');) {
    if (part.rfind(path + "=", 0) != 0) continue;
    const std::string text = part.substr(path.size() + 1);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (!text.empty() && *end == '\0' && std::isfinite(v) && v > 0) return v;
  }
  return std::nullopt;
}

struct StatusStyle {
  const char* status;  // as the database records it ("" for the runs still to run)
  const char* title;
  int point;
  const char* colour;
};

// ok and unstable are the two outcomes a run can have; failed is a run that
// broke for another reason (not a numerical one) and is shown apart. An
// unstable run and one still to run have the colours they have in every
// figure of the report (reports/report_data.hpp).
const std::vector<StatusStyle>& status_styles() {
  static const std::vector<StatusStyle> styles = {
      {"done", "ok", 7, "#2ca02c"},
      {"unstable", "unstable", 5, style_of_regime("unstable").colour},
      {"failed", "failed", 9, style_of_regime("no result").colour},
      {"", "still to run", 6, style_of_regime("still to run").colour},
  };
  return styles;
}

// The style a run is drawn in; nullptr for a status the map does not draw.
const StatusStyle* status_style_of(const StudyRun& r) {
  const std::string status = still_to_run(r) ? "" : r.status;
  for (const StatusStyle& st : status_styles())
    if (status == st.status) return &st;
  return nullptr;
}

// The line is sampled this many times per decade of stiffness.
constexpr int line_samples_per_decade = 8;

}  // namespace

std::optional<double> critical_dt_at(const std::string& scene_text, double stiffness) {
  try {
    YAML::Node root = YAML::Load(scene_text);
    root["contact"]["stiffness"] = stiffness;
    // The limit of the law alone: dt: auto, which run_above_critical_dt
    // (set in a stability study's scenes) may not accompany.
    root["time"].remove("run_above_critical_dt");
    root["time"]["dt"] = "auto";
    return stability_figures(scene_from_yaml(root, "(stored scene)", "")).critical_dt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<Figure> stability_map(const ReportStudy& study, const std::string& dir) {
  struct Case {
    const StudyRun* run;
    double stiffness, dt;
  };
  std::vector<Case> cases;
  for (const StudyRun& r : study.runs) {
    const auto k = key_value(r.case_key, stiffness_path), dt = key_value(r.case_key, dt_path);
    if (!k || !dt) return std::nullopt;  // not a stiffness x dt study
    cases.push_back({&r, *k, *dt});
  }
  if (cases.empty()) return std::nullopt;
  const auto [k_lo, k_hi] = std::minmax_element(cases.begin(), cases.end(),
                                                [](const Case& a, const Case& b) { return a.stiffness < b.stiffness; });
  const auto [dt_lo, dt_hi] =
      std::minmax_element(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.dt < b.dt; });
  // Half a decade of room each side, so the end markers are not on the frame.
  const double x0 = k_lo->stiffness / 3, x1 = k_hi->stiffness * 3;

  const std::string stem = "stability-map";
  PlotBlocks blocks(stem, fmt::format("# stability map of study {}: written by pneumap report\n", study.name));

  // The critical dt of the study's scene (the first case's, whose other
  // keys every case shares but for dt) along the stiffness axis.
  std::string line_rows;
  double line_lo = dt_lo->dt, line_hi = dt_hi->dt;
  const int samples = static_cast<int>(std::ceil(std::log10(x1 / x0) * line_samples_per_decade));
  for (int i = 0; i <= samples; ++i) {
    const double k = x0 * std::pow(x1 / x0, static_cast<double>(i) / samples);
    if (const auto c = critical_dt_at(cases.front().run->scene, k)) {
      line_rows += fmt::format("{} {}\n", number(k), number(*c));
      line_lo = std::min(line_lo, *c);
      line_hi = std::max(line_hi, *c);
    }
  }
  blocks.add("critical dt of the contact law (stiffness N/m, critical dt s)", line_rows,
            "using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'critical dt (pneumap check)'");

  for (const StatusStyle& st : status_styles()) {
    std::string rows;
    for (const Case& c : cases)
      if (status_style_of(*c.run) == &st)
        rows += fmt::format("{} {} \"{}\" {}\n", number(c.stiffness), number(c.dt), c.run->case_key, c.run->status);
    blocks.add(fmt::format("cases {} (stiffness N/m, dt s, case, status)", st.title), rows,
              fmt::format("using 1:2 with points pt {} ps 2 lc rgb '{}' title {}", st.point, st.colour,
                          gnuplot_quote(st.title)));
  }
  write_file(dir, stem + ".dat", blocks.data);

  const std::string body = fmt::format(
      "set title {}\n"
      "set xlabel 'contact.stiffness (N/m)'\n"
      "set ylabel 'time.dt (s)'\n"
      "set logscale xy\n"
      "set format x '%.0e'\nset format y '%.0e'\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set grid lc rgb '#dddddd'\n"
      "set key inside right top box opaque\n"
      "{}\n",
      gnuplot_quote(fmt::format("{}: stiffness x dt, {} runs", study.name, cases.size())), number(x0), number(x1),
      number(line_lo / 3), number(line_hi * 3), blocks.plot);
  write_file(dir, stem + ".gp",
             figure_script("stability map of study " + study.name, stem, stem + ".dat (blocks named inside)", 960,
                           620, body));

  Figure f;
  f.stem = stem;
  f.data = stem + ".dat";
  f.title = "Stability map: contact stiffness x time step";
  f.caption = fmt::format(
      "Each of the {} cases at its contact.stiffness and time.dt, coloured by how it ended (ok: ran to the end; "
      "unstable: stopped by the stability watch), under the critical dt of the contact law for this study's scene "
      "at each stiffness. A scene's dt above that line is refused unless it sets time.run_above_critical_dt (as "
      "studies/stability-map.yaml does): then the case runs until the stability watch stops it. The line is a bound "
      "for a close-packed plane, so a loose bed may still run cleanly a little above it.",
      cases.size());
  return f;
}

}  // namespace pneumap
