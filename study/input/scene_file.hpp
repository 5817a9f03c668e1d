#pragma once
// Scene files (docs/scene.md) -> validated SceneParams.
//
// Every key is checked (unknown keys, types, ranges, cross-checks such as a
// cell size that must divide the pipe or a dt above the stability limit) and
// every `auto` is resolved here, so the engine only ever sees plain numbers.
// All problems of a file are collected and thrown together, each naming the
// file, the 1-based line and the dotted key, so a user fixes them in one go.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/params.hpp"
#include "study/input/check_report.hpp"
#include "study/input/yaml_input.hpp"

namespace pneumap {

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

// The last frame of a frames.csv (header t,id,x,y,vx,vy,omega, see
// docs/cli.md) as particles sorted by id. Extra columns are allowed.
// Throws SceneInputError naming the file and line of each bad row.
std::vector<ParticleInit> read_last_frame(const std::string& path);

}  // namespace pneumap
