#pragma once
// Scene files (docs/scene.md) -> validated SceneParams.
//
// Every key is checked (unknown keys, types, ranges, cross-checks such as a
// cell size that must divide the pipe or a dt above the stability limit) and
// every `auto` is resolved here, so the engine only ever sees plain numbers.
// All problems of a file are collected and thrown together, each naming the
// file, the 1-based line and the dotted key, so a user fixes them in one go.

#include <exception>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/params.hpp"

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

// Reads and validates a scene file. Relative paths inside it (particles.file)
// are relative to the scene file's folder. Throws SceneInputError.
SceneParams load_scene(const std::string& path);

// The same from an already-parsed YAML node (a study's inline or overridden
// scene): `file` names the source in messages, `base_dir` is where relative
// paths start ("" = the working directory). Throws SceneInputError.
SceneParams scene_from_yaml(const YAML::Node& root, const std::string& file,
                            const std::string& base_dir);

// Every key a scene file may hold, dotted ("pipe.length", "wall.friction"),
// in the parser's own order: the leaves of each block, and the root keys
// that are not blocks ("name", "gravity"). tests/docs_keys_test.cpp holds
// docs/scene.md to this list.
std::vector<std::string> scene_file_keys();

// Parses YAML text from `file` (for messages): a syntax error is a
// SceneInputError at its line. Scene and study files both read this way.
YAML::Node parse_yaml(const std::string& file, const std::string& text);

// The last frame of a frames.csv (header t,id,x,y,vx,vy,omega, see
// docs/cli.md) as particles sorted by id. Extra columns are allowed.
// Throws SceneInputError naming the file and line of each bad row.
std::vector<ParticleInit> read_last_frame(const std::string& path);

// What `pneumap check` prints for a validated scene: geometry, particles,
// the collision times and dt figures of both contact laws, one "label: value"
// per line.
std::string check_report(const std::string& path, const SceneParams& s);

}  // namespace pneumap
