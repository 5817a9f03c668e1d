#include "study/input/study_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "classifiers/regime_names.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

const KeyList study_keys = {"study", "scene", "sweep", "sweep_mode", "seeds", "classify", "expect", "reference"};
// The keys of `classify`, and those of an `expect` row besides the swept
// paths (and `seed` when the study has seeds).
const KeyList classify_keys = {"from"};
const KeyList expect_row_keys = {"regime", "source"};
const KeyList reference_keys = {"metric", "value", "source"};

bool listed(const KeyList& keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// One `reference` row: {metric: NAME, value: NUMBER, source: TEXT}; why it
// is not one, or "" when it is.
std::string reference_problem(const YAML::Node& row, StudyReference& out) {
  if (!row.IsMap()) return "expected {metric: NAME, value: NUMBER, source: TEXT}";
  for (const auto& kv : row)
    if (!listed(reference_keys, kv.first.Scalar())) return unknown_key_message(kv.first.Scalar(), reference_keys);
  const YAML::Node metric = row["metric"], value = row["value"], source = row["source"];
  if (!metric || !metric.IsScalar() || metric.Scalar().empty()) return "a row needs metric: NAME (a metric of the runs)";
  out = StudyReference{};
  out.metric = metric.Scalar();
  out.source = source && source.IsScalar() ? source.Scalar() : "";
  const std::string word = value && value.IsScalar() ? value.Scalar() : "";
  if (metric.Scalar() == "regime" && word != "finest") return "the label (metric: regime) has value: finest only";
  if (word == "finest" || word == "indicator") {
    (word == "finest" ? out.finest : out.indicator) = true;
    return "";
  }
  double v = 0;
  if (!value || !value.IsScalar() || !YAML::convert<double>::decode(value, v) || !std::isfinite(v) || v == 0)
    return "a row needs value: a finite, non-zero number (errors are relative to it), finest or indicator";
  out.value = v;
  return "";
}


std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The reader collects every problem of the study file before it throws.
class StudyReader {
 public:
  explicit StudyReader(std::string path) : path_(std::move(path)) {}
  Study read();

 private:
  void error(const YAML::Node& n, const std::string& key, std::string message) {
    errors_.push_back({path_, line_of(n), key, std::move(message)});
  }
  void read_base_scene(const YAML::Node& scene);
  void read_sweep(const YAML::Node& sweep);
  void read_sweep_mode(const YAML::Node& mode);
  void read_seeds(const YAML::Node& seeds);
  int classify_line_ = 0;
  void read_classify(const YAML::Node& classify);
  void read_expect(const YAML::Node& expect);
  void read_references(const YAML::Node& reference);
  void expand();
  bool add_case(const std::vector<std::pair<std::size_t, std::size_t>>& assignment, std::uint64_t seed,
                std::set<std::string>& reported);
  bool base_has(const std::string& path, const YAML::Node& value) const;
  bool set_path(YAML::Node root, const std::string& path, const YAML::Node& value, const YAML::Node& where);

  std::string path_;
  std::vector<InputError> errors_;
  Study study_;
  YAML::Node base_;
  std::string base_file_, base_dir_;
  struct Axis {
    std::string path;
    std::vector<YAML::Node> values;
    YAML::Node node;
  };
  std::vector<Axis> axes_;
};

void StudyReader::read_base_scene(const YAML::Node& scene) {
  if (!scene) {
    errors_.push_back({path_, 0, "scene", "required: a base scene file or an inline mapping"});
    return;
  }
  const std::string dir = fs::path(path_).parent_path().string();
  if (scene.IsMap()) {
    base_ = YAML::Clone(scene);
    base_file_ = path_;  // inline: its lines are the study file's
    base_dir_ = dir;
    return;
  }
  if (!scene.IsScalar()) {
    error(scene, "scene", "expected a path to a scene file or a mapping");
    return;
  }
  const fs::path file = fs::path(dir) / scene.Scalar();
  std::error_code ec;
  if (!fs::exists(file, ec) || fs::is_directory(file, ec)) {
    error(scene, "scene", fmt::format("no such scene file: {}", file.string()));
    return;
  }
  base_file_ = file.string();
  base_dir_ = file.parent_path().string();
  base_ = parse_yaml(base_file_, read_text(base_file_));
}

void StudyReader::read_sweep(const YAML::Node& sweep) {
  if (!sweep) return;  // a study of one case
  if (!sweep.IsMap()) {
    error(sweep, "sweep", "expected a mapping of scene paths to lists of values");
    return;
  }
  for (const auto& kv : sweep) {
    const std::string path = kv.first.Scalar();
    const std::string key = "sweep." + path;
    if (path.empty() || path.front() == '.' || path.back() == '.' || path.find("..") != std::string::npos) {
      error(kv.first, key, "expected a dotted scene path such as gas.velocity");
      continue;
    }
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      error(kv.second, key, "expected a non-empty list of values");
      continue;
    }
    for (const Axis& a : axes_)
      if (a.path == path) error(kv.first, key, "swept twice");
    Axis axis{path, {}, kv.first};
    for (const auto& v : kv.second) axis.values.push_back(v);
    axes_.push_back(std::move(axis));
    study_.swept_paths.push_back(path);
  }
}

