#include "study/input/scene_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/initial.hpp"
#include "engine/names.hpp"
#include "engine/stability.hpp"
#include "study/output/frames_file.hpp"

namespace pneumap {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Errors

std::string InputError::format() const {
  std::string where = file;  // "FILE:LINE", or "line N" with no file
  if (line > 0) where += where.empty() ? fmt::format("line {}", line) : fmt::format(":{}", line);
  std::string out;
  for (const std::string* part : {&std::as_const(where), &key, &message}) {
    if (part->empty()) continue;
    if (!out.empty()) out += ": ";
    out += *part;
  }
  return out;
}

SceneInputError::SceneInputError(std::vector<InputError> errs) : errors(std::move(errs)) {
  for (const InputError& e : errors) {
    if (!text_.empty()) text_ += '\n';
    text_ += e.format();
  }
}

const char* SceneInputError::what() const noexcept { return text_.c_str(); }

namespace {

// Numbers in messages and reports: 4 significant digits, and scientific
// notation below 1e-3 so that time steps read as 1.205e-04, not 0.0001205.
std::string num(double x) {
  if (x == 0 || std::abs(x) >= 1e-3) return fmt::format("{:.4g}", x);
  std::string t = fmt::format("{:.3e}", x);
  const std::size_t e = t.find('e');
  std::string mantissa = t.substr(0, e);
  while (mantissa.back() == '0') mantissa.pop_back();
  if (mantissa.back() == '.') mantissa.pop_back();
  return mantissa + t.substr(e);
}

// Whether x is a whole number to a relative tolerance (cell counts, sub-steps).
bool is_whole(double x, double rel_tol = 1e-9) {
  return x >= 0.5 && std::abs(x - std::round(x)) <= rel_tol * x;
}

int line_of(const YAML::Node& n) {
  try {
    const YAML::Mark m = n.Mark();
    return m.line >= 0 ? m.line + 1 : 0;
  } catch (const YAML::Exception&) {
    return 0;  // an invalid (zombie) node has no place in the file
  }
}

int line_of(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 0; }

// What a node holds, for "expected X, got Y" messages.
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return fmt::format("'{}'", n.Scalar());
    default: return "nothing";
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

using KeyList = std::vector<std::string_view>;

// "unknown key", with the likely intended key when there is one: the point
// of refusing unknown keys is catching typos, so name the fix.
std::string unknown_key_message(std::string_view name, const KeyList& allowed) {
  for (std::string_view k : allowed)
    if (edit_distance(name, k) <= 2) return fmt::format("unknown key (did you mean '{}'?)", k);
  return fmt::format("unknown key (expected one of: {})", fmt::join(allowed, ", "));
}

// ---------------------------------------------------------------------------
// The scene reader

// One mapping of the scene (the root, `pipe`, `particles`, ...) with its
// entries by key, already checked against the keys it may hold.
struct Section {
  std::string path;   // dotted prefix; "" for the root
  YAML::Node at;      // where errors about the block as a whole point: its key, or its parent's when absent
  bool present = false;
  std::map<std::string, YAML::Node, std::less<>> entries;
  std::map<std::string, YAML::Node, std::less<>> keys;  // the key nodes: a block's mark is its first entry's line

