#include "reports/error_vs_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "engine/coupling/porosity_kernel.hpp"
#include "engine/names.hpp"
#include "reports/convergence_points.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report.hpp"

namespace pneumap {
namespace {

// A value as a number, for ordering (a sweep of words, such as
// time.integrator, keeps its order as text).
std::optional<double> numeric(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return std::nullopt;
  return v;
}

// The engine's own value of an accuracy setting a convergence study varies
// (what a scene that does not give it runs with).
std::optional<std::string> default_of(const std::string& path) {
  const TimeParams t;
  const GasParams g;
  if (path == "time.dt") return "auto";
  if (path == "time.steps_per_collision") return number(t.steps_per_collision);
  if (path == "time.fluid_dt") return t.fluid_dt_auto ? std::string("auto") : number(t.fluid_dt);
  if (path == "time.fluid_cfl") return number(t.fluid_cfl);
  if (path == "time.integrator") return std::string(name_of(integrator_names, t.integrator));
  if (path == "time.contact_onset") return std::string(t.contact_onset ? "true" : "false");
  if (path == "gas.cell") return number(g.cell);
  if (path == "gas.porosity") return std::string(name_of(porosity_kernel_names, g.porosity));
  return std::nullopt;
}

// The base scene's value at a dotted path (its stored text, written as in
// case keys), or the default.
std::string base_value(const std::string& scene_text, const std::string& path) {
  try {
    if (const auto v = scalar_at(YAML::Load(scene_text), path)) return *v;
  } catch (const YAML::Exception&) {
  }
  return default_of(path).value_or("base");
}

std::string spread_text(const std::optional<double>& s) { return s ? number(*s) : ""; }

// A point's label on the figure: its value, a long one (a whole block such
// as `time: {duration: 2.0, dt: auto, ...}`) cut short; the table has it whole.
std::string label_of(const std::string& value) {
  constexpr std::size_t longest = 28;
  std::string v = value;
  for (char& c : v)
    if (c == '"') c = '\'';
  return v.size() <= longest ? v : v.substr(0, longest - 3) + "...";
}

// Whether a point's difference from the finest settings stands out of the
// seed noise: the difference of the two means over its standard error,
// sqrt(s^2 / n + s_f^2 / n_f) (both spreads relative to the reference);
// beyond 2 standard errors it is called resolved.
std::string resolved(const ConvergencePoint& q, const ConvergencePoint* finest, const StudyReference& ref) {
  if (!ref.finest || !finest || q.base || !q.spread || !finest->spread) return "-";
  const double se = std::sqrt(*q.spread * *q.spread / q.seeds + *finest->spread * *finest->spread / finest->seeds);
  if (se <= 0) return "-";
  const double z = q.error / se;
  return fmt::format("{} ({:.2g} standard errors)", z > 2 ? "yes" : "no", z);
}

}  // namespace

std::vector<PeerPoint> read_peers(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ReportInputError(fmt::format("{}: cannot read the peers table", path));
  std::vector<PeerPoint> out;
  std::string line;
  int n = 0;
  const std::string header = "code,setting,value,reference,error,wall_seconds";
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line != header) throw ReportInputError(fmt::format("{}:1: expected the header {}", path, header));
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    const auto error = f.size() == 6 ? numeric(f[4]) : std::nullopt;
    const auto wall = f.size() == 6 ? numeric(f[5]) : std::nullopt;
    if (!error || !wall || *error < 0 || *wall <= 0)
      throw ReportInputError(fmt::format("{}:{}: expected {} with an error >= 0 and wall seconds > 0, got '{}'", path,
                                         n, header, line));
    out.push_back({f[0], f[1], f[2], f[3], *error, *wall});
  }
  return out;
}

