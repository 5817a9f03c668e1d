#pragma once
// One source of truth for a DEM step: which stages run and which kernels
// carry which terms, built from the scene. The kernel selection, step() and
// stages() all read it, so a stage cannot run without being named, nor be
// named without running.
//
// The plan changes at two moments of a run: when the ends open (periodic
// from then on) and when the gas starts; Simulation rebuilds it then and
// keeps the union of the stages of every plan that ran a step.

#include <bitset>
#include <string_view>

#include "engine/contact/kernels.hpp"
#include "params.hpp"

namespace pneumap {

// In step order.
enum class Stage {
  neighbour_list, contact, friction, cohesion, contact_onset, central_dashpot, walls, wall_roughness, end_walls,
  rolling_friction, gravity,
  gas, porosity, drag, pressure_gradient_force, magnus_lift, saffman_mei_lift, fluid_torque, verlet, velocity_verlet,
  periodic_ends,
};
inline constexpr int stage_count = static_cast<int>(Stage::periodic_ends) + 1;
// The names summary.json lists (docs/cli.md).
std::string_view stage_name(Stage s);

struct StepPlan {
  ContactTerms pair, wall;      // what the pair and wall kernels carry
  bool periodic = false;        // particles wrap in x; no end walls
  bool rolling = false;         // eq. (12): the rolling stage
  bool gravity = false;
  bool gas = false;             // the gas flows: fluid steps, porosity, drag
  bool pressure_gradient_force = false;
  Integrator integrator = Integrator::verlet;
  std::bitset<stage_count> stages;

  bool has(Stage s) const { return stages.test(static_cast<int>(s)); }
};

StepPlan plan_step(const SceneParams& s, const ContactModel& pair, const ContactModel& wall, bool periodic,
                   bool gas_flowing);

}  // namespace pneumap
