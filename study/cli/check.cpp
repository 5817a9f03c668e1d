// pneumap check SCENE: validates a scene and prints its stability figures;
// pneumap check STUDY: validates a study and prints each case's.

#include <cstdio>
#include <memory>
#include <string>

#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"
#include "study/input/study_check_report.hpp"

namespace pneumap::cli {

void add_check(CLI::App& app, Action& action) {
  auto scene = std::make_shared<std::string>();
  CLI::App* check =
      app.add_subcommand("check", "validate a scene (or a study's every case) and print its stability figures");
  check->add_option("scene", *scene, "scene file, or study file")->required();
  check->callback([scene, &action] {
    action = [scene] {
      if (is_study_file(*scene)) {
        std::fputs(study_check_report(load_study(*scene)).c_str(), stdout);
        return exit_done;
      }
      const SceneParams s = load_scene(*scene);
      std::fputs(check_report(*scene, s).c_str(), stdout);
      return exit_done;
    };
  });
}

}  // namespace pneumap::cli