void StudyReader::read_seeds(const YAML::Node& seeds) {
  if (!seeds) return;
  if (!seeds.IsSequence() || seeds.size() == 0) {
    error(seeds, "seeds", "expected a non-empty list of whole numbers >= 0");
    return;
  }
  for (const auto& s : seeds) {
    std::uint64_t v = 0;
    const std::string t = s.IsScalar() ? s.Scalar() : "";
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      error(s, "seeds", fmt::format("expected a whole number >= 0, got {}", t.empty() ? "a non-scalar" : t));
      continue;
    }
    study_.seeds.push_back(v);
  }
  for (const Axis& a : axes_)
    if (a.path == "particles.seed") error(a.node, "sweep.particles.seed", "give seeds or sweep particles.seed, not both");
}

void StudyReader::read_sweep_mode(const YAML::Node& mode) {
  if (!mode) return;
  const std::string m = mode.IsScalar() ? mode.Scalar() : "";
  if (m == "grid") study_.sweep_mode = SweepMode::grid;
  else if (m == "one_at_a_time") study_.sweep_mode = SweepMode::one_at_a_time;
  else error(mode, "sweep_mode", fmt::format("expected grid or one_at_a_time, got {}", m.empty() ? "a non-scalar" : m));
}

void StudyReader::read_classify(const YAML::Node& classify) {
  if (!classify) return;
  if (!classify.IsMap()) {
    error(classify, "classify", "expected a mapping with from: SECONDS");
    return;
  }
  for (const auto& kv : classify) {
    const std::string k = kv.first.Scalar();
    if (!listed(classify_keys, k)) {
      error(kv.first, "classify." + k, unknown_key_message(k, classify_keys));
      continue;
    }
    double v = 0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, v) || !std::isfinite(v) || v < 0) {
      error(kv.second, "classify.from", "expected a time in seconds >= 0");
      continue;
    }
    study_.classify_from = v;
    classify_line_ = line_of(kv.second);
  }
}

void StudyReader::read_expect(const YAML::Node& expect) {
  if (!expect) return;
  if (!expect.IsSequence()) {
    error(expect, "expect", "expected a list of {path: value, ..., regime: NAME}");
    return;
  }
  for (const auto& row : expect) {
    if (!row.IsMap()) {
      error(row, "expect", "expected a mapping");
      continue;
    }
    ExpectedLabel label;
    label.line = line_of(row);
    for (const auto& kv : row) {
      const std::string k = kv.first.Scalar();
      if (k == "regime") {
        label.regime = kv.second.IsScalar() ? kv.second.Scalar() : "";
        if (!is_regime_name(label.regime))
          error(kv.second, "expect.regime", fmt::format("unknown regime '{}'", label.regime));
      } else if (k == "source") {
        if (kv.second.IsScalar()) label.source = kv.second.Scalar();
        else error(kv.second, "expect.source", "expected text naming where the label comes from");
      } else if (std::find(study_.swept_paths.begin(), study_.swept_paths.end(), k) == study_.swept_paths.end() &&
                 !(k == "seed" && !study_.seeds.empty())) {
        error(kv.first, "expect." + k, "not a swept path of this study");
      } else {
        label.where.emplace_back(k, value_text(kv.second));
      }
    }
    if (label.regime.empty()) error(row, "expect", "a row needs regime: NAME");
    study_.expect.push_back(std::move(label));
  }
}

void StudyReader::read_references(const YAML::Node& reference) {
  if (!reference) return;
  if (!reference.IsSequence()) {
    error(reference, "reference", "expected a list of {metric: NAME, value: NUMBER, source: TEXT}");
    return;
  }
  for (const auto& row : reference) {
    StudyReference r;
    std::string problem = reference_problem(row, r);
    if (problem.empty() && r.finest && study_.sweep_mode != SweepMode::one_at_a_time)
      problem = "value: finest is the base case of a study with sweep_mode: one_at_a_time (its base scene the finest "
                "settings); this study's cases are a grid";
    if (problem.empty()) study_.references.push_back(r);
    else error(row, "reference", problem);
  }
}

