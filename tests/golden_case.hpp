#pragma once
// One golden case (tests/golden/README.md): read from its YAML file, replayed
// on the engine, compared with its expected block, and that block rewritten.
//
// A case file is, in this order: comments, `steps`, `tolerance`, `scene` (an
// inline scene, spec of study/input/scene_file.hpp), and last the generated
// `expected:` block, one row per particle. Rewriting keeps every line above
// `expected:` as it is and replaces that line and everything after it.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "engine/initial.hpp"
#include "engine/simulation.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap::test::golden {

// The compared quantities, in row order: the state after the last step and
// the forces of that step. `group` names the kind of quantity whose largest
// |value| in the case scales the absolute floor (x and y share one, fx and fy
// another, so a force that is exactly zero in the case still has a floor).
struct Quantity {
  const char* name;
  const char* group;
};
inline constexpr std::array<Quantity, 8> quantities = {{{"x", "position"},
                                                        {"y", "position"},
                                                        {"vx", "velocity"},
                                                        {"vy", "velocity"},
                                                        {"omega", "omega"},
                                                        {"fx", "force"},
                                                        {"fy", "force"},
                                                        {"torque", "torque"}}};

struct Row {
  int id = 0;
  std::array<double, quantities.size()> value{};
};

// Passes when |got - expected| <= max(relative |expected|, floor * scale),
// scale being the largest |expected| of the quantity's group in the case.
struct Tolerance {
  double relative = 0;
  double floor = 0;
};

struct Case {
  std::string name;  // the file's stem
  long steps = 0;
  Tolerance tolerance;
  YAML::Node scene;
  std::optional<std::vector<Row>> expected;  // empty: the file has no expected block
};

struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline std::string stem(const std::filesystem::path& path) { return path.stem().string(); }

inline double number(const YAML::Node& map, const char* key, const std::string& where) {
  const YAML::Node n = map[key];
  double v = 0;
  if (!n || !n.IsScalar() || !YAML::convert<double>::decode(n, v))
    throw CaseError(fmt::format("{}: {} needs a number", where, key));
  return v;
}

inline std::vector<Row> read_rows(const YAML::Node& block, const std::string& name) {
  if (!block.IsSequence() || block.size() == 0)
    throw CaseError(name + ": the expected block is empty or not a list of particle rows");
  std::vector<Row> rows;
  std::set<int> ids;
  for (const YAML::Node& r : block) {
    if (!r.IsMap()) throw CaseError(name + ": an expected row is not a mapping");
    Row row;
    row.id = static_cast<int>(number(r, "id", name + ": expected row"));
    const std::string where = fmt::format("{}: expected row of particle {}", name, row.id);
    for (std::size_t q = 0; q < quantities.size(); ++q) row.value[q] = number(r, quantities[q].name, where);
    if (!ids.insert(row.id).second) throw CaseError(fmt::format("{}: particle {} is listed twice", name, row.id));
    rows.push_back(row);
  }
  return rows;
}

inline Case read_case(const std::filesystem::path& path) {
  Case c;
  c.name = stem(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw CaseError(fmt::format("{}: not valid YAML: {}", c.name, e.what()));
  }
  if (!root.IsMap()) throw CaseError(c.name + ": the file is not a mapping");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "steps" && key != "tolerance" && key != "scene" && key != "expected")
      throw CaseError(fmt::format("{}: unknown key {}", c.name, key));
  }
  const double steps = number(root, "steps", c.name);
  if (!(steps >= 1) || steps != std::floor(steps)) throw CaseError(c.name + ": steps must be a whole number >= 1");
  c.steps = static_cast<long>(steps);
  const YAML::Node tol = root["tolerance"];
  if (!tol || !tol.IsMap()) throw CaseError(c.name + ": needs a tolerance block {relative, floor}");
  c.tolerance.relative = number(tol, "relative", c.name + ": tolerance");
  c.tolerance.floor = number(tol, "floor", c.name + ": tolerance");
  c.scene = root["scene"];
  if (!c.scene || !c.scene.IsMap()) throw CaseError(c.name + ": needs a scene mapping");
  if (root["expected"]) c.expected = read_rows(root["expected"], c.name);
  return c;
}

