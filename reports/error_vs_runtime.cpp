#include "reports/error_vs_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "reports/gnuplot.hpp"
#include "study/input/study_file.hpp"

namespace pneumap {
namespace {

// "a=1;b=true" -> {{"a", "1"}, {"b", "true"}}.
std::vector<std::pair<std::string, std::string>> settings_of(const std::string& case_key) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < case_key.size()) {
    const std::size_t end = std::min(case_key.find(';', start), case_key.size());
    const std::string part = case_key.substr(start, end - start);
    const std::size_t eq = part.find('=');
    if (eq != std::string::npos) out.emplace_back(part.substr(0, eq), part.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

// The first setting's value as a number, for ordering (a sweep of words,
// such as time.integrator, keeps its order as text).
std::optional<double> numeric(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return std::nullopt;
  return v;
}

struct Point {
  std::string setting, value, group, case_key;
  double error, wall_seconds;
};

}  // namespace

std::optional<Figure> error_vs_runtime(Database& db, const ReportStudy& study, const std::string& spec,
                                       const std::string& dir) {
  const std::vector<StudyReference> refs = study_references(spec);
  if (refs.empty()) return std::nullopt;
  std::string csv = "setting,value,reference,error,wall_seconds,case\n";
  std::vector<std::vector<Point>> panels(refs.size());
  for (std::size_t k = 0; k < refs.size(); ++k)
    for (const StudyRun& r : study.runs) {
      if (r.status != "done") continue;
      const std::optional<double> v = db.run_metric(r.id, refs[k].metric);
      if (!v) continue;
      const auto settings = settings_of(r.case_key);
      Point p;
      p.setting = settings.empty() ? "base" : settings.front().first;
      p.value = settings.empty() ? "" : settings.front().second;
      for (std::size_t s = 1; s < settings.size(); ++s)
        p.group += fmt::format("{}{}={}", p.group.empty() ? "" : " ", settings[s].first, settings[s].second);
      p.case_key = r.case_key;
      p.error = std::abs(*v / refs[k].value - 1.0);
      p.wall_seconds = r.wall_seconds;
      panels[k].push_back(p);
      csv += fmt::format("{},{},{},{},{},{}\n", p.setting, p.value, refs[k].metric, number(p.error),
                         number(p.wall_seconds), p.case_key);
    }
  if (std::all_of(panels.begin(), panels.end(), [](const auto& p) { return p.empty(); })) return std::nullopt;

  const std::string stem = "error-vs-runtime";
  write_file(dir, stem + ".csv", csv);
  PlotBlocks blocks(stem, fmt::format("# error against run time of study {}: written by pneumap report\n", study.name));
  std::string body = fmt::format("set multiplot layout 1,{} title {}\n", refs.size(),
                                 gnuplot_quote(fmt::format("{}: relative error against wall seconds", study.name)));
  for (std::size_t k = 0; k < refs.size(); ++k) {
    std::map<std::string, std::vector<const Point*>> groups;
    for (const Point& p : panels[k]) groups[p.group].push_back(&p);
    blocks.plot.clear();
    for (auto& [group, points] : groups) {
      // Along the first setting's values, so the line joins neighbours.
      std::sort(points.begin(), points.end(), [](const Point* a, const Point* b) {
        const auto x = numeric(a->value), y = numeric(b->value);
        return x && y ? *x < *y : a->value < b->value;
      });
      std::string rows;
      // A run that hits its reference exactly (error 0) has no place on a log axis.
      for (const Point* p : points)
        if (p->error > 0 && p->wall_seconds > 0)
          rows += fmt::format("{} {} {}\n", number(p->wall_seconds), number(p->error), p->value);
      blocks.add(fmt::format("{} {}", refs[k].metric, group.empty() ? "(all)" : group), rows,
                 fmt::format("using 1:2 with linespoints title {}, '' index {} using 1:2:3 with labels offset 1,0.6 "
                             "font ',8' notitle",
                             gnuplot_quote(group.empty() ? panels[k].front().setting : group), blocks.blocks));
    }
    body += fmt::format(
        "set title {}\nset xlabel 'wall seconds'\nset ylabel 'relative error'\nset logscale xy\n"
        "set format y '%.0e'\nset grid lc rgb '#dddddd'\nset key top right\n{}\n",
        gnuplot_quote(fmt::format("{} (reference {}{})", refs[k].metric, number(refs[k].value),
                                  refs[k].source.empty() ? "" : ": " + refs[k].source)),
        blocks.plot.empty() ? "plot 1/0 notitle" : blocks.plot);
  }
  body += "unset multiplot\n";
  write_file(dir, stem + ".dat", blocks.data);
  write_file(dir, stem + ".gp",
             figure_script("error against run time of study " + study.name, stem,
                           stem + ".dat, table: " + stem + ".csv", 480 * static_cast<int>(refs.size()), 480, body));
  Figure f;
  f.stem = stem;
  f.data = stem + ".csv";
  f.title = "Error against run time";
  f.caption = fmt::format(
      "Each finished run's relative error |metric / reference - 1| against its wall seconds, one panel per "
      "reference of the study file, labelled with the value of {}; a line per combination of the other swept "
      "settings. The table is {}.csv.",
      panels.front().empty() ? "the first swept setting" : panels.front().front().setting, stem);
  return f;
}

}  // namespace pneumap
