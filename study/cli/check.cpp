// pneumap check SCENE: validates a scene and prints its stability figures.

#include <cstdio>
#include <memory>
#include <string>

#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap::cli {

void add_check(CLI::App& app, Action& action) {
  auto scene = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check", "validate a scene and print its stability figures");
  check->add_option("scene", *scene, "scene file")->required();
  check->callback([scene, &action] {
    action = [scene] {
      const SceneParams s = load_scene(*scene);
      std::fputs(check_report(*scene, s).c_str(), stdout);
      return exit_done;
    };
  });
}

}  // namespace pneumap::cli
