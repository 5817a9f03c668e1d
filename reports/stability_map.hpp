#pragma once
// Stability map of a study that sweeps contact.stiffness and time.dt: the
// stiffness (log) against dt (log), one marker per case coloured by its
// status (ok, unstable, failed), under the contact law's critical dt as a
// function of stiffness (engine/stability.hpp's stability_figures for the
// study's scene at each stiffness).
//
// A dt above the critical dt is refused at input, and a study with one
// refused case runs none (docs/study.md), so no refused case reaches the
// database: the region above the line is where they would be, and the
// caption says so.

#include <optional>
#include <string>

#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// Writes DIR/stability-map.{dat,gp}; nullopt unless every run's case key
// gives both contact.stiffness and time.dt. The caller draws it.
std::optional<Figure> stability_map(const ReportStudy& study, const std::string& dir);

// The critical dt (s) of a run's stored scene with contact.stiffness set to
// `stiffness` (and dt: auto, so that the scene is not refused for its own
// dt); nullopt when that scene cannot be resolved here (a frames file that
// is gone, a Hertz law, which has no stiffness key).
std::optional<double> critical_dt_at(const std::string& scene_text, double stiffness);

}  // namespace pneumap
