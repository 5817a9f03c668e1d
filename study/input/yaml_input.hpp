#pragma once
// Reading YAML input files (scene and study files) with errors that name
// the file, the 1-based line and the dotted key, collected so that a user
// fixes every problem of a file in one go.

#include <cstdint>
#include <exception>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

namespace pneumap {

struct InputError {
  std::string file;
  int line = 0;         // 1-based; 0 when unknown (a node built in code has no line)
  std::string key;      // dotted, e.g. "particles.diameter"; empty when the whole file is meant
  std::string message;
  // "FILE:LINE: KEY: MESSAGE", leaving out the parts that are empty or 0.
  std::string format() const;
};

// Bad input: `pneumap` turns it into exit code 2 (docs/cli.md).
struct SceneInputError : std::exception {
  explicit SceneInputError(std::vector<InputError> errors);
  std::vector<InputError> errors;
  // All errors, one per line, as they were when the exception was made.
  const char* what() const noexcept override;

 private:
  std::string text_;
};

// Parses YAML text from `file` (for messages): a syntax error is a
// SceneInputError at its line. Scene and study files both read this way.
YAML::Node parse_yaml(const std::string& file, const std::string& text);

// The 1-based line of a node or mark; 0 when it has none.
int line_of(const YAML::Node& n);
int line_of(const YAML::Mark& m);
// What a node holds, for "expected X, got Y" messages.
std::string describe(const YAML::Node& n);
// Numbers in messages and reports: 4 significant digits, and scientific
// notation below 1e-3 so that time steps read as 1.205e-04, not 0.0001205.
std::string num(double x);
// num for an upper limit (the critical dt): the shown value is rounded
// down, never above x, so a user who types the printed limit back in gets
// a dt that is accepted, and a refusal never reads "dt 1.022e-05 s is
// above the limit 1.022e-05 s".
std::string num_limit(double x);
// Whether x is a whole number to a relative tolerance (cell counts, sub-steps).
bool is_whole(double x, double rel_tol = 1e-9);

using KeyList = std::vector<std::string_view>;
// "unknown key", with the likely intended key when there is one: the point
// of refusing unknown keys is catching typos, so name the fix.
std::string unknown_key_message(std::string_view name, const KeyList& allowed);

// One mapping of a file (the root, `pipe`, `particles`, ...) with its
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
std::optional<std::string> range_problem(double v, Range r);

template <class Table>
std::string choice_list(const Table& choices) {
  std::vector<std::string_view> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return fmt::format("{}", fmt::join(names, "|"));
}

// The reading primitives over one file: blocks checked against their keys,
// values checked against their types and ranges, every problem recorded.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

 protected:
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

  std::string file_;
  std::vector<InputError> errors_;
};

template <class Table, class E>
bool YamlReader::read_choice(const Section& sec, std::string_view name, const Table& choices, E& out) {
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

}  // namespace pneumap
