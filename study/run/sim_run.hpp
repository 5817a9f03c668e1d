#pragma once
// `pneumap sim`: one scene run from start to end, writing summary.json,
// frames.csv and the ParaView files into an output folder.

#include <atomic>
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
  // Set from outside (Ctrl-C in a sweep): the run stops at its next chunk
  // of steps and reports cancelled; what it wrote is not a result.
  const std::atomic<bool>* cancel = nullptr;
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
  std::string reason;
  double wall_seconds = 0;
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