std::optional<Figure> error_vs_runtime(Database& db, const ReportStudy& study, const std::string& spec,
                                       const std::string& dir, const std::vector<PeerPoint>& peers) {
  const std::vector<ConvergencePanel> panels = convergence_panels(db, study, spec);
  if (panels.empty()) return std::nullopt;
  const bool one_at_a_time = study_sweep_mode(spec) == SweepMode::one_at_a_time;
  std::string base_scene;
  for (const StudyRun& r : study.runs)
    if (r.status == "done" && one_at_a_time && settings_of(r.case_key).empty()) base_scene = r.scene;

  std::string csv = "setting,value,reference,error,wall_seconds,case,spread,seeds\n";
  for (const ConvergencePanel& p : panels)
    for (const ConvergencePoint& q : p.points)
      csv += fmt::format("{},{},{},{},{},{},{},{}\n", q.base ? "base" : q.setting, q.value, p.reference.metric,
                         number(q.error), number(q.wall_seconds), q.base ? "base" : q.case_key, spread_text(q.spread),
                         q.seeds);
  std::vector<const ConvergencePanel*> drawn;
  for (const ConvergencePanel& p : panels)
    if (p.reference.metric != "regime" && !p.points.empty()) drawn.push_back(&p);
  if (drawn.empty()) return std::nullopt;

  const std::string stem = "error-vs-runtime";
  write_file(dir, stem + ".csv", csv);
  PlotBlocks blocks(stem, fmt::format("# error against run time of study {}: written by pneumap report\n", study.name));
  const int columns = std::min<int>(3, static_cast<int>(drawn.size()));
  const int rows_of_panels = (static_cast<int>(drawn.size()) + columns - 1) / columns;
  std::string body = fmt::format("set multiplot layout {},{} title {}\n", rows_of_panels, columns,
                                 gnuplot_quote(fmt::format("{}: relative error against wall seconds", study.name)));
  for (const ConvergencePanel* panel : drawn) {
    // The lines: one per setting (the base on each) or per group of a grid.
    std::map<std::string, std::vector<std::pair<std::string, const ConvergencePoint*>>> lines;
    const ConvergencePoint* base = nullptr;
    for (const ConvergencePoint& q : panel->points) {
      if (q.base) base = &q;
      else lines[one_at_a_time ? q.setting : q.group].emplace_back(q.value, &q);
    }
    if (base) {
      if (lines.empty()) lines["base"];
      for (auto& [setting, points] : lines)
        points.emplace_back(base_value(base_scene, setting) + " (finest)", base);
    }
    blocks.plot.clear();
    for (auto& [name, points] : lines) {
      std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        const auto x = numeric(a.first.substr(0, a.first.find(' '))), y = numeric(b.first.substr(0, b.first.find(' ')));
        return x && y ? *x < *y : a.first < b.first;
      });
      std::string rows;
      // A point that hits its reference exactly (error 0, the finest against itself) has no place on a log axis.
      for (const auto& [value, q] : points)
        if (q->error > 0 && q->wall_seconds > 0)
          rows += fmt::format("{} {} \"{}\"\n", number(q->wall_seconds), number(q->error), label_of(value));
      const std::string title = name.empty() ? panel->points.front().setting : name;
      blocks.add(fmt::format("{} {}", panel->reference.metric, title), rows,
                 fmt::format("using 1:2 with linespoints title {}, '' index {} using 1:2:3 with labels offset 1,0.6 "
                             "font ',8' notitle",
                             gnuplot_quote(title), blocks.blocks));
    }
    std::string peer_rows;
    for (const PeerPoint& p : peers)
      if (p.reference == panel->reference.metric && p.error > 0)
        peer_rows += fmt::format("{} {} \"{} {}={}\"\n", number(p.wall_seconds), number(p.error), p.code, p.setting,
                                 p.value);
    if (!peer_rows.empty())
      blocks.add(panel->reference.metric + " peers", peer_rows,
                 fmt::format("using 1:2 with points pt 9 ps 1.5 lc rgb '#000000' title 'other codes', '' index {} "
                             "using 1:2:3 with labels offset 1,-0.8 font ',8' notitle",
                             blocks.blocks));
    std::string spread_line;
    if (panel->base_spread && *panel->base_spread > 0)
      spread_line = fmt::format(", {} with lines dt 2 lc rgb '#888888' title 'seed-to-seed spread (finest)'",
                                number(*panel->base_spread));
    const std::string ref_text = panel->reference.indicator ? "none: the indicator itself"
                                 : panel->reference.finest ? fmt::format("finest settings, {}", shown(panel->value))
                                                           : shown(panel->value);
    body += fmt::format(
        "set title {} font ',9'\nset xlabel 'wall seconds'\nset ylabel 'relative error'\nset logscale xy\n"
        "set format y '%.0e'\nset grid lc rgb '#dddddd'\nset key top right font ',9'\n{}{}\n",
        // Two lines: the metric and its reference, then where the reference comes from.
        fmt::format("{} . \"\\n\" . {}", gnuplot_quote(fmt::format("{} (reference: {})", panel->reference.metric, ref_text)),
                    gnuplot_quote(panel->reference.source)),
        blocks.plot.empty() ? "plot 1/0 notitle" : blocks.plot, blocks.plot.empty() ? "" : spread_line);
  }
  body += "unset multiplot\n";
  write_file(dir, stem + ".dat", blocks.data);
  write_file(dir, stem + ".gp",
             figure_script("error against run time of study " + study.name, stem,
                           stem + ".dat, table: " + stem + ".csv", 480 * columns, 420 * rows_of_panels, body));

  Figure f;
  f.stem = stem;
  f.data = stem + ".csv";
  f.title = "Error against run time";
  f.caption = fmt::format(
      "Each setting's relative error |metric / reference - 1| (its seeds averaged) against its wall seconds, one "
      "panel per reference of the study file; {}. The dashed line is the seed-to-seed spread at the finest "
      "settings: a difference below it is not resolved by this many seeds. The table is {}.csv (with each "
      "point's spread). The engine's defaults, in the table below with this study's errors at them: dt: auto at "
      "{} steps per collision, the fewest at which every analytic impact error (pair and wall restitution, "
      "contact duration, sliding impulse) stays under 1 % (studies/convergence-dt-pair.yaml, "
      "convergence-dt-wall.yaml); fluid_dt: auto at a CFL of {}: at twice that, the paper's horizontal 30 m/s / "
      "0.16 case keeps a third of the suspension (studies/convergence-paper-horizontal-30.yaml).",
      one_at_a_time ? "a line per setting, each varied alone from the finest settings (the base case)"
                    : "a line per combination of the other swept settings",
      stem, number(TimeParams{}.steps_per_collision), number(TimeParams{}.fluid_cfl));
  // The defaults against this study's evidence.
  f.table.push_back({"setting", "engine default", "reference", "error at the default", "seed spread there",
                     "seed spread, finest", "resolved by the seeds", "wall s at the default", "wall s, finest"});
  for (const ConvergencePanel& panel : panels) {
    std::map<std::string, const ConvergencePoint*> at_default;
    const ConvergencePoint* finest = nullptr;
    for (const ConvergencePoint& q : panel.points) {
      if (q.base) finest = &q;
      const auto d = default_of(q.setting);
      if (!q.base && d && (q.value == *d || (numeric(q.value) && numeric(*d) && *numeric(q.value) == *numeric(*d))))
        at_default[q.setting] = &q;
    }
    if (finest && !base_scene.empty())
      for (const std::string& setting : study_swept_paths(spec))
        if (const auto d = default_of(setting); d && !at_default.count(setting) && base_value(base_scene, setting) == *d)
          at_default[setting] = finest;  // the base runs at the default
    for (const auto& [setting, q] : at_default) {
      const std::string error = panel.reference.metric == "regime"
                                    ? fmt::format("{} of {} seeds labelled otherwise than {}",
                                                  std::lround(q->error * q->seeds), q->seeds, panel.base_label)
                                    : fmt::format("{:.3g} %", 100 * q->error);
      f.table.push_back({setting, *default_of(setting), panel.reference.metric, error,
                         q->spread ? fmt::format("{:.3g} %", 100 * *q->spread) : "-",
                         panel.base_spread ? fmt::format("{:.3g} %", 100 * *panel.base_spread) : "-",
                         resolved(*q, finest, panel.reference),
                         fmt::format("{:.1f}", q->wall_seconds),
                         finest ? fmt::format("{:.1f}", finest->wall_seconds) : "-"});
    }
  }
  if (f.table.size() == 1) f.table.clear();
  return f;
}

}  // namespace pneumap
