#include "reports/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>

#include "reports/gnuplot.hpp"

namespace pneumap {
namespace {

// key=value;key=value -> pairs, in order.
std::vector<std::pair<std::string, std::string>> axes_of(const std::string& case_key) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < case_key.size()) {
    std::size_t end = case_key.find(';', start);
    if (end == std::string::npos) end = case_key.size();
    const std::string item = case_key.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

// What a phase diagram already separates: its axes, the seeds and the pipe.
bool is_map_axis(const std::string& key) {
  return key == "gas.velocity" || key == "particles.loading" || key == "seed" || key == "pipe.orientation";
}

// The metrics the table compares, by their database names and headings.
struct Shown {
  const char* metric;
  const char* heading;
};
constexpr Shown kShares[] = {{"suspended_share", "suspended"}, {"heap_share", "heap"}, {"spanning_share", "spanning"}};

struct Stats {
  double mean = NAN, sd = NAN;
  int n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / (v.size() - 1));
  }
  return s;
}

// The change of a mean from the base's, and in standard errors of the
// difference where both have a spread ("" when neither has).
std::string change(const Stats& base, const Stats& s) {
  if (!(std::isfinite(base.mean) && std::isfinite(s.mean))) return "-";
  const double d = s.mean - base.mean;
  const double se2 = (std::isfinite(base.sd) ? base.sd * base.sd / base.n : 0.0) +
                     (std::isfinite(s.sd) ? s.sd * s.sd / s.n : 0.0);
  if (se2 <= 0) return fmt::format("{:+.3f}", d);
  return fmt::format("{:+.3f} ({:+.1f} SE)", d, d / std::sqrt(se2));
}

}  // namespace

std::string variant_of(const std::string& case_key) {
  std::string out;
  for (const auto& [key, value] : axes_of(case_key))
    if (!is_map_axis(key)) out += (out.empty() ? "" : ";") + key + "=" + value;
  return out;
}