  std::string key(std::string_view name) const {
    return path.empty() ? std::string(name) : fmt::format("{}.{}", path, name);
  }
  const YAML::Node* find(std::string_view name) const {
    const auto it = entries.find(name);
    return it == entries.end() ? nullptr : &it->second;
  }
  const YAML::Node& key_node(std::string_view name) const {
    const auto it = keys.find(name);
    return it == keys.end() ? at : it->second;
  }
  // The node of a key when given, else the block: a default that fails a
  // cross-check is reported where the user would add the key.
  const YAML::Node& node_or_block(std::string_view name) const {
    const YAML::Node* n = find(name);
    return n ? *n : at;
  }
};

// Admissible values of a number.
enum class Range { any, positive, non_negative, unit_interval, at_least_one, poisson };

std::optional<std::string> range_problem(double v, Range r) {
  switch (r) {
    case Range::any: return std::nullopt;
    case Range::positive: if (v > 0) return std::nullopt; return "must be > 0";
    case Range::non_negative: if (v >= 0) return std::nullopt; return "must be >= 0";
    case Range::unit_interval: if (v > 0 && v <= 1) return std::nullopt; return "must be in (0, 1]";
    case Range::at_least_one: if (v >= 1) return std::nullopt; return "must be >= 1";
    case Range::poisson: if (v > -1 && v < 0.5) return std::nullopt; return "must be in (-1, 0.5)";
  }
  return std::nullopt;
}

template <class E>
using Choices = std::vector<std::pair<std::string_view, E>>;


const KeyList root_keys = {"name", "pipe", "gravity", "particles", "contact", "wall", "gas", "time", "output"};
const KeyList pipe_keys = {"orientation", "length", "diameter", "thickness", "ends"};
const KeyList particle_keys = {"count", "loading", "diameter", "density", "init",
                               "spacing", "seed", "list", "file"};
const KeyList contact_keys = {"model", "stiffness", "tangential_stiffness", "youngs_modulus", "poisson_ratio",
                              "damping", "damping_is", "friction", "cohesion", "rolling_friction",
                              "reference_speed"};
// The keys only one normal law reads (the others refuse them).
const KeyList linear_only_keys = {"stiffness", "tangential_stiffness"};
const KeyList hertz_only_keys = {"youngs_modulus", "poisson_ratio", "reference_speed"};
const KeyList gas_keys = {"density", "viscosity", "velocity", "start", "cell", "drag", "porosity",
                          "pressure_gradient_force", "tolerance", "max_iterations"};
const KeyList time_keys = {"duration", "dt", "fluid_dt", "integrator", "contact_onset"};
const KeyList output_keys = {"every", "frames", "gas", "vtk"};

// The blocks of the root and the keys each may hold, for scene_file_keys():
// the tables above, so a key added to one is listed without more work.
const std::vector<std::pair<std::string_view, const KeyList*>> block_keys = {
    {"pipe", &pipe_keys}, {"particles", &particle_keys}, {"contact", &contact_keys}, {"wall", &contact_keys},
    {"gas", &gas_keys},   {"time", &time_keys},          {"output", &output_keys}};

template <class Table>
std::string choice_list(const Table& choices) {
  std::vector<std::string_view> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return fmt::format("{}", fmt::join(names, "|"));
}

class SceneReader {
 public:
  SceneReader(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  SceneParams read(const YAML::Node& root);

 private:
  // Recording errors.
  void error(const YAML::Node& at, std::string key, std::string message) {
    errors_.push_back({file_, line_of(at), std::move(key), std::move(message)});
  }
  // No error so far on these keys or anything under them: later checks that
  // depend on them would only repeat the problem in other words.
  bool clean(std::initializer_list<std::string_view> prefixes) const;

  // Blocks.
  Section section(const YAML::Node* node, std::string path, const YAML::Node& fallback, const KeyList& keys);
  Section child(const Section& parent, std::string_view name, const KeyList& keys) {
    return section(parent.find(name), parent.key(name), parent.key_node(name), keys);
  }

  // Values: each leaves `out` unchanged when the key is absent or wrong (the
  // error is recorded then) and returns whether it read a value.
  std::optional<double> to_number(const YAML::Node& n, const std::string& key, Range range);
  bool read(const Section& sec, std::string_view name, double& out, Range range);
  bool read(const Section& sec, std::string_view name, bool& out);
  bool read_count(const Section& sec, std::string_view name, int& out);
  bool read_seed(const Section& sec, std::string_view name, std::uint64_t& out);
  bool read_text(const Section& sec, std::string_view name, std::string& out);
  template <class Table, class E>
  bool read_choice(const Section& sec, std::string_view name, const Table& choices, E& out);
  // `auto` or a number: nullopt for auto, absent or wrong.
  std::optional<double> read_auto(const Section& sec, std::string_view name, Range range);

  // The parts of a scene, in the order their values depend on each other.
  void read_pipe(const Section& pipe, SceneParams& s);
  void read_particles(const Section& particles, SceneParams& s);
  void read_contact_laws(const Section& contact, const Section& wall, SceneParams& s);
  void resolve_reference_speed(SceneParams& s);
  void read_gravity(const Section& root, SceneParams& s);
  void read_gas(const Section& gas, SceneParams& s);
  std::optional<double> read_time(const Section& time, SceneParams& s);
  void read_output(const Section& output, SceneParams& s);

  void check_sizes(const Section& particles, const Section& gas, const SceneParams& s);
  void read_initial_rows(const Section& particles, SceneParams& s);
  void read_list(const YAML::Node& list, SceneParams& s);
  void read_frames_file(const Section& particles, const YAML::Node& file, SceneParams& s);
  void resolve_count(const Section& particles, SceneParams& s);
  void check_initial_placement(const Section& particles, SceneParams& s);
  void resolve_dt(const Section& time, std::optional<double> dt, SceneParams& s);

  std::string file_;
  std::string base_dir_;
  std::vector<InputError> errors_;
  // Where each particle of a list or file came from, for placement
  // messages: a list row by its position (1-based), a file row by its id.
  struct RowSource {
    int line;
    std::string name;
  };
  std::vector<RowSource> particle_rows_;
  std::string particle_file_;  // init: file, the resolved path
  // contact.reference_speed and the wall's as given (nullopt: auto).
  std::optional<double> reference_speed_given_[2];
};

bool SceneReader::clean(std::initializer_list<std::string_view> prefixes) const {
  for (const InputError& e : errors_)
    for (std::string_view p : prefixes)
      if (e.key == p || (e.key.size() > p.size() && e.key.starts_with(p) && e.key[p.size()] == '.')) return false;
  return true;
}

Section SceneReader::section(const YAML::Node* node, std::string path, const YAML::Node& fallback,
                             const KeyList& keys) {
  Section sec;
  sec.path = std::move(path);
  sec.at = fallback;
  if (!node) return sec;  // an absent block: every key takes its default
  sec.present = true;
  if (node->IsNull()) return sec;  // `wall:` with nothing under it: the same
  if (!node->IsMap()) {
    error(*node, sec.path, fmt::format("expected a mapping of keys, got {}", describe(*node)));
    return sec;
  }
  for (const auto& kv : *node) {
    if (!kv.first.IsScalar()) {
      error(kv.first, sec.path, "keys must be plain names");
      continue;
    }
    const std::string name = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      error(kv.first, sec.key(name), unknown_key_message(name, keys));
      continue;
    }
    // yaml-cpp keeps both copies of a repeated key and lookups see the first:
    // which one the user meant is unknowable, so refuse.
    if (!sec.entries.emplace(name, kv.second).second) {
      error(kv.first, sec.key(name), "duplicate key");
      continue;
    }
    sec.keys.emplace(name, kv.first);
  }
  return sec;
}

std::optional<double> SceneReader::to_number(const YAML::Node& n, const std::string& key, Range range) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    error(n, key, fmt::format("expected a number, got {}", describe(n)));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(n, key, fmt::format("expected a finite number, got {}", describe(n)));
    return std::nullopt;
  }
  if (const auto problem = range_problem(v, range)) {
    error(n, key, fmt::format("{}, got {}", *problem, n.Scalar()));
    return std::nullopt;
  }
  return v;
}