// Runs the case's scene for its steps; rows sorted by id.
inline std::vector<Row> replay(const Case& c, const std::filesystem::path& path) {
  SceneParams scene;
  try {
    scene = scene_from_yaml(c.scene, path.string(), path.parent_path().string());
  } catch (const SceneInputError& e) {
    throw CaseError(fmt::format("{}: bad scene:\n{}", c.name, e.what()));
  }
  Simulation sim(scene, place_particles(scene));
  for (long k = 0; k < c.steps && !sim.watch().unstable; ++k) sim.step();
  if (sim.watch().unstable)
    throw CaseError(fmt::format("{}: the run went unstable at step {}: {}", c.name, sim.steps(), sim.watch().reason));

  const Particles& p = sim.particles();
  std::map<int, std::size_t> slot_of;
  for (std::size_t s = 0; s < p.size(); ++s) slot_of[p.id[s]] = s;
  std::vector<Row> rows;
  for (const ParticleView& v : sim.snapshot()) {
    const std::size_t s = slot_of.at(v.id);
    rows.push_back({v.id, {v.x, v.y, v.vx, v.vy, v.omega, p.fx[s], p.fy[s], p.torque[s]}});
  }
  return rows;
}

// One line per quantity out of tolerance or particle missing; empty = passed.
inline std::vector<std::string> compare(const Case& c, const std::vector<Row>& expected,
                                        const std::vector<Row>& got) {
  std::vector<std::string> problems;
  std::map<std::string, double> scale;
  for (const Row& r : expected)
    for (std::size_t q = 0; q < quantities.size(); ++q)
      scale[quantities[q].group] = std::max(scale[quantities[q].group], std::abs(r.value[q]));
  std::map<int, const Row*> got_by_id;
  for (const Row& r : got) got_by_id[r.id] = &r;
  if (got.size() != expected.size())
    problems.push_back(fmt::format("{}: expected {} particles, the scene has {}", c.name, expected.size(), got.size()));
  for (const Row& e : expected) {
    const auto it = got_by_id.find(e.id);
    if (it == got_by_id.end()) {
      problems.push_back(fmt::format("{}: particle {}: not in the scene", c.name, e.id));
      continue;
    }
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      const double want = e.value[q], have = it->second->value[q];
      const double allowed =
          std::max(c.tolerance.relative * std::abs(want), c.tolerance.floor * scale[quantities[q].group]);
      if (!(std::abs(have - want) <= allowed))
        problems.push_back(fmt::format("{}: particle {}: {}: expected {:.17g}, got {:.17g} (difference {:.3g}, allowed {:.3g})",
                                       c.name, e.id, quantities[q].name, want, have, std::abs(have - want), allowed));
    }
  }
  return problems;
}

// The file's text up to (not including) its `expected:` line, ending in a newline.
inline std::string text_above_expected(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw CaseError("cannot read " + path.string());
  std::string kept, line;
  while (std::getline(in, line) && line.rfind("expected:", 0) != 0) kept += line + '\n';
  return kept;
}

// Replaces the file's expected block with `rows`.
inline void write_expected(const std::filesystem::path& path, const std::vector<Row>& rows) {
  std::string text = text_above_expected(path);
  text += "expected:  # generated by PNEUMAP_GOLDEN_UPDATE=1 (tests/golden/README.md); do not edit by hand\n";
  for (const Row& r : rows) {
    text += fmt::format("  - {{id: {}", r.id);
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      if (!std::isfinite(r.value[q]))
        throw CaseError(fmt::format("{}: particle {}: {} is not finite", stem(path), r.id, quantities[q].name));
      text += fmt::format(", {}: {:.17g}", quantities[q].name, r.value[q]);
    }
    text += "}\n";
  }
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw CaseError("cannot write " + path.string());
}

}  // namespace pneumap::test::golden
