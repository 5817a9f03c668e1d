// pneumap classify FRAMES --scene SCENE [--from T0] [--json]: labels
// recorded frames; the last line of plain output is the regime.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"
#include "study/run/classify_frames.hpp"

namespace pneumap::cli {
namespace {

struct ClassifyArgs {
  std::string frames, scene;
  std::optional<double> from;
  bool json = false;
};

int run_classify(const ClassifyArgs& a) {
  const SceneParams s = load_scene(a.scene);
  const Classification c =
      classify_frames_file(a.frames, pipe_geometry(s), a.from ? *a.from : default_classify_from(s));
  std::fputs((a.json ? classification_json(c) : classification_text(c)).c_str(), stdout);
  return exit_done;
}

}  // namespace

void add_classify(CLI::App& app, Action& action) {
  auto a = std::make_shared<ClassifyArgs>();
  CLI::App* classify = app.add_subcommand("classify", "label recorded frames with a flow regime");
  classify->add_option("frames", a->frames, "frames.csv (docs/cli.md)")->required();
  classify->add_option("--scene", a->scene, "the scene the frames were recorded in (its pipe)")->required();
  classify->add_option("--from", a->from, "classify frames at t >= T0 s (default: the scene's gas.start)")
      ->check(CLI::NonNegativeNumber);
  classify->add_flag("--json", a->json, "print the label, confidence and every statistic as JSON");
  classify->callback([a, &action] { action = [a] { return run_classify(*a); }; });
}

}  // namespace pneumap::cli
