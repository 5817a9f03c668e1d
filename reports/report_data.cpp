#include "reports/report_data.hpp"

#include <cctype>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace pneumap {

PipeView pipe_of_scene(const std::string& scene_text) {
  PipeView p;
  try {
    const YAML::Node root = YAML::Load(scene_text);
    if (const YAML::Node pipe = root["pipe"]) {
      if (pipe["orientation"]) p.horizontal = pipe["orientation"].as<std::string>() != "vertical";
      if (pipe["length"]) p.length = pipe["length"].as<double>();
      if (pipe["diameter"]) p.diameter = pipe["diameter"].as<double>();
    }
    if (const YAML::Node particles = root["particles"])
      if (particles["diameter"]) p.particle_diameter = particles["diameter"].as<double>();
  } catch (const YAML::Exception&) {
    // A scene the runner stored is valid; anything else keeps the defaults.
  }
  return p;
}

const std::vector<RegimeStyle>& regime_styles() {
  static const std::vector<RegimeStyle> styles = {
      {"dispersed", 7, 6, "#1f77b4"},   {"plug", 5, 4, "#d62728"},       {"homogeneous", 7, 6, "#17becf"},
      {"stratified", 9, 8, "#2ca02c"},  {"dunes", 11, 10, "#ff7f0e"},    {"slug", 13, 12, "#8c564b"},
      {"unclassified", 2, 2, "#7f7f7f"}, {"unstable", 3, 3, "#9467bd"}, {"still to run", 14, 14, "#aaaaaa"},
      {"no result", 1, 1, "#bbbbbb"},
  };
  return styles;
}

const RegimeStyle& style_of_regime(const std::string& regime) {
  const std::string name = regime.empty() ? "no result" : regime;
  for (const RegimeStyle& s : regime_styles())
    if (name == s.name) return s;
  return regime_styles().back();
}

bool still_to_run(const StudyRun& r) { return r.status == "pending" || r.status == "running" || r.status == "stopped"; }

const RegimeStyle& style_of(const StudyRun& r) {
  if (!r.regime.empty()) return style_of_regime(r.regime);
  if (still_to_run(r)) return style_of_regime("still to run");
  return style_of_regime(r.status == "unstable" ? "unstable" : "");
}

std::string file_stem(const std::string& case_key) {
  std::string f = case_key.empty() ? "base" : case_key;
  for (char& c : f)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return f;
}

std::string number(double v) { return fmt::format("{}", v); }

std::string shown(double v) { return fmt::format("{:.3g}", v); }

}  // namespace pneumap
