#pragma once
// The points of a convergence study (a study with `reference` rows,
// docs/study.md): its finished runs grouped by their settings, the seeds
// of a setting averaged, each point's error against its reference and the
// seed-to-seed spread beside it.
//
// A point's error is |mean / reference - 1|, the mean over its seeds; its
// spread is the standard deviation over the seeds over |reference| (none
// with one seed). A `finest` reference is the mean of the base case's runs
// (sweep_mode: one_at_a_time); an `indicator` is its own error (the mean of
// the metric, the spread its standard deviation). For the label (metric: regime), the error is
// the share of the point's seeds labelled otherwise than the base's most
// frequent label.

#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "reports/report_data.hpp"
#include "study/input/study_file.hpp"

namespace pneumap {

struct ConvergencePoint {
  std::string setting;  // the swept path the point varies ("base": the base case of a grid-less study)
  std::string value;    // its value, as in the case key
  std::string group;    // the other settings of a grid ("a=1 b=2"); "" in one_at_a_time
  std::string case_key; // without the seed
  bool base = false;    // the base case of a one_at_a_time study
  double error = 0, wall_seconds = 0;
  std::optional<double> spread;
  int seeds = 0;
};

struct ConvergencePanel {
  StudyReference reference;
  double value = 0;  // the reference value used (finest: the base's mean)
  std::vector<ConvergencePoint> points;
  std::optional<double> base_spread;  // the spread at the finest settings
  std::string base_label;             // metric: regime, the base's most frequent label
};

// One panel per reference; a finest reference without a finished base run has no points.
std::vector<ConvergencePanel> convergence_panels(Database& db, const ReportStudy& study, const std::string& spec);

// "a=1;b=true;seed=2" -> {{"a", "1"}, {"b", "true"}} (the seed left out).
std::vector<std::pair<std::string, std::string>> settings_of(const std::string& case_key);

}  // namespace pneumap
