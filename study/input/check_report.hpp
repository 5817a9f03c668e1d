#pragma once
// What `pneumap check SCENE` prints.

#include <string>

#include "engine/params.hpp"

namespace pneumap {

// What `pneumap check` prints for a validated scene: geometry, particles,
// the collision times and dt figures of both contact laws, one "label: value"
// per line.
std::string check_report(const std::string& path, const SceneParams& s);

}  // namespace pneumap
