#pragma once
// `pneumap run STUDY.yaml [--db FILE] [-j N]`: runs a study's cases in
// parallel and records them in the result database.
//
// N workers (default: the core count), one engine per case, single-threaded
// inside; each worker has its own database connection and claims the next
// pending case, so several sweeps may share one database. A case's output
// folder is results/<study>/<case key> beside the database; its row in
// `runs` records status, wall seconds, engine version, the resolved scene
// and the summary's figures in `metrics`. Cases already done are skipped;
// cases left running by a killed sweep run again. Ctrl-C (the cancel flag)
// stops the cases in flight and puts them back to pending.

#include <atomic>
#include <string>
#include <vector>

#include "study/input/study_file.hpp"

namespace pneumap {

struct RunOptions {
  std::string db_path;  // empty: results/<study>.sqlite
  int jobs = 0;         // 0: the core count
  bool quiet = false;
  const std::atomic<bool>* cancel = nullptr;
};

struct RunSummary {
  int done = 0, failed = 0, unstable = 0, skipped = 0, released = 0;
  // Recorded cases whose stored scene differs from the one the study file
  // gives now (it was edited): kept as they are, and said so.
  std::vector<std::string> changed;
  std::string db_path;
};

RunSummary run_study(const Study& study, const RunOptions& options);

}  // namespace pneumap
