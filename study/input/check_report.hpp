#pragma once
// What `pneumap check SCENE` prints.

#include <string>

#include "engine/params.hpp"
#include "engine/stability.hpp"

namespace pneumap {

// What `pneumap check` prints for a validated scene: geometry, particles,
// the collision times and dt figures of both contact laws, one "label: value"
// per line.
std::string check_report(const std::string& path, const SceneParams& s);

// The number of DEM steps the engine takes to reach time.duration.
long long step_count(const SceneParams& s);
// Where the scene's dt comes from, in words ("auto: collision time / 50
// (time.steps_per_collision)", "from the scene", ...).
std::string dt_reason(const SceneParams& s, const StabilityFigures& f);

// The first fluid step of a scene with gas: with fluid_dt auto, the whole
// DEM steps the CFL target allows at the inlet velocity (later ones follow
// the gas).
double first_fluid_dt(const SceneParams& s);

}  // namespace pneumap
