#pragma once
// Time series of one run: the solids' mean axial velocity and the gas
// pressure drop over the whole run, and the classifier's statistics over
// its window, in three panels sharing the time axis.

#include <optional>
#include <string>

#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// Writes DIR/series/CASE.{dat,gp}; nullopt when the run has no series.
std::optional<Figure> time_series(Database& db, const StudyRun& run, const std::string& dir);

}  // namespace pneumap
