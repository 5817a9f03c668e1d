#pragma once
// `pneumap sim`: one scene run from start to end, writing summary.json,
// frames.csv and the ParaView files into an output folder.

#include <atomic>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "classifiers/regime.hpp"
#include "db/database.hpp"
#include "engine/params.hpp"

namespace pneumap {

struct SimOptions {
  std::string out_dir;
  bool quiet = false;
  // Set from outside to the signal that stops the run (SIGINT: Ctrl-C,
  // SIGTERM: Slurm at a job's time limit): the run stops at its next chunk
  // of steps, writes a checkpoint (with scene_text) and reports cancelled
  // (SIGINT) or stopped (SIGTERM); what it wrote is not a result.
  const std::atomic<int>* stop = nullptr;
  // The scene as text, what a checkpoint is written for and checked
  // against on restart (study/run/checkpoint_file.hpp); empty: the run
  // writes no checkpoint.
  std::string scene_text;
  // Go on from the checkpoint in this folder (sim --restart) instead of
  // from t = 0; another folder than out_dir has its frames.csv, gas.csv
  // and ParaView files copied into out_dir first. Throws CheckpointError
  // when the checkpoint is missing, damaged, or of another build or scene.
  std::string restart_dir;
  // Stop as SIGTERM would, with a checkpoint, once the run reaches this
  // simulated time (s; sim --stop-at: a long run in slices); infinity: never.
  double stop_at = std::numeric_limits<double>::infinity();
  // Classify the recorded frames at t >= this (s): the label goes into
  // summary.json and SimResult. Frames are fed to the classifier as they
  // are recorded, whether or not frames.csv is written.
  std::optional<double> classify_from;
  // OpenMP threads for the run's loops (Simulation::set_threads): the
  // result is the same on any number.
  int threads = 1;
};

struct SimResult {
  bool unstable = false;
  bool cancelled = false;
  bool stopped = false;          // by SIGTERM, with a checkpoint to go on from
  double restarted_from = -1;    // s: the checkpoint it went on from (-1: it started at t = 0)
  double stopped_at = 0;         // s, of a cancelled or stopped run
  std::string reason;
  // Sentences about what the run went past without stopping (summary.json
  // `warnings`: overlaps past a tenth of d, study/input/overlap_warning.hpp).
  std::vector<std::string> warnings;
  double wall_seconds = 0;  // summed over the run's parts when it was restarted
  long steps = 0;
  // The summary's figures, name -> value (the study runner's metrics).
  std::vector<std::pair<std::string, double>> metrics;
  // With SimOptions::classify_from, for a run that finished (not unstable,
  // not cancelled) and recorded a frame in the window.
  std::optional<Classification> classification;
  // Per recorded frame: the solids' mean axial velocity (m/s) and, while
  // the gas flows, the pressure drop between the first and last cell
  // columns (Pa) averaged over the fluid steps since the frame before.
  std::vector<SeriesPoint> series;
  // The last recorded frame (the report's snapshot), of a run that
  // finished: empty when it went unstable or was cancelled.
  Snapshot snapshot;
};

// Runs the scene; throws std::runtime_error when an output cannot be written.
SimResult run_scene(const SceneParams& s, const std::vector<ParticleInit>& particles, const SimOptions& opt);

}  // namespace pneumap
