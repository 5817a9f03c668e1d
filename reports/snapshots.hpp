#pragma once
// Snapshot panels like the paper's Figures 1 and 2: the particles of each
// run's last recorded frame in the pipe, drawn to scale (horizontal pipes
// lying, one panel per case stacked; vertical pipes standing, side by
// side), each panel titled with the gas velocity, loading and regime.

#include <optional>
#include <string>

#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

enum class SnapshotColour { regime, speed };

// Writes DIR/snapshots-ORIENTATION.gp and one data file per case under
// DIR/snapshots/; nullopt when no run of that orientation kept a frame.
std::optional<Figure> snapshot_panels(Database& db, const ReportStudy& study, bool horizontal, const std::string& dir,
                                      SnapshotColour colour = SnapshotColour::regime);

}  // namespace pneumap
