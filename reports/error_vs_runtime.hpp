#pragma once
// Error against run time for a study with `reference` rows (a convergence
// study, docs/study.md): each point's relative error (its seeds averaged,
// reports/convergence_points.hpp) against its wall seconds, both
// logarithmic, one panel per reference (the label's agreement is in the
// table only); a line per swept setting (sweep_mode: one_at_a_time, the
// base case on every line) or per combination of the settings after the
// first (a grid), and the seed-to-seed spread at the finest settings as a
// dashed line. Peers (other codes' runs of the same scene, measured beside
// pneumap: bench/lammps/impact-pair.sh) are drawn as labelled points.
// Also error-vs-runtime.csv: setting, value, reference, error,
// wall_seconds, case, spread, seeds.

#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// One point of another code: `reference` is the metric it is an error of.
struct PeerPoint {
  std::string code, setting, value, reference;
  double error = 0, wall_seconds = 0;
};

// A peers table: a header line `code,setting,value,reference,error,wall_seconds`
// and a row per run. Throws ReportInputError naming the file and line.
std::vector<PeerPoint> read_peers(const std::string& path);

// Writes DIR/error-vs-runtime.{csv,dat,gp}; nullopt when the study's spec
// has no reference or no finished run has a referenced metric.
std::optional<Figure> error_vs_runtime(Database& db, const ReportStudy& study, const std::string& spec,
                                       const std::string& dir, const std::vector<PeerPoint>& peers = {});

}  // namespace pneumap