bool SceneReader::read(const Section& sec, std::string_view name, double& out, Range range) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  const auto v = to_number(*n, sec.key(name), range);
  if (v) out = *v;
  return v.has_value();
}

bool SceneReader::read(const Section& sec, std::string_view name, bool& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  bool v = false;
  if (!n->IsScalar() || !YAML::convert<bool>::decode(*n, v)) {
    error(*n, sec.key(name), fmt::format("expected true or false, got {}", describe(*n)));
    return false;
  }
  out = v;
  return true;
}

bool SceneReader::read_count(const Section& sec, std::string_view name, int& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  // Read as a number first so that 1e3 is accepted; then it must be whole.
  const auto v = to_number(*n, sec.key(name), Range::at_least_one);
  if (!v) return false;
  if (*v != std::floor(*v) || *v > std::numeric_limits<int>::max()) {
    error(*n, sec.key(name), fmt::format("expected a whole number, got {}", describe(*n)));
    return false;
  }
  out = static_cast<int>(*v);
  return true;
}

bool SceneReader::read_seed(const Section& sec, std::string_view name, std::uint64_t& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  std::uint64_t v = 0;
  if (!n->IsScalar() || !YAML::convert<std::uint64_t>::decode(*n, v)) {
    error(*n, sec.key(name), fmt::format("expected a whole number >= 0, got {}", describe(*n)));
    return false;
  }
  out = v;
  return true;
}

bool SceneReader::read_text(const Section& sec, std::string_view name, std::string& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  if (!n->IsScalar()) {
    error(*n, sec.key(name), fmt::format("expected text, got {}", describe(*n)));
    return false;
  }
  out = n->Scalar();
  return true;
}

template <class Table, class E>
bool SceneReader::read_choice(const Section& sec, std::string_view name, const Table& choices, E& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  if (n->IsScalar())
    for (const auto& [text, value] : choices)
      if (n->Scalar() == text) {
        out = value;
        return true;
      }
  error(*n, sec.key(name), fmt::format("expected one of {}, got {}", choice_list(choices), describe(*n)));
  return false;
}

std::optional<double> SceneReader::read_auto(const Section& sec, std::string_view name, Range range) {
  const YAML::Node* n = sec.find(name);
  if (!n || (n->IsScalar() && n->Scalar() == "auto")) return std::nullopt;
  double v = 0;
  if (!n->IsScalar() || !YAML::convert<double>::decode(*n, v)) {
    error(*n, sec.key(name), fmt::format("expected auto or a number, got {}", describe(*n)));
    return std::nullopt;
  }
  return to_number(*n, sec.key(name), range);
}

// --- the parts ---------------------------------------------------------------

void SceneReader::read_pipe(const Section& pipe, SceneParams& s) {
  read_choice(pipe, "orientation", orientation_names, s.pipe.orientation);
  read(pipe, "length", s.pipe.length, Range::positive);
  read(pipe, "diameter", s.pipe.diameter, Range::positive);
  read_choice(pipe, "ends", ends_names, s.pipe.ends);
}

void SceneReader::read_particles(const Section& particles, SceneParams& s) {
  ParticleParams& p = s.particles;
  read(particles, "diameter", p.diameter, Range::positive);
  read(particles, "density", p.density, Range::positive);
  read_choice(particles, "init", init_names, p.init);
  read(particles, "spacing", p.spacing, Range::at_least_one);
  read_seed(particles, "seed", p.seed);
}

