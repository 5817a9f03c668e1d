#include "study/input/check_report.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "engine/names.hpp"
#include "engine/simulation.hpp"
#include "engine/stability.hpp"
#include "study/input/overlap_warning.hpp"
#include "study/input/yaml_input.hpp"

namespace pneumap {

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

}  // namespace

// Why dt is what it is, for the "chosen dt" line.
std::string dt_reason(const SceneParams& s, const StabilityFigures& f) {
  if (!s.time.dt_was_auto)
    return s.time.dt > f.critical_dt ? "from the scene, ABOVE the critical dt: time.run_above_critical_dt is set, "
                                       "so it runs until the instability checks stop it"
                                     : "from the scene";
  std::string why = f.recommended_dt < f.collision_time / s.time.steps_per_collision
                        ? "auto: critical dt"
                        : fmt::format("auto: collision time / {} (time.steps_per_collision)", num(s.time.steps_per_collision));
  if (std::abs(s.time.dt - f.recommended_dt) > 1e-12 * f.recommended_dt)
    why += s.gas.enabled && !s.time.fluid_dt_auto ? ", shortened to divide fluid dt" : ", shortened to divide output.every";
  return why;
}

long long step_count(const SceneParams& s) {
  // The engine steps until it reaches the duration; a tiny tolerance keeps
  // duration/dt = 1000.0000001 from counting a step that is not there.
  return static_cast<long long>(std::ceil(s.time.duration / s.time.dt * (1 - 1e-12)));
}

double first_fluid_dt(const SceneParams& s) {
  return s.time.fluid_dt_auto ? static_cast<double>(cfl_fluid_substeps(s, s.gas.velocity)) * s.time.dt
                              : s.time.fluid_dt;
}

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
  line("critical dt", fmt::format("{} s (set by the {})", num_limit(f.critical_dt), f.limiting_mode));
  line("chosen dt", fmt::format("{} s ({})", num(s.time.dt), dt_reason(s, f)));
  line("dt / collision time", num(f.dt_over_collision_time));
  line("steps", fmt::format("{}", step_count(s)));
  // How deep the fastest impact the scene expects goes (overlap_warning.hpp).
  const double pair_overlap = expected_overlap_ratio(s, ContactSide::pair);
  const double wall_overlap = expected_overlap_ratio(s, ContactSide::wall);
  line("deepest overlap expected",
       fmt::format("{} d between particles, {} d at a wall (a head-on impact at {} m/s and {} m/s, "
                   "contact.reference_speed and wall.reference_speed)",
                   num(pair_overlap), num(wall_overlap), num(s.contact.reference_speed), num(s.wall.reference_speed)));
  for (const auto& [side, ratio] : {std::pair{ContactSide::pair, pair_overlap}, std::pair{ContactSide::wall, wall_overlap}})
    if (const std::optional<std::string> w = overlap_warning(s, side, ratio, true)) line("warning", *w);
  if (s.gas.enabled) {
    const GasGrid grid = gas_grid_of(s);
    line("gas", fmt::format("{} m/s from t = {} s, {} x {} cells of {} m", num(s.gas.velocity), num(s.gas.start),
                            grid.nx, grid.ny, num(s.gas.cell)));
    if (s.time.fluid_dt_auto) {
      // The first fluid step, at the inlet velocity (later ones follow the gas).
      line("fluid dt", fmt::format("auto: CFL target {}; at the inlet velocity {} s, DEM sub-steps per fluid "
                                   "step: {}", num(s.time.fluid_cfl), num(first_fluid_dt(s)),
                                   cfl_fluid_substeps(s, s.gas.velocity)));
      line("gas CFL at the inlet velocity", num(s.gas.velocity * first_fluid_dt(s) / s.gas.cell));
    } else {
      line("fluid dt", fmt::format("{} s, DEM sub-steps per fluid step: {}", num(s.time.fluid_dt),
                                   std::lround(s.time.fluid_dt / s.time.dt)));
      line("gas CFL at the inlet velocity", num(s.gas.velocity * s.time.fluid_dt / s.gas.cell));
    }
    line("drag law", std::string(name_of(drag_law_names, s.gas.drag)));
    line("porosity kernel", std::string(name_of(porosity_kernel_names, s.gas.porosity)));
    line("drag exchange", std::string(name_of(drag_exchange_names, s.gas.drag_exchange)));
    line("porosity the gas step takes", std::string(name_of(porosity_time_names, s.gas.porosity_time)));
    line("drag reaction the gas takes", std::string(name_of(drag_reaction_names, s.gas.drag_reaction)));
  }
  return out;
}
}  // namespace pneumap
