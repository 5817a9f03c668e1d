// The scene file's keys, block by block, and their plain reads (types,
// ranges, choices); cross-checks and `auto` are scene_resolve.cpp's.

#include <cmath>

#include "engine/names.hpp"
#include "engine/simulation.hpp"
#include "study/input/scene_file.hpp"
#include "study/input/scene_reader.hpp"

namespace pneumap {

const KeyList root_keys = {"name", "pipe", "gravity", "particles", "contact", "wall", "gas", "time", "output"};
const KeyList pipe_keys = {"orientation", "length", "diameter", "thickness", "ends"};
const KeyList particle_keys = {"count", "loading", "diameter", "density", "init",
                               "spacing", "seed", "list", "file"};
const KeyList contact_keys = {"model", "stiffness", "tangential_stiffness", "youngs_modulus", "poisson_ratio",
                              "damping", "damping_is", "friction", "cohesion", "rolling_friction",
                              "reference_speed"};
// The wall block: any contact key, for the wall alone, and what only a
// wall has.
const KeyList wall_keys = {"model", "stiffness", "tangential_stiffness", "youngs_modulus", "poisson_ratio",
                           "damping", "damping_is", "friction", "cohesion", "rolling_friction",
                           "reference_speed", "roughness"};
// The keys only one normal law reads (the others refuse them).
const KeyList linear_only_keys = {"stiffness", "tangential_stiffness"};
const KeyList hertz_only_keys = {"youngs_modulus", "poisson_ratio", "reference_speed"};
const KeyList gas_keys = {"density", "viscosity", "velocity", "start", "ramp", "cell", "drag", "porosity", "porosity_3d", "lift", "fluid_torque",
                          "pressure_gradient_force", "tolerance", "max_iterations", "outer_correctors", "algorithm", "time_scheme",
                          "convection", "drag_exchange", "porosity_time", "drag_reaction"};
const KeyList time_keys = {"duration",   "dt",         "steps_per_collision", "run_above_critical_dt",
                            "fluid_dt",   "fluid_cfl",  "integrator",          "contact_onset",
                            "dashpot_velocity"};
const KeyList output_keys = {"every", "frames", "gas", "vtk", "checkpoint"};

// The blocks of the root and the keys each may hold, for scene_file_keys():
// the tables above, so a key added to one is listed without more work.
const std::vector<std::pair<std::string_view, const KeyList*>> block_keys = {
    {"pipe", &pipe_keys}, {"particles", &particle_keys}, {"contact", &contact_keys}, {"wall", &wall_keys},
    {"gas", &gas_keys},   {"time", &time_keys},          {"output", &output_keys}};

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
  // Degrees, a spread of inclinations. Below 15: Sommerfeld & Huber's
  // rough walls measured up to about 6.5, and at 15 the steepest element
  // drawn (4 sigma, wall_roughness.hpp) is already at 60 degrees.
  read(wall, "roughness", s.wall_roughness, Range::non_negative);
  if (clean({wall.key("roughness")}) && !(s.wall_roughness < 15.0))
    error(wall.node_or_block("roughness"), wall.key("roughness"),
          fmt::format("roughness is the standard deviation of the wall's inclination in degrees, below 15; got {}",
                      num(s.wall_roughness)));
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
  read(gas, "ramp", g.ramp, Range::non_negative);
  read(gas, "cell", g.cell, Range::positive);
  read_choice(gas, "drag", drag_law_names, g.drag);
  read_choice(gas, "porosity", porosity_kernel_names, g.porosity);
  read_choice(gas, "drag_exchange", drag_exchange_names, g.drag_exchange);
  read_choice(gas, "porosity_time", porosity_time_names, g.porosity_time);
  read_choice(gas, "drag_reaction", drag_reaction_names, g.drag_reaction);
  read_choice(gas, "porosity_3d", porosity_3d_names, g.porosity_3d);
  read(gas, "pressure_gradient_force", g.pressure_gradient_force);
  read(gas, "tolerance", g.tolerance, Range::positive);
  read_count(gas, "max_iterations", g.max_iterations);
  if (const YAML::Node* n = gas.find("outer_correctors"); n && n->IsScalar() && n->Scalar() == "auto")
    g.outer_correctors = 0;  // iterated to gas.tolerance
  else if (n)
    read_count(gas, "outer_correctors", g.outer_correctors);
  read_choice(gas, "algorithm", gas_algorithm_names, g.algorithm);
  read_choice(gas, "time_scheme", gas_time_scheme_names, g.time_scheme);
  read_choice(gas, "convection", gas_convection_names, g.convection);
  read_lift(gas, g.lift);
}