void SceneReader::read_contact_laws(const Section& contact, const Section& wall, SceneParams& s) {
  // One law from its block over the defaults already in `law`; returns
  // the tangential stiffness and reference speed when numbers are given
  // (nullopt: auto).
  struct Autos {
    std::optional<double> tangential_stiffness, reference_speed;
  };
  const auto read_law = [this](const Section& sec, ContactLaw& law) {
    read_choice(sec, "model", normal_model_names, law.model);
    read(sec, "stiffness", law.stiffness, Range::positive);
    read(sec, "youngs_modulus", law.youngs_modulus, Range::positive);
    read(sec, "poisson_ratio", law.poisson_ratio, Range::poisson);
    read(sec, "damping", law.damping, Range::non_negative);
    read_choice(sec, "damping_is", damping_is_names, law.damping_is);
    read(sec, "friction", law.friction, Range::non_negative);
    read(sec, "cohesion", law.cohesion, Range::non_negative);
    read(sec, "rolling_friction", law.rolling_friction, Range::non_negative);
    return Autos{read_auto(sec, "tangential_stiffness", Range::non_negative),
                 read_auto(sec, "reference_speed", Range::positive)};
  };
  const Autos contact_autos = read_law(contact, s.contact);
  s.contact.tangential_stiffness = contact_autos.tangential_stiffness.value_or(s.contact.stiffness);

  // The wall starts as a copy of the particle law. Its tangential spring
  // follows what contact *wrote*: a number is inherited as is, auto means
  // "equal to the normal spring", which for the wall is the wall's stiffness.
  s.wall = s.contact;
  const Autos wall_autos = read_law(wall, s.wall);
  if (wall_autos.tangential_stiffness)
    s.wall.tangential_stiffness = *wall_autos.tangential_stiffness;
  else if (!contact_autos.tangential_stiffness || wall.find("tangential_stiffness"))
    s.wall.tangential_stiffness = s.wall.stiffness;
  reference_speed_given_[0] = contact_autos.reference_speed;
  reference_speed_given_[1] = wall_autos.reference_speed ? wall_autos.reference_speed : contact_autos.reference_speed;

  // A key the block's law does not read would be silently ignored. The
  // particle's material (contact's youngs_modulus, poisson_ratio) also
  // enters a Hertz wall contact.
  const auto refuse_unused = [&](const Section& sec, const ContactLaw& law, bool material_used_elsewhere) {
    const bool hertz = law.model == NormalModel::hertz;
    for (std::string_view key : hertz ? linear_only_keys : hertz_only_keys) {
      if (!sec.find(key) || (!hertz && material_used_elsewhere)) continue;
      error(sec.key_node(key), sec.key(key),
            hertz ? fmt::format("{} is a linear law's; a hertz law's stiffness comes from youngs_modulus and "
                                "poisson_ratio", key)
                  : fmt::format("{} is a hertz law's; this law is model: linear (set {}.model: hertz)", key,
                                sec.path));
    }
  };
  refuse_unused(contact, s.contact, s.wall.model == NormalModel::hertz);
  refuse_unused(wall, s.wall, false);

  // A restitution is a ratio of speeds in (0, 1].
  for (const auto* pair : {&contact, &wall}) {
    const ContactLaw& law = pair == &contact ? s.contact : s.wall;
    if (law.damping_is != DampingIs::restitution || !clean({pair->key("damping"), pair->key("damping_is")})) continue;
    if (!(law.damping > 0 && law.damping <= 1))
      error(pair->node_or_block(pair->find("damping") ? "damping" : "damping_is"), pair->key("damping"),
            fmt::format("damping_is: restitution needs damping in (0, 1], got {}", num(law.damping)));
  }
}

// auto: the fastest impact the scene is likely to see: the gas velocity,
// a free fall along the pipe, the fastest particle at the start; 1 m/s when
// nothing moves.
void SceneReader::resolve_reference_speed(SceneParams& s) {
  double fastest = std::sqrt(2.0 * std::hypot(s.gravity[0], s.gravity[1]) * s.pipe.length);
  if (s.gas.enabled) fastest = std::max(fastest, s.gas.velocity);
  for (const ParticleInit& p : s.particles.list) fastest = std::max(fastest, std::hypot(p.vx, p.vy));
  if (!(fastest > 0)) fastest = 1.0;
  s.contact.reference_speed = reference_speed_given_[0].value_or(fastest);
  s.wall.reference_speed = reference_speed_given_[1].value_or(fastest);
}

void SceneReader::read_gravity(const Section& root, SceneParams& s) {
  double g = 9.81;
  const YAML::Node* n = root.find("gravity");
  if (n && n->IsSequence()) {
    if (n->size() != 2) {
      error(*n, "gravity", fmt::format("expected a vector [gx, gy], got {} numbers", n->size()));
      return;
    }
    const auto gx = to_number((*n)[0], "gravity", Range::any);
    const auto gy = to_number((*n)[1], "gravity", Range::any);
    if (gx && gy) {
      s.gravity[0] = *gx;
      s.gravity[1] = *gy;
    }
    return;
  }
  if (n && !n->IsScalar()) {
    error(*n, "gravity", fmt::format("expected a number or a vector [gx, gy], got {}", describe(*n)));
    return;
  }
  if (n) {
    const auto magnitude = to_number(*n, "gravity", Range::non_negative);
    if (!magnitude) return;
    g = *magnitude;
  }
  // A magnitude points against the pipe's "up": -x in a vertical pipe, -y across a horizontal one.
  s.gravity[0] = s.pipe.orientation == Orientation::vertical ? -g : 0.0;
  s.gravity[1] = s.pipe.orientation == Orientation::vertical ? 0.0 : -g;
}

