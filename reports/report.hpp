#pragma once
// `pneumap report`: from the result database alone, for each study (or
// the one named), the phase diagrams, the snapshot panels, each run's time
// series and an index.html that shows them all and works offline.
//
// OUT/index.html
// OUT/STUDY/phase-ORIENTATION.{png,svg,gp,dat}
// OUT/STUDY/snapshots-ORIENTATION.{png,svg,gp} and snapshots/CASE.dat
// OUT/STUDY/series/CASE.{png,svg,gp,dat}

#include <stdexcept>
#include <string>
#include <vector>

namespace pneumap {

// Bad input for a report (exit 2): an empty database, an unknown study.
struct ReportInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReportOptions {
  std::string db_path, out_dir;
  std::string study;  // "" = every study
  // Other codes' runs of a convergence study's scene, drawn on its error
  // against run time (reports/error_vs_runtime.hpp); "" = none.
  std::string peers;
  // The snapshot panels' particles: "regime" (the run's colour, as in every
  // figure) or "speed" (each particle's speed on one scale).
  std::string snapshot_colour = "regime";
};

struct ReportSummary {
  int studies = 0, runs = 0, figures = 0;
  int still_to_run = 0;  // runs of a sweep in progress (pending, running, stopped)
  std::string index;  // path of index.html
};

// Throws GnuplotMissing (no gnuplot on PATH), ReportInputError,
// DatabaseError, or std::runtime_error when a file cannot be written or
// gnuplot fails.
ReportSummary write_report(const ReportOptions& opt);

}  // namespace pneumap
