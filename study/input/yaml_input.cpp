#include "study/input/yaml_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace pneumap {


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

}  // namespace

// Numbers in messages and reports: 4 significant digits, and scientific
// notation below 1e-3 so that time steps read as 1.205e-04, not 0.0001205.
std::string num(double x) {
  if (x == 0 || std::abs(x) >= 1e-3 || !std::isfinite(x)) return fmt::format("{:.4g}", x);
  std::string t = fmt::format("{:.3e}", x);
  const std::size_t e = t.find('e');
  std::string mantissa = t.substr(0, e);
  while (mantissa.back() == '0') mantissa.pop_back();
  if (mantissa.back() == '.') mantissa.pop_back();
  return mantissa + t.substr(e);
}

std::string num_limit(double x) {
  if (!(x > 0) || !std::isfinite(x)) return num(x);
  // Four significant digits of x, cut rather than rounded: 1.02196e-5 ->
  // 1.021e-5. Stepping the scale down once more covers the rounding of
  // the division itself.
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 3);
  double shown = std::floor(x / scale) * scale;
  if (shown > x) shown -= scale;
  // The printed text is read back by strtod, so what must not exceed x is
  // the text's value: step down until it does not.
  for (std::string t = num(shown);; t = num(shown -= scale))
    if (std::strtod(t.c_str(), nullptr) <= x) return t;
}

// Whether x is a whole number to a relative tolerance (cell counts, sub-steps).
bool is_whole(double x, double rel_tol) {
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



// "unknown key", with the likely intended key when there is one: the point
// of refusing unknown keys is catching typos, so name the fix.
std::string unknown_key_message(std::string_view name, const KeyList& allowed) {
  for (std::string_view k : allowed)
    if (edit_distance(name, k) <= 2) return fmt::format("unknown key (did you mean '{}'?)", k);
  return fmt::format("unknown key (expected one of: {})", fmt::join(allowed, ", "));
}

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

YAML::Node parse_yaml(const std::string& file, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneInputError({InputError{file, line_of(e.mark), "",
                                      fmt::format("YAML syntax error (column {}): {}", e.mark.column + 1, e.msg)}});
  }
}

bool YamlReader::clean(std::initializer_list<std::string_view> prefixes) const {
  for (const InputError& e : errors_)
    for (std::string_view p : prefixes)
      if (e.key == p || (e.key.size() > p.size() && e.key.starts_with(p) && e.key[p.size()] == '.')) return false;
  return true;
}

Section YamlReader::section(const YAML::Node* node, std::string path, const YAML::Node& fallback,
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

std::optional<double> YamlReader::to_number(const YAML::Node& n, const std::string& key, Range range) {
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

bool YamlReader::read(const Section& sec, std::string_view name, double& out, Range range) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  const auto v = to_number(*n, sec.key(name), range);
  if (v) out = *v;
  return v.has_value();
}

bool YamlReader::read(const Section& sec, std::string_view name, bool& out) {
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

bool YamlReader::read_count(const Section& sec, std::string_view name, int& out) {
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

bool YamlReader::read_seed(const Section& sec, std::string_view name, std::uint64_t& out) {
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

bool YamlReader::read_text(const Section& sec, std::string_view name, std::string& out) {
  const YAML::Node* n = sec.find(name);
  if (!n) return false;
  if (!n->IsScalar()) {
    error(*n, sec.key(name), fmt::format("expected text, got {}", describe(*n)));
    return false;
  }
  out = n->Scalar();
  return true;
}

std::optional<double> YamlReader::read_auto(const Section& sec, std::string_view name, Range range) {
  const YAML::Node* n = sec.find(name);
  if (!n || (n->IsScalar() && n->Scalar() == "auto")) return std::nullopt;
  double v = 0;
  if (!n->IsScalar() || !YAML::convert<double>::decode(*n, v)) {
    error(*n, sec.key(name), fmt::format("expected auto or a number, got {}", describe(*n)));
    return std::nullopt;
  }
  return to_number(*n, sec.key(name), range);
}

}  // namespace pneumap
