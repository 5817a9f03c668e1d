#pragma once
// Error against run time for a study with `reference` rows (a convergence
// study, docs/study.md): each run's relative error |metric / value - 1|
// against its wall seconds, both logarithmic, one panel per reference; a
// line per combination of the swept settings after the first (the
// contact-onset correction on and off, say), along the first setting's
// values. Also error-vs-runtime.csv: setting, value, reference, error,
// wall_seconds, case.

#include <optional>
#include <string>

#include "db/database.hpp"
#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// Writes DIR/error-vs-runtime.{csv,dat,gp}; nullopt when the study's spec
// has no reference or no finished run has a referenced metric.
std::optional<Figure> error_vs_runtime(Database& db, const ReportStudy& study, const std::string& spec,
                                       const std::string& dir);

}  // namespace pneumap
