// pneumap sim SCENE --out DIR [--quiet] [--classify-from T0] [--threads N]
//   [--restart DIR]: one run. SIGTERM (Slurm at a job's time limit) and
// Ctrl-C stop it with a checkpoint in DIR; --restart goes on from one.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include "engine/initial.hpp"
#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"
#include "study/run/checkpoint_file.hpp"
#include "study/run/sim_run.hpp"

namespace pneumap::cli {
namespace {

std::atomic<int> stop_signal{0};
extern "C" void on_sim_stop(int sig) { stop_signal = sig; }

// The scene as its checkpoints know it: the file as YAML reads it, so a
// changed comment or layout still restarts, a changed value does not.
std::string scene_text_of(const std::string& path) {
  YAML::Emitter e;
  e << YAML::LoadFile(path);
  return e.c_str();
}

struct SimArgs {
  std::string scene, out;
  bool quiet = false;
  std::optional<double> classify_from;
  int threads = 1;
  std::string restart;
  std::optional<double> stop_at;
};

int run_sim(const SimArgs& a) {
  const SceneParams s = load_scene(a.scene);
  if (a.classify_from && *a.classify_from >= s.time.duration) {
    std::fprintf(stderr, "error: --classify-from: %g s is not before the end of %s (time.duration %g s)\n",
                 *a.classify_from, a.scene.c_str(), s.time.duration);
    return exit_bad_input;
  }
  std::vector<ParticleInit> particles;
  try {
    particles = place_particles(s);
  } catch (const PlacementError& e) {
    std::fprintf(stderr, "error: %s: particles.init: %s\n", a.scene.c_str(), e.what());
    return exit_bad_input;
  }
  SimOptions so;
  so.scene_text = scene_text_of(a.scene);
  if (!a.restart.empty()) {
    if (!has_checkpoint(a.restart)) {
      std::fprintf(stderr, "error: --restart: no checkpoint in %s (%s)\n", a.restart.c_str(),
                   checkpoint_path(a.restart).c_str());
      return exit_bad_input;
    }
    if (const std::string why = checkpoint_mismatch(read_checkpoint_info(a.restart), so.scene_text); !why.empty()) {
      std::fprintf(stderr, "error: --restart: %s cannot go on with %s: %s\n", checkpoint_path(a.restart).c_str(),
                   a.scene.c_str(), why.c_str());
      return exit_bad_input;
    }
    so.restart_dir = a.restart;
  }
  std::signal(SIGTERM, on_sim_stop);
  std::signal(SIGINT, on_sim_stop);
  so.stop = &stop_signal;
  so.out_dir = a.out;
  if (a.stop_at) so.stop_at = *a.stop_at;
  so.quiet = a.quiet;
  so.classify_from = a.classify_from;
  so.threads = a.threads;
  const SimResult r = run_scene(s, particles, so);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s: %s\n", a.scene.c_str(), w.c_str());
  if (r.unstable) {
    std::fprintf(stderr, "unstable: %s: %s (status written to %s/summary.json)\n", a.scene.c_str(), r.reason.c_str(),
                 a.out.c_str());
    return exit_unstable;
  }
  if (r.cancelled) {
    std::fprintf(stderr, "%s at t = %g s: checkpoint %s; go on with: pneumap sim %s --restart %s --out %s\n",
                 r.stopped ? "stopped" : "interrupted (Ctrl-C)", r.stopped_at, checkpoint_path(a.out).c_str(),
                 a.scene.c_str(), a.out.c_str(), a.out.c_str());
    return exit_other;
  }
  if (!a.quiet && isatty(STDERR_FILENO))
    std::fprintf(stderr, "done: %ld steps in %.2f s wall; %s/summary.json\n", r.steps, r.wall_seconds, a.out.c_str());
  if (r.classification) std::printf("%s\n", r.classification->regime.c_str());
  return exit_done;
}

}  // namespace

void add_sim(CLI::App& app, Action& action) {
  auto a = std::make_shared<SimArgs>();
  CLI::App* sim = app.add_subcommand("sim", "run one scene");
  sim->add_option("scene", a->scene, "scene file (docs/scene.md)")->required();
  sim->add_option("--out", a->out, "output folder for summary.json, frames.csv, ParaView files")->required();
  sim->add_flag("--quiet", a->quiet, "no progress display");
  sim->add_option("--classify-from", a->classify_from,
                  "label the frames at t >= T0 s; the regime goes into summary.json and stdout")
      ->check(CLI::NonNegativeNumber);
  sim->add_option("--threads", a->threads,
                  "run on N threads (default 1); the result is the same to the bit on any N")
      ->check(CLI::Range(1, 256));
  sim->add_option("--restart", a->restart,
                  "go on from the checkpoint in DIR (a stopped run's output folder); the result equals the run never "
                  "stopped, bit for bit");
  sim->add_option("--stop-at", a->stop_at,
                  "stop at this simulated time (s) with a checkpoint, as SIGTERM would: a long run in slices")
      ->check(CLI::PositiveNumber);
  sim->callback([a, &action] { action = [a] { return run_sim(*a); }; });
}

}  // namespace pneumap::cli