// gas.lift: a list of lift forces, each named once; gas.fluid_torque:
// auto (on with magnus: a spin that drives lift must also be slowed by
// the gas), true or false.
void SceneReader::read_lift(const Section& gas, LiftModels& lift) {
  if (const YAML::Node* n = gas.find("lift")) {
    if (!n->IsSequence()) {
      error(*n, gas.key("lift"), fmt::format("expected a list of lift forces ([magnus, saffman_mei] or []), got {}",
                                             describe(*n)));
    } else {
      for (const YAML::Node& item : *n) {
        const std::string name = item.IsScalar() ? item.Scalar() : std::string();
        bool* model = name == "magnus" ? &lift.magnus : name == "saffman_mei" ? &lift.saffman_mei : nullptr;
        if (!model)
          error(item, gas.key("lift"), fmt::format("expected magnus or saffman_mei, got {}", describe(item)));
        else if (*model)
          error(item, gas.key("lift"), fmt::format("{} is listed twice", name));
        else
          *model = true;
      }
    }
  }
  lift.fluid_torque = lift.magnus;
  if (const YAML::Node* n = gas.find("fluid_torque"); n && !(n->IsScalar() && n->Scalar() == "auto"))
    read(gas, "fluid_torque", lift.fluid_torque);
}

// Returns the dt the scene gives, nullopt for auto (resolved later).
std::optional<double> SceneReader::read_time(const Section& time, SceneParams& s) {
  TimeParams& t = s.time;
  read(time, "duration", t.duration, Range::positive);
  const YAML::Node* fluid_dt = time.find("fluid_dt");
  t.fluid_dt_auto = !fluid_dt || (fluid_dt->IsScalar() && fluid_dt->Scalar() == "auto");
  if (!t.fluid_dt_auto) read(time, "fluid_dt", t.fluid_dt, Range::positive);
  // The target must leave room below the CFL at which a run is stopped.
  if (read(time, "fluid_cfl", t.fluid_cfl, Range::positive)) {
    if (!t.fluid_dt_auto)
      error(time.key_node("fluid_cfl"), "time.fluid_cfl",
            "fluid_cfl is the target of fluid_dt: auto; this scene gives fluid_dt in seconds");
    else if (t.fluid_cfl >= max_fluid_cfl)
      error(*time.find("fluid_cfl"), "time.fluid_cfl",
            fmt::format("must be below {} (a run whose fluid CFL exceeds it is stopped as unstable), got {}",
                        num(max_fluid_cfl), num(t.fluid_cfl)));
  }
  read_choice(time, "integrator", integrator_names, t.integrator);
  read(time, "contact_onset", t.contact_onset);
  read_choice(time, "dashpot_velocity", dashpot_velocity_names, t.dashpot_velocity);
  const std::optional<double> dt = read_auto(time, "dt", Range::positive);
  // Only a dt in seconds can be above the limit.
  if (read(time, "run_above_critical_dt", t.run_above_critical_dt) && t.run_above_critical_dt && !dt)
    error(time.key_node("run_above_critical_dt"), "time.run_above_critical_dt",
          "applies to a dt in seconds: dt: auto is never above the critical dt");
  // The number of steps per collision is what dt: auto is made from.
  if (read(time, "steps_per_collision", t.steps_per_collision, Range::positive)) {
    if (dt)
      error(time.key_node("steps_per_collision"), "time.steps_per_collision",
            "steps_per_collision sets dt: auto; this scene gives dt in seconds");
    else if (t.steps_per_collision < 1)
      error(*time.find("steps_per_collision"), "time.steps_per_collision",
            fmt::format("must be at least 1 (a step longer than the collision), got {}", num(t.steps_per_collision)));
  }
  return dt;
}

void SceneReader::read_output(const Section& output, SceneParams& s) {
  read(output, "every", s.output.every, Range::positive);
  read(output, "frames", s.output.frames);
  read(output, "gas", s.output.gas);
  read(output, "vtk", s.output.vtk);
  read(output, "checkpoint", s.output.checkpoint, Range::non_negative);
}

}  // namespace pneumap