// Sets root[a][b]... = value, making mappings on the way. Returns false
// (and reports at `where`) when a step of the path is not a mapping.
bool StudyReader::set_path(YAML::Node root, const std::string& path, const YAML::Node& value,
                           const YAML::Node& where) {
  const std::vector<std::string> parts = split_path(path);
  // yaml-cpp: `a = b` between nodes copies b's content into a's node;
  // reset() moves the handle, which is what walking a path needs.
  YAML::Node node;
  node.reset(root);
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next = node[parts[k]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      error(where, "sweep." + path, fmt::format("{} is not a block of the scene", parts[k]));
      return false;
    }
    if (!next.IsDefined() || next.IsNull()) node[parts[k]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = node[parts[k]];
    node.reset(child);
  }
  node[parts.back()] = value;
  return true;
}

// Whether the base scene already gives `value` at `path` (a one_at_a_time
// axis value that is the base's own is the base case, not a case of its own).
bool StudyReader::base_has(const std::string& path, const YAML::Node& value) const {
  const std::optional<std::string> own = scalar_at(base_, path);
  return own && value.IsScalar() && *own == value_text(value);
}

// One case: the base scene with axis a set to its value v for each (a, v);
// false when a swept path cannot be set (reported once, no case after it).
bool StudyReader::add_case(const std::vector<std::pair<std::size_t, std::size_t>>& assignment, std::uint64_t seed,
                           std::set<std::string>& reported) {
  StudyCase c;
  c.seeded = !study_.seeds.empty();
  c.seed = seed;
  c.scene_yaml = YAML::Clone(base_);
  bool ok = true;
  for (const auto& [a, k] : assignment) {
    const YAML::Node& v = axes_[a].values[k];
    c.values.emplace_back(axes_[a].path, value_text(v));
    ok = set_path(c.scene_yaml, axes_[a].path, v, axes_[a].node) && ok;
  }
  if (c.seeded) {
    YAML::Node s(seed);
    ok = set_path(c.scene_yaml, "particles.seed", s, YAML::Node()) && ok;
  }
  c.key = case_key(c.values, c.seeded, c.seed);
  if (!ok) return false;
  try {
    c.scene = scene_from_yaml(c.scene_yaml, base_file_, base_dir_);
  } catch (const SceneInputError& e) {
    for (InputError err : e.errors) {
      // A problem of a swept value is the study file's, at the value.
      for (const auto& [a, k] : assignment) {
        const std::string& p = axes_[a].path;
        if (err.key == p || err.key.rfind(p + ".", 0) == 0) {
          err.file = path_;
          err.line = line_of(axes_[a].values[k]);
          err.key = "sweep." + p;
          err.message += fmt::format(" (case {})", c.key);
        }
      }
      if (reported.insert(err.format()).second) errors_.push_back(err);
    }
  }
  // A window after the end holds no frame to classify.
  if (study_.classify_from && errors_.empty() && *study_.classify_from >= c.scene.time.duration) {
    const InputError err{path_, classify_line_, "classify.from",
                         fmt::format("{:g} s is not before the end of the run (time.duration {:g} s): no frame "
                                     "would be classified",
                                     *study_.classify_from, c.scene.time.duration)};
    if (reported.insert(err.format()).second) errors_.push_back(err);
  }
  study_.cases.push_back(std::move(c));
  return true;
}

void StudyReader::expand() {
  // Each case as its (axis, value) assignments.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> assignments;
  if (study_.sweep_mode == SweepMode::one_at_a_time) {
    assignments.push_back({});  // the base: the finest settings of a convergence study
    for (std::size_t a = 0; a < axes_.size(); ++a)
      for (std::size_t k = 0; k < axes_[a].values.size(); ++k)
        if (!base_has(axes_[a].path, axes_[a].values[k])) assignments.push_back({{a, k}});
  } else {
    std::vector<std::size_t> index(axes_.size(), 0);
    for (bool more = true; more;) {
      std::vector<std::pair<std::size_t, std::size_t>> combination;
      for (std::size_t a = 0; a < axes_.size(); ++a) combination.emplace_back(a, index[a]);
      assignments.push_back(std::move(combination));
      // The next combination, the last axis fastest.
      more = false;
      for (std::size_t a = axes_.size(); a-- > 0;) {
        if (++index[a] < axes_[a].values.size()) {
          more = true;
          break;
        }
        index[a] = 0;
      }
    }
  }
  const std::vector<std::uint64_t> seeds = study_.seeds.empty() ? std::vector<std::uint64_t>{0} : study_.seeds;
  std::set<std::string> reported;
  for (const auto& assignment : assignments)
    for (const std::uint64_t seed : seeds)
      if (!add_case(assignment, seed, reported)) return;
}

