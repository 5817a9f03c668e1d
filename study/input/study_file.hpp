#pragma once
// Study files (docs/study.md): a base scene, the swept scene paths and
// their values, seeds, the classification window and expected labels ->
// the study's cases, each a validated scene.
//
// Sample study:
//   study: paper-horizontal
//   scene: scenes/horizontal.yaml      # or an inline mapping
//   sweep:
//     gas.velocity: [10, 30]
//     particles.loading: [0.08, 0.16]
//   seeds: [1, 2]
//   classify: {from: 1.0}
//   expect:
//     - {gas.velocity: 10, particles.loading: 0.08, regime: stratified}
//
// The cases are the Cartesian product of the sweep (the axes in the order
// the file gives them, the last varying fastest), repeated for each seed;
// or, with sweep_mode: one_at_a_time (a convergence study), the base scene
// and then each axis's values on their own, the others left at the base.
// Every case is validated as a scene before any case runs: errors name the
// study file, the line and the key (a swept path that is not a scene key,
// a value of the wrong type, a base scene that does not exist), or the
// base scene's own file and line for its own mistakes.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/params.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {

struct StudyCase {
  // Stable text key of the swept values, e.g.
  // "gas.velocity=10;particles.loading=0.08;seed=1".
  std::string key;
  std::vector<std::pair<std::string, std::string>> values;  // path -> value text, sweep order
  bool seeded = false;
  std::uint64_t seed = 0;
  YAML::Node scene_yaml;  // the resolved scene, base plus overrides
  SceneParams scene;      // validated
};

struct ExpectedLabel {
  std::vector<std::pair<std::string, std::string>> where;  // path -> value text
  std::string regime;
  std::string source = "study file";  // the row's source: text, when it has one
  int line = 0;
};

// An error's reference (a convergence study): the value a run's metric
// should have, and where the value comes from. The report draws each run's
// |metric / value - 1| against its wall seconds.
struct StudyReference {
  std::string metric;  // a metric of the runs, e.g. restitution, or `regime` (the label)
  double value = 0;
  // value: finest: the reference is the base case's run (the finest
  // settings of a one_at_a_time study), averaged over its seeds.
  bool finest = false;
  // value: indicator: no reference; the metric is itself an error
  // indicator (pressure_noise_ratio, max_overlap_ratio), drawn as it is.
  bool indicator = false;
  std::string source;  // e.g. "exp(-pi z / sqrt(1 - z^2)), z = 0.35"
};

enum class SweepMode { grid, one_at_a_time };

struct Study {
  std::string name;
  std::string file;
  std::string spec;  // the study file's text, as stored with the study
  std::vector<std::string> swept_paths;
  SweepMode sweep_mode = SweepMode::grid;
  std::vector<std::uint64_t> seeds;
  // Classify each case's frames from this time (s); none: from the case's
  // gas.start (or 0 without gas).
  std::optional<double> classify_from;
  std::vector<ExpectedLabel> expect;
  std::vector<StudyReference> references;
  std::vector<StudyCase> cases;
};

// The `reference` rows of a stored study file's text (the report reads the
// spec the database keeps); rows that load_study would refuse are left out.
std::vector<StudyReference> study_references(const std::string& spec);

// The swept paths of a stored study file's text, in its order.
std::vector<std::string> study_swept_paths(const std::string& spec);

// The sweep_mode of a stored study file's text (grid when absent or unreadable).
SweepMode study_sweep_mode(const std::string& spec);

// The classify.from of a stored study file's text (nullopt when absent,
// not a number, or the text unreadable).
std::optional<double> study_classify_from(const std::string& spec);

// Reads, expands and validates a study file. Throws SceneInputError.
Study load_study(const std::string& path);

// Every fixed key of a study file, dotted: the root keys, `classify.from`,
// and `expect.regime`, `expect.source` (the keys of an expect row besides
// the swept paths it names). tests/docs_keys_test.cpp holds docs/study.md
// to this list.
std::vector<std::string> study_file_keys();

// The canonical text of a swept value in case keys: numbers in their
// shortest round-trip form (10, 0.08, 1e-05), anything else as written.
std::string value_text(const YAML::Node& value);

// The value at a dotted path of a scene (`time.fluid_cfl`) as value_text
// writes it; nullopt when the path is absent or not a scalar.
std::optional<std::string> scalar_at(const YAML::Node& root, const std::string& path);

// The case key of these values (and seed, when the study has seeds).
std::string case_key(const std::vector<std::pair<std::string, std::string>>& values, bool seeded,
                     std::uint64_t seed);

}  // namespace pneumap
