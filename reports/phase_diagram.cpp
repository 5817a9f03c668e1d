#include "reports/phase_diagram.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <set>
#include <vector>

#include "reports/gnuplot.hpp"

namespace pneumap {
namespace {

// The smallest gap between sorted distinct values (1 when there is one).
double spacing(const std::vector<double>& v) {
  double s = 0;
  for (std::size_t k = 1; k < v.size(); ++k) s = s == 0 ? v[k] - v[k - 1] : std::min(s, v[k] - v[k - 1]);
  return s > 0 ? s : (v.empty() || v[0] == 0 ? 1.0 : 0.5 * std::abs(v[0]));
}

// Half-way to the neighbours of v[k] (half the spacing beyond the ends).
std::pair<double, double> cell_of(const std::vector<double>& v, std::size_t k, double s) {
  const double lo = k > 0 ? 0.5 * (v[k - 1] + v[k]) : v[k] - 0.5 * s;
  const double hi = k + 1 < v.size() ? 0.5 * (v[k] + v[k + 1]) : v[k] + 0.5 * s;
  return {lo, hi};
}

// gnuplot tics at each value, labelled as a reader sees it.
std::string tics(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += fmt::format("{}\"{}\" {}", out.empty() ? "" : ", ", shown(x), number(x));
  return out;
}

}  // namespace

std::optional<Figure> phase_diagram(const ReportStudy& study, bool horizontal, const std::string& dir) {
  std::vector<const StudyRun*> runs;
  for (const StudyRun& r : study.runs)
    if ((r.orientation != "vertical") == horizontal) runs.push_back(&r);
  if (runs.empty()) return std::nullopt;
  const std::string orientation = horizontal ? "horizontal" : "vertical";
  const std::string stem = "phase-" + orientation;

  std::set<double> us, as;
  for (const StudyRun* r : runs) {
    us.insert(r->gas_velocity);
    as.insert(r->loading);
  }
  const std::vector<double> u(us.begin(), us.end()), a(as.begin(), as.end());
  const double su = spacing(u), sa = spacing(a);
  const double dx = 0.14 * sa;  // the expected marker stands this far right
  const bool shade = u.size() >= 3 && a.size() >= 3;

  // Data blocks, each after a comment naming it; the script plots them by index.
  PlotBlocks blocks(stem,
                    fmt::format("# {} phase diagram of study {}: written by pneumap report\n", orientation, study.name));

  if (shade)
    for (const RegimeStyle& st : regime_styles()) {
      std::string rows;
      for (const StudyRun* r : runs) {
        if (&style_of(*r) != &st || r->regime.empty() || r->regime == "unclassified") continue;
        const auto [x0, x1] = cell_of(a, std::find(a.begin(), a.end(), r->loading) - a.begin(), sa);
        const auto [y0, y1] = cell_of(u, std::find(u.begin(), u.end(), r->gas_velocity) - u.begin(), su);
        rows += fmt::format("{} {} {:.6g} {:.6g} {:.6g} {:.6g}\n", number(r->loading), number(r->gas_velocity), x0, x1,
                            y0, y1);
      }
      blocks.add(fmt::format("{} region (loading U x0 x1 U0 U1)", st.name), rows,
                fmt::format("using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '{}' notitle",
                            st.colour));
    }

  const bool any_expected = std::any_of(runs.begin(), runs.end(), [](auto* r) { return !r->expected.empty(); });
  const std::string shift_left = any_expected ? fmt::format("-{}", number(dx)) : std::string();
  for (const RegimeStyle& st : regime_styles()) {
    std::string rows;
    for (const StudyRun* r : runs)
      if (&style_of(*r) == &st)
        rows += fmt::format("{} {} \"{}\" {} {}\n", number(r->loading), number(r->gas_velocity), r->case_key,
                            r->regime.empty() ? r->status : r->regime, r->expected.empty() ? "-" : r->expected);
    blocks.add(fmt::format("this project: {} (loading U case regime-or-status expected)", st.name), rows,
              fmt::format("using ($1{}):2 with points pt {} ps 2.2 lc rgb '{}' title {}", shift_left,
                          st.filled, st.colour, gnuplot_quote(st.name)));
  }
  for (const RegimeStyle& st : regime_styles()) {
    std::string rows;
    for (const StudyRun* r : runs)
      if (!r->expected.empty() && &style_of_regime(r->expected) == &st)
        rows += fmt::format("{} {} \"{}\" {}\n", number(r->loading), number(r->gas_velocity), r->case_key, r->expected);
    blocks.add(fmt::format("expected: {} (loading U case expected)", st.name), rows,
              fmt::format("using ($1+{}):2 with points pt {} ps 2.2 lw 2 lc rgb '{}' title {}", number(dx), st.open,
                          st.colour, gnuplot_quote(std::string(st.name) + " (expected)")));
  }
  for (const bool agree : {true, false}) {
    std::string rows;
    for (const StudyRun* r : runs)
      if (!r->expected.empty() && !still_to_run(*r) && (r->regime == r->expected) == agree)
        rows += fmt::format("{} {} \"{}\" {} {}\n", number(r->loading), number(r->gas_velocity), r->case_key,
                            r->regime.empty() ? r->status : r->regime, r->expected);
    blocks.add(fmt::format("{} the expected label (loading U case regime expected)", agree ? "agrees with" : "differs from"),
              rows,
              fmt::format("using 1:2:({}) with ellipses lw 2 lc rgb '{}' title '{}'", number(3.4 * dx),
                          agree ? "#2ca02c" : "#d62728", agree ? "agrees with expected" : "differs from expected"));
  }
  write_file(dir, stem + ".dat", blocks.data);

  const auto open = std::count_if(runs.begin(), runs.end(), [](const StudyRun* r) { return still_to_run(*r); });
  const std::string waiting = open > 0 ? fmt::format(" ({} still to run)", open) : "";
  const std::string body = fmt::format(
      "set title {}\n"
      "set xlabel 'solids loading (volume fraction / 0.65)'\n"
      "set ylabel 'gas velocity (m/s)'\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set xtics ({})\nset ytics ({})\n"
      "set grid front lc rgb '#dddddd'\n"
      "set key outside right top box opaque spacing 1.5 width 1\n"
      "set size ratio 0.8\n"
      "set style ellipse units xx\n"
      "{}\n",
      gnuplot_quote(fmt::format("{}: {} pipe, {} runs{}", study.name, orientation, runs.size(), waiting)),
      number(a.front() - 0.5 * sa), number(a.back() + 0.5 * sa), number(u.front() - 0.5 * su),
      number(u.back() + 0.5 * su), tics(a), tics(u), blocks.plot);
  write_file(dir, stem + ".gp",
             figure_script(fmt::format("{} phase diagram of study {}", orientation, study.name), stem,
                           stem + ".dat (blocks named inside)", 960, 620, body));

  Figure f;
  f.stem = stem;
  f.data = stem + ".dat";
  f.title = fmt::format("Phase diagram, {} pipe", orientation);
  f.caption = fmt::format(
      "Gas velocity against solids loading for the {} {} runs; filled markers are this project's labels{}.",
      runs.size(), orientation,
      any_expected ? ", open markers beside them the expected (paper's) labels, ringed green where they agree and "
                     "red where they differ"
                   : "");
  return f;
}

}  // namespace pneumap
