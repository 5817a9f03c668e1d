#include "reports/convergence_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

namespace pneumap {

std::vector<std::pair<std::string, std::string>> settings_of(const std::string& case_key) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < case_key.size()) {
    const std::size_t end = std::min(case_key.find(';', start), case_key.size());
    const std::string part = case_key.substr(start, end - start);
    const std::size_t eq = part.find('=');
    if (eq != std::string::npos && part.substr(0, eq) != "seed") out.emplace_back(part.substr(0, eq), part.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

namespace {

// A run's figure for a reference: its metric, or for the label 1 when it
// differs from the base's and 0 when it agrees.
struct Sample {
  double value, wall_seconds;
};

struct Setting {
  ConvergencePoint point;
  std::vector<Sample> samples;
};

double mean_of(const std::vector<Sample>& s) {
  double sum = 0;
  for (const Sample& x : s) sum += x.value;
  return sum / static_cast<double>(s.size());
}

std::optional<double> deviation_of(const std::vector<Sample>& s) {
  if (s.size() < 2) return std::nullopt;
  const double m = mean_of(s);
  double ss = 0;
  for (const Sample& x : s) ss += (x.value - m) * (x.value - m);
  return std::sqrt(ss / static_cast<double>(s.size() - 1));
}

std::string most_frequent(const std::vector<std::string>& labels) {
  std::map<std::string, int> n;
  for (const std::string& l : labels) ++n[l];
  std::string best;
  int most = 0;
  for (const auto& [label, count] : n)  // ties: the first in name order, so the choice does not depend on run order
    if (count > most) best = label, most = count;
  return best;
}

}  // namespace

std::vector<ConvergencePanel> convergence_panels(Database& db, const ReportStudy& study, const std::string& spec) {
  const bool one_at_a_time = study_sweep_mode(spec) == SweepMode::one_at_a_time;
  std::vector<ConvergencePanel> panels;
  for (const StudyReference& ref : study_references(spec)) {
    ConvergencePanel panel;
    panel.reference = ref;
    const bool label = ref.metric == "regime";
    // The label's reference: the base's most frequent label.
    if (label) {
      std::vector<std::string> base_labels;
      for (const StudyRun& r : study.runs)
        if (r.status == "done" && one_at_a_time && settings_of(r.case_key).empty()) base_labels.push_back(r.regime);
      panel.base_label = most_frequent(base_labels);
    }
    // The finished runs by point (case key without its seed).
    std::map<std::string, Setting> points;
    for (const StudyRun& r : study.runs) {
      if (r.status != "done") continue;
      const auto settings = settings_of(r.case_key);
      const std::optional<double> v =
          label ? std::optional<double>(r.regime == panel.base_label ? 0.0 : 1.0) : db.run_metric(r.id, ref.metric);
      if (!v) continue;
      ConvergencePoint p;
      p.base = one_at_a_time && settings.empty();
      p.setting = settings.empty() ? "base" : settings.front().first;
      p.value = settings.empty() ? "" : settings.front().second;
      for (std::size_t s = 1; s < settings.size(); ++s)
        p.group += fmt::format("{}{}={}", p.group.empty() ? "" : " ", settings[s].first, settings[s].second);
      p.case_key = case_key(settings, false, 0);
      Setting& s = points[p.case_key];
      if (s.samples.empty()) s.point = p;
      s.samples.push_back({*v, r.wall_seconds});
    }
    if (ref.finest) {
      const auto base = points.find("");
      if (base == points.end() || base->second.samples.empty() || (label && panel.base_label.empty())) {
        panels.push_back(panel);
        continue;
      }
      panel.value = label ? 1.0 : mean_of(base->second.samples);
    } else {
      panel.value = ref.indicator ? 1.0 : ref.value;  // an indicator is its own error
    }
    for (auto& [key, s] : points) {
      if (s.samples.empty()) continue;
      ConvergencePoint p = s.point;
      p.seeds = static_cast<int>(s.samples.size());
      double wall = 0;
      for (const Sample& x : s.samples) wall += x.wall_seconds;
      p.wall_seconds = wall / p.seeds;
      if (label) {
        p.error = mean_of(s.samples);  // the share labelled otherwise
      } else if (ref.indicator) {
        p.error = std::abs(mean_of(s.samples));
        p.spread = deviation_of(s.samples);
      } else if (panel.value != 0) {
        p.error = std::abs(mean_of(s.samples) / panel.value - 1.0);
        if (const auto d = deviation_of(s.samples)) p.spread = *d / std::abs(panel.value);
      } else {
        continue;  // a finest reference of 0 has no relative error
      }
      if (p.base) panel.base_spread = p.spread;
      panel.points.push_back(p);
    }
    panels.push_back(panel);
  }
  return panels;
}

}  // namespace pneumap
