#pragma once
// A run's checkpoint file, DIR/checkpoint.bin: what `pneumap sim` writes
// every output.checkpoint seconds of simulated time and when it is stopped
// (SIGTERM, Ctrl-C), and what `pneumap sim SCENE --restart DIR` and the
// study runner go on from.
//
// Layout: a text line "pneumap checkpoint 1", then (in StateArchive's
// bytes) the engine version, the scene as text, the simulated time, and
// the state with its length and an FNV-1a hash. The state is the run
// loop's, the simulation's, the classifier's (sim_run.cpp).
//
// A checkpoint is read only by the build that wrote it (its engine
// version) and only for the scene it was written for: a restart equals,
// bit for bit, the run that was never stopped, which another build or
// another scene cannot promise. It is written to a temporary file, synced
// and renamed, so a run killed while writing one keeps the one before.

#include <string>

#include "engine/state_archive.hpp"

namespace pneumap {

std::string checkpoint_path(const std::string& dir);
bool has_checkpoint(const std::string& dir);

struct CheckpointInfo {
  std::string engine_version, scene_text;
  double time = 0;  // s, simulated
};

void write_checkpoint(const std::string& dir, const std::string& scene_text, double time, const StateArchive& state);

// The header alone; throws CheckpointError naming the file when it is not
// a checkpoint.
CheckpointInfo read_checkpoint_info(const std::string& dir);

// Why this checkpoint cannot be restarted with this build and scene, or ""
// when it can.
std::string checkpoint_mismatch(const CheckpointInfo& info, const std::string& scene_text);

// The state, ready to read; throws CheckpointError naming the file when it
// is damaged, of another build or of another scene.
StateArchive read_checkpoint(const std::string& dir, const std::string& scene_text);

void remove_checkpoint(const std::string& dir);

}  // namespace pneumap
