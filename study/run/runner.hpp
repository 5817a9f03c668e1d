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
// cases left running by a killed sweep run again. Ctrl-C (the stop flag
// at SIGINT) stops the cases in flight and puts them back to pending;
// SIGTERM (Slurm at a job's time limit) stops them as `stopped`. Either
// way each leaves a checkpoint in its folder, and the next sweep goes on
// from it (as from the last periodic one, output.checkpoint, of a case
// killed with kill -9) rather than from t = 0.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "study/input/study_file.hpp"

namespace pneumap {

struct RunOptions {
  std::string db_path;  // empty: results/<study>.sqlite
  int jobs = 0;         // 0: the cores this process may use
  bool quiet = false;
  const std::atomic<int>* stop = nullptr;  // the signal that stops the sweep (SIGINT, SIGTERM), 0: none
  // Only the case with this key (run --case, what a Slurm array task runs);
  // only its row is added to the database. "": every case.
  std::string only_case;
  // Run again the recorded cases whose key matches this GLOB (run
  // --rerun): their results are removed and their scene is the study
  // file's now. nullopt: recorded cases are kept.
  std::optional<std::string> rerun;
};

struct RunSummary {
  int done = 0, failed = 0, unstable = 0, skipped = 0, released = 0, stopped = 0;
  int restarted = 0;  // cases that went on from a checkpoint
  int rerun = 0;      // recorded cases put back to run again (--rerun)
  // Recorded cases whose stored scene differs from the one the study file
  // gives now (it was edited): kept as they are, and said so.
  std::vector<std::string> changed;
  std::string db_path;
};

RunSummary run_study(const Study& study, const RunOptions& options);

// A study's database: the one given, or results/<study>.sqlite.
std::string study_db_path(const Study& study, const std::string& db_path);

// The cores this process may run on (its CPU affinity: what taskset or
// Slurm's binding leave it), at least 1.
int usable_cores();

// The case folder's name for a case key ("gas.velocity=10;seed=1" stays
// readable; path separators and other odd characters become '_').
std::string folder_of(const std::string& case_key);

// Records the study in the database: its row, its cases as pending (those
// not there yet; with only_case that case alone) and its expected labels.
// Returns the study's id. Throws std::invalid_argument when only_case is
// not a case of the study.
std::int64_t record_study(Database& db, const Study& study, const std::string& only_case = "");

// The case's resolved scene as DIR/scene.yaml, beside its outputs, so that
// its frames can be classified again (`pneumap classify frames.csv --scene
// scene.yaml`) or the case run on its own (`pneumap sim scene.yaml`).
void write_scene_file(const std::string& dir, const StudyCase& c);

// The resolved scene of a study case as text (what the database stores and
// checkpoints are written for).
std::string scene_text_of(const StudyCase& c);

}  // namespace pneumap