Study StudyReader::read() {
  std::error_code ec;
  if (!fs::exists(path_, ec) || fs::is_directory(path_, ec))
    throw SceneInputError({InputError{path_, 0, "", "no such study file"}});
  study_.file = path_;
  study_.spec = read_text(path_);
  const YAML::Node root = parse_yaml(path_, study_.spec);
  if (!root.IsMap()) throw SceneInputError({InputError{path_, line_of(root), "", "expected a mapping"}});
  for (const auto& kv : root)
    if (!listed(study_keys, kv.first.Scalar()))
      error(kv.first, kv.first.Scalar(), unknown_key_message(kv.first.Scalar(), study_keys));
  if (!root["study"] || !root["study"].IsScalar() || root["study"].Scalar().empty())
    errors_.push_back({path_, root["study"] ? line_of(root["study"]) : 0, "study", "required: the study's name"});
  else
    study_.name = root["study"].Scalar();
  read_base_scene(root["scene"]);
  read_sweep(root["sweep"]);
  read_sweep_mode(root["sweep_mode"]);
  read_seeds(root["seeds"]);
  read_classify(root["classify"]);
  read_expect(root["expect"]);
  read_references(root["reference"]);
  if (errors_.empty()) expand();
  if (!errors_.empty()) throw SceneInputError(errors_);
  return study_;
}

}  // namespace

std::string value_text(const YAML::Node& value) {
  if (value.IsScalar()) {
    const std::string& t = value.Scalar();
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (!t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v))
      return fmt::format("{}", v);
    return t;
  }
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

std::optional<std::string> scalar_at(const YAML::Node& root, const std::string& path) {
  YAML::Node node;
  node.reset(root);
  for (const std::string& part : split_path(path)) {
    if (!node.IsMap()) return std::nullopt;
    YAML::Node child = node[part];
    if (!child.IsDefined()) return std::nullopt;
    node.reset(child);
  }
  if (!node.IsScalar()) return std::nullopt;
  return value_text(node);
}

std::string case_key(const std::vector<std::pair<std::string, std::string>>& values, bool seeded,
                     std::uint64_t seed) {
  std::vector<std::string> parts;
  for (const auto& [path, text] : values) parts.push_back(fmt::format("{}={}", path, text));
  if (seeded) parts.push_back(fmt::format("seed={}", seed));
  return fmt::format("{}", fmt::join(parts, ";"));
}

Study load_study(const std::string& path) { return StudyReader(path).read(); }

std::vector<StudyReference> study_references(const std::string& spec) {
  std::vector<StudyReference> out;
  YAML::Node root;
  try {
    root = YAML::Load(spec);
  } catch (const YAML::Exception&) {
    return out;
  }
  if (!root.IsMap() || !root["reference"] || !root["reference"].IsSequence()) return out;
  for (const auto& row : root["reference"]) {
    StudyReference r;
    if (reference_problem(row, r).empty()) out.push_back(r);
  }
  return out;
}

std::vector<std::string> study_swept_paths(const std::string& spec) {
  std::vector<std::string> out;
  try {
    const YAML::Node root = YAML::Load(spec);
    if (root.IsMap() && root["sweep"] && root["sweep"].IsMap())
      for (const auto& kv : root["sweep"]) out.push_back(kv.first.Scalar());
  } catch (const YAML::Exception&) {
  }
  return out;
}

SweepMode study_sweep_mode(const std::string& spec) {
  try {
    const YAML::Node root = YAML::Load(spec);
    if (root.IsMap() && root["sweep_mode"] && root["sweep_mode"].IsScalar() &&
        root["sweep_mode"].Scalar() == "one_at_a_time")
      return SweepMode::one_at_a_time;
  } catch (const YAML::Exception&) {
  }
  return SweepMode::grid;
}

std::optional<double> study_classify_from(const std::string& spec) {
  try {
    const YAML::Node root = YAML::Load(spec);
    if (root.IsMap() && root["classify"] && root["classify"].IsMap() && root["classify"]["from"])
      return root["classify"]["from"].as<double>();
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::vector<std::string> study_file_keys() {
  std::vector<std::string> keys;
  for (std::string_view k : study_keys) {
    const KeyList* sub = k == "classify"    ? &classify_keys
                         : k == "expect"    ? &expect_row_keys
                         : k == "reference" ? &reference_keys
                                            : nullptr;
    if (!sub) {
      keys.emplace_back(k);
      continue;
    }
    for (std::string_view s : *sub) keys.push_back(fmt::format("{}.{}", k, s));
  }
  return keys;
}

}  // namespace pneumap