std::optional<Figure> sensitivity_panels(Database& db, const ReportStudy& study, bool horizontal,
                                         const std::string& dir) {
  std::vector<const StudyRun*> runs;
  for (const StudyRun& r : study.runs)
    if ((r.orientation != "vertical") == horizontal && !variant_of(r.case_key).empty()) runs.push_back(&r);
  if (runs.empty()) return std::nullopt;
  const std::string orientation = horizontal ? "horizontal" : "vertical";
  const std::string stem = "sensitivity-" + orientation;

  // Variants in the order the study first lists them, and the cases.
  std::vector<std::string> variants;
  for (const StudyRun* r : runs)
    if (std::find(variants.begin(), variants.end(), variant_of(r->case_key)) == variants.end())
      variants.push_back(variant_of(r->case_key));
  if (variants.size() < 2) return std::nullopt;  // one variant: the phase diagram says it all
  std::set<double> us, as;
  std::map<std::string, int> seed_rank;  // a run's place among its case's seeds
  std::map<std::string, int> seeds_at;
  for (const StudyRun* r : runs) {
    us.insert(r->gas_velocity);
    as.insert(r->loading);
  }
  const std::vector<double> u(us.begin(), us.end()), a(as.begin(), as.end());
  const auto spacing = [](const std::vector<double>& v) {
    double s = 0;
    for (std::size_t k = 1; k < v.size(); ++k) s = s == 0 ? v[k] - v[k - 1] : std::min(s, v[k] - v[k - 1]);
    return s > 0 ? s : (v.empty() || v[0] == 0 ? 1.0 : 0.5 * std::abs(v[0]));
  };
  const double su = spacing(u), sa = spacing(a);
  const auto cell_key = [](const StudyRun* r) { return fmt::format("{}|{}|{}", variant_of(r->case_key), r->gas_velocity, r->loading); };
  for (const StudyRun* r : runs) seed_rank[r->case_key] = seeds_at[cell_key(r)]++;

  // Data: per variant, a block per regime (this project's, one marker per
  // seed stacked around the case) and a block per expected regime.
  std::string data = fmt::format("# {} sensitivity panels of study {}: written by pneumap report\n", orientation,
                                 study.name);
  int index = 0;
  std::string panels;
  const double dx = 0.14 * sa;
  for (const std::string& v : variants) {
    std::vector<std::string> clauses;
    for (const RegimeStyle& st : regime_styles()) {
      std::string rows;
      for (const StudyRun* r : runs) {
        if (variant_of(r->case_key) != v || &style_of(*r) != &st) continue;
        const int n = seeds_at[cell_key(r)];
        const double y = r->gas_velocity + (seed_rank[r->case_key] - 0.5 * (n - 1)) * 0.12 * su;
        rows += fmt::format("{} {} \"{}\"\n", number(r->loading - dx), number(y), r->case_key);
      }
      if (rows.empty()) continue;
      data += fmt::format("\n\n# {}: {}\n{}", v, st.name, rows);
      clauses.push_back(fmt::format("'{}.dat' index {} using 1:2 with points pt {} ps 1.8 lc rgb '{}' title {}", stem,
                                    index++, st.filled, st.colour, gnuplot_quote(st.name)));
    }
    for (const RegimeStyle& st : regime_styles()) {
      std::string rows;
      std::set<std::pair<double, double>> done;
      for (const StudyRun* r : runs) {
        if (variant_of(r->case_key) != v || r->expected.empty() || &style_of_regime(r->expected) != &st) continue;
        if (!done.insert({r->loading, r->gas_velocity}).second) continue;
        rows += fmt::format("{} {} \"{}\"\n", number(r->loading + dx), number(r->gas_velocity), r->expected);
      }
      if (rows.empty()) continue;
      data += fmt::format("\n\n# {}: expected {}\n{}", v, st.name, rows);
      clauses.push_back(fmt::format("'{}.dat' index {} using 1:2 with points pt {} ps 1.8 lw 2 lc rgb '{}' title {}",
                                    stem, index++, st.open, st.colour,
                                    gnuplot_quote(std::string(st.name) + " (expected)")));
    }
    panels += fmt::format("set title {}\nplot {}\n", gnuplot_quote(v), fmt::join(clauses, ", \\\n     "));
  }
  write_file(dir, stem + ".dat", data);

  const int n = static_cast<int>(variants.size());
  const std::string body = fmt::format(
      "set multiplot layout 1,{} title {}\n"
      "set xlabel 'solids loading (volume fraction / 0.65)'\nset ylabel 'gas velocity (m/s)'\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set grid lc rgb '#dddddd'\nset key below horizontal font ',8'\n"
      "{}unset multiplot\n",
      n, gnuplot_quote(fmt::format("{}: {} pipe, labels by variant (one marker per seed; open: expected)", study.name,
                                   orientation)),
      number(a.front() - 0.5 * sa), number(a.back() + 0.5 * sa), number(u.front() - 0.5 * su),
      number(u.back() + 0.5 * su), panels);
  write_file(dir, stem + ".gp",
             figure_script(fmt::format("{} sensitivity panels of study {}", orientation, study.name), stem,
                           stem + ".dat (blocks named inside)", std::max(640, 330 * n), 520, body));

  Figure f;
  f.stem = stem;
  f.data = stem + ".dat";
  f.title = fmt::format("What each variant moves, {} pipe", orientation);
  f.caption = fmt::format(
      "One phase diagram per variant ({}), every seed's label at its case, the expected (paper's) label open beside "
      "it. The table gives, per case and variant, the labels over the seeds, the seeds' mean shares and their change "
      "from the first variant, in standard errors of the difference of the means.",
      fmt::join(variants, ", "));

  // The table.
  f.table.push_back({"U (m/s)", "loading", "variant", "labels", "expected"});
  for (const Shown& s : kShares) {
    f.table[0].push_back(s.heading);
    f.table[0].push_back(std::string(s.heading) + " change");
  }
  std::map<std::string, std::vector<const StudyRun*>> by_cell;
  for (const StudyRun* r : runs) by_cell[cell_key(r)].push_back(r);
  for (double uu : u)
    for (double aa : a) {
      std::vector<Stats> base;
      for (const std::string& v : variants) {
        const auto it = by_cell.find(fmt::format("{}|{}|{}", v, uu, aa));
        if (it == by_cell.end()) continue;
        std::string labels;
        std::string expected;
        for (const StudyRun* r : it->second) {
          labels += (labels.empty() ? "" : ", ") + (r->regime.empty() ? r->status : r->regime);
          if (!r->expected.empty()) expected = r->expected;
        }
        std::vector<std::string> row = {shown(uu), shown(aa), v, labels, expected.empty() ? "-" : expected};
        std::vector<Stats> these;
        for (const Shown& s : kShares) {
          std::vector<double> values;
          for (const StudyRun* r : it->second)
            if (const auto m = db.run_metric(r->id, s.metric)) values.push_back(*m);
          these.push_back(stats(values));
        }
        const bool is_base = base.empty();
        if (is_base) base = these;
        for (std::size_t k = 0; k < these.size(); ++k) {
          row.push_back(std::isfinite(these[k].mean) ? fmt::format("{:.3f}", these[k].mean) : "-");
          row.push_back(is_base ? "-" : change(base[k], these[k]));
        }
        f.table.push_back(row);
      }
    }
  return f;
}

}  // namespace pneumap
