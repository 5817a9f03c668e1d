// pneumap sim SCENE --out DIR [--quiet] [--classify-from T0] [--threads N]: one run.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include "engine/initial.hpp"
#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"
#include "study/run/sim_run.hpp"

namespace pneumap::cli {
namespace {

struct SimArgs {
  std::string scene, out;
  bool quiet = false;
  std::optional<double> classify_from;
  int threads = 1;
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
  so.out_dir = a.out;
  so.quiet = a.quiet;
  so.classify_from = a.classify_from;
  so.threads = a.threads;
  const SimResult r = run_scene(s, particles, so);
  if (r.unstable) {
    std::fprintf(stderr, "unstable: %s: %s (status written to %s/summary.json)\n", a.scene.c_str(), r.reason.c_str(),
                 a.out.c_str());
    return exit_unstable;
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
  sim->callback([a, &action] { action = [a] { return run_sim(*a); }; });
}

}  // namespace pneumap::cli