void SceneReader::read_gas(const Section& gas, SceneParams& s) {
  GasParams& g = s.gas;
  g.enabled = gas.present;
  read(gas, "density", g.density, Range::positive);
  read(gas, "viscosity", g.viscosity, Range::positive);
  // The inlet blows into the pipe at x = 0; a negative inlet speed would
  // make the outlet an inlet, which the boundary conditions do not model.
  read(gas, "velocity", g.velocity, Range::non_negative);
  read(gas, "start", g.start, Range::non_negative);
  read(gas, "cell", g.cell, Range::positive);
  read_choice(gas, "drag", drag_law_names, g.drag);
  read_choice(gas, "porosity", porosity_kernel_names, g.porosity);
  read(gas, "pressure_gradient_force", g.pressure_gradient_force);
  read(gas, "tolerance", g.tolerance, Range::positive);
  read_count(gas, "max_iterations", g.max_iterations);
}

// Returns the dt the scene gives, nullopt for auto (resolved later).
std::optional<double> SceneReader::read_time(const Section& time, SceneParams& s) {
  TimeParams& t = s.time;
  read(time, "duration", t.duration, Range::positive);
  read(time, "fluid_dt", t.fluid_dt, Range::positive);
  read_choice(time, "integrator", integrator_names, t.integrator);
  read(time, "contact_onset", t.contact_onset);
  return read_auto(time, "dt", Range::positive);
}

void SceneReader::read_output(const Section& output, SceneParams& s) {
  read(output, "every", s.output.every, Range::positive);
  read(output, "frames", s.output.frames);
  read(output, "gas", s.output.gas);
  read(output, "vtk", s.output.vtk);
}

// --- cross-checks --------------------------------------------------------------

void SceneReader::check_sizes(const Section& particles, const Section& gas, const SceneParams& s) {
  if (clean({"particles.diameter", "pipe.diameter"}) && s.particles.diameter >= s.pipe.diameter)
    error(particles.node_or_block("diameter"), "particles.diameter",
          fmt::format("the particle diameter {} m is not smaller than the pipe diameter {} m",
                      num(s.particles.diameter), num(s.pipe.diameter)));
  if (!s.gas.enabled || !clean({"gas.cell", "pipe.length", "pipe.diameter"})) return;
  for (const auto& [name, size] :
       {std::pair{"pipe.length", s.pipe.length}, std::pair{"pipe.diameter", s.pipe.diameter}}) {
    const double cells = size / s.gas.cell;
    if (!is_whole(cells))
      error(gas.node_or_block("cell"), "gas.cell",
            fmt::format("cell {} m does not divide {} {} m into whole cells ({} cells)", num(s.gas.cell), name,
                        num(size), num(cells)));
  }
}

// particles.list or particles.file, whichever init names, into s.particles.list.
void SceneReader::read_initial_rows(const Section& particles, SceneParams& s) {
  const YAML::Node* list = particles.find("list");
  const YAML::Node* file = particles.find("file");
  // A list or file that init does not use would be silently ignored.
  if (list && s.particles.init != InitKind::list)
    error(*list, "particles.list", "particles.list is given but init is not list");
  if (file && s.particles.init != InitKind::file)
    error(*file, "particles.file", "particles.file is given but init is not file");
  if (s.particles.init == InitKind::list) {
    if (list) read_list(*list, s);
    else error(particles.node_or_block("init"), "particles.list", "init: list needs particles.list");
  } else if (s.particles.init == InitKind::file) {
    if (file) read_frames_file(particles, *file, s);
    else error(particles.node_or_block("init"), "particles.file", "init: file needs particles.file");
  }
}

void SceneReader::read_list(const YAML::Node& list, SceneParams& s) {
  if (!list.IsSequence()) {
    error(list, "particles.list", fmt::format("expected a list of rows [x, y, vx, vy, omega], got {}",
                                              describe(list)));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node row = list[i];
    if (!row.IsSequence() || row.size() < 2 || row.size() > 5) {
      error(row, "particles.list",
            fmt::format("row {}: expected [x, y, vx, vy, omega] (2 to 5 numbers), got {}", i + 1,
                        row.IsSequence() ? fmt::format("{} numbers", row.size()) : describe(row)));
      continue;
    }
    double values[5] = {0, 0, 0, 0, 0};
    bool ok = true;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto v = to_number(row[c], "particles.list", Range::any);
      ok = ok && v.has_value();
      if (v) values[c] = *v;
    }
    if (!ok) continue;
    s.particles.list.push_back({values[0], values[1], values[2], values[3], values[4]});
    particle_rows_.push_back({line_of(row), fmt::format("row {}", i + 1)});
  }
  if (list.size() == 0) error(list, "particles.list", "the list is empty");
}

