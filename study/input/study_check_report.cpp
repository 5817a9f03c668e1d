#include "study/input/study_check_report.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "engine/stability.hpp"
#include "study/input/check_report.hpp"
#include "study/input/yaml_input.hpp"
#include "study/output/text_table.hpp"

namespace pneumap {

bool is_study_file(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["study"];
  } catch (const YAML::Exception&) {
    return false;  // the scene reader says what is wrong with it
  }
}

std::string study_check_report(const Study& study) {
  std::vector<std::vector<std::string>> rows = {{"case", "particles", "loading", "collision time (s)", "critical dt (s)",
                                                 "dt (s)", "steps", "fluid dt (s)"}};
  for (const StudyCase& c : study.cases) {
    const SceneParams& s = c.scene;
    const StabilityFigures f = stability_figures(s);
    const std::string fluid = s.gas.enabled ? num(first_fluid_dt(s)) : std::string("-");
    rows.push_back({c.key.empty() ? "base" : c.key, fmt::format("{}", s.particles.count),
                    fmt::format("{:.3g}", loading_of_count(s, s.particles.count)),
                    num(std::min(f.pair.collision_time, f.wall.collision_time)), num_limit(f.critical_dt),
                    num(s.time.dt), fmt::format("{}", step_count(s)), fluid});
  }
  std::string out = fmt::format("study: {} ({}), {} cases, all valid\n", study.name, study.file, study.cases.size());
  out += text_table(rows, false);
  out += "fluid dt: at the inlet velocity where auto (later steps follow the gas); `pneumap check` on a case's "
         "scene gives every figure with its reason\n";
  return out;
}

}  // namespace pneumap
