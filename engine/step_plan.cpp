#include "step_plan.hpp"

#include <array>

namespace pneumap {

std::string_view stage_name(Stage s) {
  static constexpr std::array<std::string_view, stage_count> names = {
      "neighbour_list", "contact", "friction", "cohesion", "contact_onset", "central_dashpot", "walls", "wall_roughness", "end_walls", "rolling_friction",
      "gravity", "gas", "porosity", "drag", "pressure_gradient_force", "magnus_lift", "saffman_mei_lift", "fluid_torque", "verlet", "velocity_verlet", "periodic_ends"};
  return names[static_cast<int>(s)];
}

StepPlan plan_step(const SceneParams& s, const ContactModel& pair, const ContactModel& wall, bool periodic,
                   bool gas_flowing) {
  StepPlan p;
  const auto terms = [&](const SurfaceCoefficients& c) {
    return ContactTerms{c.has_tangential(), c.has_tangential() && c.cohesion > 0, c.rolling > 0,
                        s.time.contact_onset, s.time.dashpot_velocity == DashpotVelocity::central};
  };
  p.pair = terms(surface_of(pair));
  p.wall = terms(surface_of(wall));
  p.wall.rough_walls = s.wall_roughness > 0;
  p.periodic = periodic;
  p.rolling = p.pair.rolling || p.wall.rolling;
  p.gravity = s.gravity[0] != 0.0 || s.gravity[1] != 0.0;
  p.gas = s.gas.enabled && gas_flowing;
  p.pressure_gradient_force = p.gas && s.gas.pressure_gradient_force;
  p.integrator = s.time.integrator;

  const auto add = [&](Stage st, bool on = true) { p.stages.set(static_cast<int>(st), on); };
  add(Stage::neighbour_list);
  add(Stage::contact);
  add(Stage::friction, p.pair.tangential || p.wall.tangential);
  add(Stage::cohesion, p.pair.cohesion || p.wall.cohesion);
  add(Stage::contact_onset, s.time.contact_onset);
  add(Stage::central_dashpot, s.time.dashpot_velocity == DashpotVelocity::central);
  add(Stage::walls);
  add(Stage::wall_roughness, p.wall.rough_walls);
  add(Stage::end_walls, !periodic);
  add(Stage::rolling_friction, p.rolling);
  add(Stage::gravity, p.gravity);
  add(Stage::gas, p.gas);
  add(Stage::porosity, p.gas);
  add(Stage::drag, p.gas);
  add(Stage::pressure_gradient_force, p.pressure_gradient_force);
  add(Stage::magnus_lift, p.gas && s.gas.lift.magnus);
  add(Stage::saffman_mei_lift, p.gas && s.gas.lift.saffman_mei);
  add(Stage::fluid_torque, p.gas && s.gas.lift.fluid_torque);
  add(p.integrator == Integrator::verlet ? Stage::verlet : Stage::velocity_verlet);
  add(Stage::periodic_ends, periodic);
  return p;
}

}  // namespace pneumap