void SceneReader::read_frames_file(const Section& particles, const YAML::Node& file, SceneParams& s) {
  std::string name;
  if (!read_text(particles, "file", name)) return;
  const fs::path path = fs::path(name).is_absolute() || base_dir_.empty() ? fs::path(name)
                                                                          : fs::path(base_dir_) / name;
  particle_file_ = path.string();
  s.particles.file = particle_file_;
  if (!fs::is_regular_file(path)) {
    error(file, "particles.file",
          fmt::format("cannot read the frames file '{}' (looked for {}; relative paths start at the scene "
                      "file's folder)", name, particle_file_));
    return;
  }
  std::vector<InputError> file_errors;
  const std::vector<FrameRow> rows = read_last_frame_rows(particle_file_, file_errors);
  for (InputError& e : file_errors) {
    e.key = "particles.file";
    errors_.push_back(std::move(e));
  }
  if (!file_errors.empty()) return;
  for (const FrameRow& row : rows) {
    s.particles.list.push_back(row.p);
    particle_rows_.push_back({row.line, fmt::format("particle id {}", row.id)});
  }
}

// count and loading -> s.particles.count; for list and file the rows decide.
void SceneReader::resolve_count(const Section& particles, SceneParams& s) {
  ParticleParams& p = s.particles;
  const YAML::Node* count_node = particles.find("count");
  const YAML::Node* loading_node = particles.find("loading");
  int count = 0;
  double loading = 0;
  const bool has_count = read_count(particles, "count", count);
  const bool has_loading = read(particles, "loading", loading, Range::unit_interval);
  if (count_node && loading_node) {
    error(*loading_node, "particles.loading", "give particles.count or particles.loading, not both");
    return;
  }
  if (!clean({"particles.count", "particles.loading"})) return;
  // The count a loading stands for needs a valid geometry to compute.
  if (has_loading && !clean({"pipe", "particles.diameter"})) return;
  if (has_loading) {
    count = count_of_loading(s, loading);
    if (count < 1) {
      error(*loading_node, "particles.loading",
            fmt::format("loading {} is less than one particle in this pipe", num(loading)));
      return;
    }
  }

  const bool from_rows = p.init == InitKind::list || p.init == InitKind::file;
  if (!from_rows) {
    if (!has_count && !has_loading)
      error(particles.at, "particles.count", "give particles.count or particles.loading");
    p.count = count;
    return;
  }
  if (!clean({"particles.list", "particles.file", "particles.init"})) return;
  const int rows = static_cast<int>(p.list.size());
  if ((has_count || has_loading) && count != rows)
    error(has_count ? *count_node : *loading_node, has_count ? "particles.count" : "particles.loading",
          fmt::format("{} gives {} particles but particles.{} has {} rows", has_count ? "count" : "loading",
                      count, p.init == InitKind::list ? "list" : "file", rows));
  p.count = rows;
}

void SceneReader::check_initial_placement(const Section& particles, SceneParams& s) {
  if (!clean({"pipe", "particles.diameter", "particles.init"})) return;
  if (s.particles.init == InitKind::block || s.particles.init == InitKind::random) {
    if (!clean({"particles"})) return;
    try {
      (void)place_particles(s);
    } catch (const PlacementError& e) {
      error(particles.node_or_block("init"), "particles.init", e.what());
    }
    return;
  }
  const bool from_list = s.particles.init == InitKind::list;
  const std::string key = from_list ? "particles.list" : "particles.file";
  const std::string& where = from_list ? file_ : particle_file_;
  const auto valid = [&](int i) { return i >= 0 && i < static_cast<int>(particle_rows_.size()); };
  std::set<std::pair<int, int>> pairs_seen;  // report each overlapping pair once
  // Rows that failed to parse are already reported and left out; the rest are still checked.
  for (const PlacementProblem& pr : check_placement(s, s.particles.list)) {
    if (!valid(pr.index)) {  // not expected from the engine; report rather than index out of range
      errors_.push_back({where, 0, key, pr.message});
      continue;
    }
    const RowSource& row = particle_rows_[pr.index];
    if (!valid(pr.other)) {
      errors_.push_back({where, row.line, key, fmt::format("{}: {}", row.name, pr.message)});
      continue;
    }
    if (!pairs_seen.insert(std::minmax(pr.index, pr.other)).second) continue;
    // The engine's message counts rows its own way; the rows and lines named
    // here are the ones the user edits.
    const RowSource& other = particle_rows_[pr.other];
    errors_.push_back(
        {where, row.line, key, fmt::format("{} overlaps {} (line {})", row.name, other.name, other.line)});
  }
}

void SceneReader::resolve_dt(const Section& time, std::optional<double> dt, SceneParams& s) {
  if (!clean({"particles.diameter", "particles.density", "contact", "wall", "time.dt"})) return;
  const StabilityFigures f = stability_figures(s);
  s.time.dt_was_auto = !dt.has_value();
  if (!dt) {
    // The largest dt <= the recommended one that fits a whole number of
    // times into fluid_dt (gas scenes: DEM sub-steps land on fluid steps)
    // or else into output.every (frames land on their times).
    s.time.dt = f.recommended_dt;
    if (s.gas.enabled && clean({"time.fluid_dt"}))
      s.time.dt = s.time.fluid_dt / std::ceil(s.time.fluid_dt / f.recommended_dt);
    else if (!s.gas.enabled && clean({"output.every"}))
      s.time.dt = s.output.every / std::ceil(s.output.every / f.recommended_dt);
  } else {
    s.time.dt = *dt;
    if (*dt > f.critical_dt) {
      error(time.node_or_block("dt"), "time.dt",
            fmt::format("dt {} s is above the stability limit {} s of the contact law, set by the {} "
                        "(collision time {} s); use dt: auto or a dt below the limit",
                        num(*dt), num(f.critical_dt), f.limiting_mode, num(f.limiting_collision_time)));
      return;
    }
  }
  // Without gas, fluid_dt is never used, so it is not held against dt.
  if (!s.gas.enabled || !clean({"time.fluid_dt"})) return;
  const double substeps = s.time.fluid_dt / s.time.dt;
  if (s.time.fluid_dt < s.time.dt)
    error(time.node_or_block("fluid_dt"), "time.fluid_dt",
          fmt::format("fluid_dt {} s is smaller than dt {} s", num(s.time.fluid_dt), num(s.time.dt)));
  else if (!is_whole(substeps))
    error(time.node_or_block("dt"), "time.dt",
          fmt::format("fluid_dt {} s is not a whole multiple of dt {} s ({} sub-steps); try dt = {} s",
                      num(s.time.fluid_dt), num(s.time.dt), num(substeps),
                      num(s.time.fluid_dt / std::ceil(substeps))));
}

SceneParams SceneReader::read(const YAML::Node& root) {
  SceneParams s;
  if (!root.IsDefined() || root.IsNull()) {
    errors_.push_back({file_, 0, "", "the scene is empty"});
    throw SceneInputError(errors_);
  }
  const Section top = section(&root, "", root, root_keys);
  if (!root.IsMap()) throw SceneInputError(errors_);  // nothing else can be read
  read_text(top, "name", s.name);
  const Section pipe = child(top, "pipe", pipe_keys);
  const Section particles = child(top, "particles", particle_keys);
  const Section contact = child(top, "contact", contact_keys);
  const Section wall = child(top, "wall", contact_keys);
  const Section gas = child(top, "gas", gas_keys);
  const Section time = child(top, "time", time_keys);
  const Section output = child(top, "output", output_keys);

  read_pipe(pipe, s);
  read_particles(particles, s);
  s.pipe.thickness = read_auto(pipe, "thickness", Range::positive).value_or(s.particles.diameter);
  read_contact_laws(contact, wall, s);
  read_gravity(top, s);
  read_gas(gas, s);
  // "closed while t < gas.start" has nothing to wait for without gas.
  if (!s.gas.enabled && s.pipe.ends == Ends::closed_until_gas) s.pipe.ends = Ends::closed;
  const std::optional<double> dt = read_time(time, s);
  read_output(output, s);

  check_sizes(particles, gas, s);
  read_initial_rows(particles, s);
  resolve_count(particles, s);
  check_initial_placement(particles, s);
  resolve_reference_speed(s);
  resolve_dt(time, dt, s);

  if (errors_.empty()) return s;
  // Cross-checks run after the plain reads; listing in file order reads
  // better. Errors in other files (a frames file) come after the scene's.
  std::stable_sort(errors_.begin(), errors_.end(), [this](const InputError& a, const InputError& b) {
    return std::pair(a.file != file_, a.line) < std::pair(b.file != file_, b.line);
  });
  throw SceneInputError(errors_);
}

}  // namespace

// ---------------------------------------------------------------------------
// Public entry points

SceneParams scene_from_yaml(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  return SceneReader(file, base_dir).read(root);
}

SceneParams load_scene(const std::string& path) {
  const auto fail = [&](int line, std::string message) {
    return SceneInputError({InputError{path, line, "", std::move(message)}});
  };
  std::error_code ec;
  if (!fs::exists(path, ec)) throw fail(0, "no such scene file");
  if (fs::is_directory(path, ec)) throw fail(0, "is a folder, not a scene file");
  std::ifstream in(path);
  if (!in) throw fail(0, "cannot read the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return scene_from_yaml(parse_yaml(path, text.str()), path, fs::path(path).parent_path().string());
}

std::vector<std::string> scene_file_keys() {
  std::vector<std::string> keys;
  for (std::string_view root : root_keys) {
    const auto block = std::find_if(block_keys.begin(), block_keys.end(),
                                    [root](const auto& b) { return b.first == root; });
    if (block == block_keys.end()) {
      keys.emplace_back(root);
      continue;
    }
    for (std::string_view k : *block->second) keys.push_back(fmt::format("{}.{}", root, k));
  }
  return keys;
}

YAML::Node parse_yaml(const std::string& file, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneInputError({InputError{file, line_of(e.mark), "",
                                      fmt::format("YAML syntax error (column {}): {}", e.mark.column + 1, e.msg)}});
  }
}

std::vector<ParticleInit> read_last_frame(const std::string& path) {
  std::vector<InputError> errors;
  const std::vector<FrameRow> rows = read_last_frame_rows(path, errors);
  if (!errors.empty()) throw SceneInputError(std::move(errors));
  std::vector<ParticleInit> particles;
  particles.reserve(rows.size());
  for (const FrameRow& row : rows) particles.push_back(row.p);
  return particles;
}

// ---------------------------------------------------------------------------
// pneumap check

namespace {

// A linear law's figures hold at every speed; a Hertz law's are for the
// reference impact speed, which the line states.
std::string contact_line(std::string_view which, const ContactLaw& law, const ContactTimes& t) {
  const std::string speed = law.model == NormalModel::linear
                                ? std::string()
                                : fmt::format(" at impact speed {} m/s (contact.reference_speed)", num(t.impact_speed));
  return fmt::format("collision time ({}): {} s{} ({} law; omega_0 {} rad/s, damping ratio {}, restitution {})\n",
                     which, num(t.collision_time), speed, name_of(normal_model_names, law.model), num(t.omega_0),
                     num(t.damping_ratio), num(t.restitution));
}

// Why dt is what it is, for the "chosen dt" line.
std::string dt_reason(const SceneParams& s, const StabilityFigures& f) {
  if (!s.time.dt_was_auto) return "from the scene";
  std::string why = f.recommended_dt < f.collision_time / steps_per_collision_auto
                        ? "auto: critical dt"
                        : fmt::format("auto: collision time / {}", steps_per_collision_auto);
  if (std::abs(s.time.dt - f.recommended_dt) > 1e-12 * f.recommended_dt)
    why += s.gas.enabled ? ", shortened to divide fluid dt" : ", shortened to divide output.every";
  return why;
}

}  // namespace

std::string check_report(const std::string& path, const SceneParams& s) {
  const StabilityFigures f = stability_figures(s);
  std::string out;
  const auto line = [&out](std::string_view label, const std::string& value) {
    out += fmt::format("{}: {}\n", label, value);
  };
  line("scene", path);
  line("name", s.name.empty() ? "(none)" : s.name);
  line("orientation", std::string(name_of(orientation_names, s.pipe.orientation)));
  line("pipe (length x diameter x thickness)",
       fmt::format("{} m x {} m x {} m", num(s.pipe.length), num(s.pipe.diameter), num(s.pipe.thickness)));
  line("ends", std::string(name_of(ends_names, s.pipe.ends)));
  line("gravity", fmt::format("({}, {}) m/s^2", num(s.gravity[0]), num(s.gravity[1])));
  line("particles", fmt::format("{} (init: {})", s.particles.count, name_of(init_names, s.particles.init)));
  line("loading", num(loading_of_count(s, s.particles.count)));
  line("particle diameter", fmt::format("{} m", num(s.particles.diameter)));
  line("particle mass", fmt::format("{} kg", num(particle_mass(s.particles))));
  out += contact_line("particle-particle", s.contact, f.pair);
  out += contact_line("particle-wall", s.wall, f.wall);
  line("critical dt", fmt::format("{} s (set by the {})", num(f.critical_dt), f.limiting_mode));
  line("chosen dt", fmt::format("{} s ({})", num(s.time.dt), dt_reason(s, f)));
  line("dt / collision time", num(f.dt_over_collision_time));
  // The engine steps until it reaches the duration; a tiny tolerance keeps
  // duration/dt = 1000.0000001 from counting a step that is not there.
  line("steps", fmt::format("{}", static_cast<long long>(std::ceil(s.time.duration / s.time.dt * (1 - 1e-12)))));
  if (s.gas.enabled) {
    line("gas", fmt::format("{} m/s from t = {} s, {} x {} cells of {} m", num(s.gas.velocity), num(s.gas.start),
                            std::lround(s.pipe.length / s.gas.cell), std::lround(s.pipe.diameter / s.gas.cell),
                            num(s.gas.cell)));
    line("fluid dt", fmt::format("{} s, DEM sub-steps per fluid step: {}", num(s.time.fluid_dt),
                                 std::lround(s.time.fluid_dt / s.time.dt)));
    line("gas CFL at the inlet velocity", num(s.gas.velocity * s.time.fluid_dt / s.gas.cell));
    line("drag law", std::string(name_of(drag_law_names, s.gas.drag)));
    line("porosity kernel", std::string(name_of(porosity_kernel_names, s.gas.porosity)));
  }
  return out;
}

}  // namespace pneumap
