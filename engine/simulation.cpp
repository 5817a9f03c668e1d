#include "simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/contact/rolling.hpp"
#include "engine/contact/wall_roughness.hpp"
#include "engine/names.hpp"
#include "parallel.hpp"
#include "stability.hpp"

namespace pneumap {
namespace {

// Neighbour skin in diameters. A rebuild comes after a particle moves
// skin/2. Without gas the particles move under gravity and contacts only,
// and 0.1 d keeps the listed pairs close to the touching ones while a bed
// at rest rebuilds rarely. The gas conveys them at metres per second: at
// 30 m/s a particle crosses 0.05 d (half of 0.1 d) in 2 DEM steps of
// 2.4 us and 0.25 d in 10 (the paper's horizontal 30 m/s / 0.24 case
// rebuilt the list every 3.7 steps at 0.1 d, and rebuilding was 15 % of
// a coupled run; at 0.5 d, every 14). The wider list holds more pairs
// that do not touch, which the pair loop rejects on distance. Measured (2-core EPYC, one core; wall less gas,
// 2026-12-17): horizontal 30 m/s / 0.24, 0.8 s: 0.1 / 0.3 / 0.5 d ->
// 28.9 / 22.4 / 22.3 s (56925 / 19788 / 12052 rebuilds); vertical
// 24 m/s / 0.32, 0.7 s, paired: 0.3 d 24.1 and 23.4 s, 0.5 d 22.0 and
// 22.0 s. Without gas the wide skin costs: bench/settle-2000.yaml,
// paired, six runs each, median 42.0 ns a particle-step at 0.1 d and
// 44.4 at 0.5 d (1447 and 278 rebuilds).
constexpr double neighbour_skin_dry = 0.1;
constexpr double neighbour_skin_conveyed = 0.5;

// Non-finite values and escapes are looked for every this many steps (and
// at the end of every advance_to): a cheap pass over the state.
constexpr long state_check_interval = 64;

}  // namespace

double periodic_from(const SceneParams& s) {
  switch (s.pipe.ends) {
    case Ends::periodic: return 0.0;
    case Ends::closed: return std::numeric_limits<double>::infinity();
    case Ends::closed_until_gas:
      return s.gas.enabled ? s.gas.start : std::numeric_limits<double>::infinity();
  }
  return std::numeric_limits<double>::infinity();
}

Simulation::Simulation(const SceneParams& scene, const std::vector<ParticleInit>& init) : scene_(scene) {
  if (!(scene.time.dt > 0)) throw std::invalid_argument("Simulation: dt must be resolved and positive");
  dt_ = scene.time.dt;
  const double d = scene.particles.diameter, R = 0.5 * d;
  mass_ = particle_mass(scene.particles);
  inertia_ = particle_inertia(scene.particles);

  p_.resize(init.size());
  for (std::size_t i = 0; i < init.size(); ++i) {
    p_.x[i] = init[i].x;
    p_.y[i] = init[i].y;
    p_.vx[i] = init[i].vx;
    p_.vy[i] = init[i].vy;
    p_.omega[i] = init[i].omega;
    p_.id[i] = static_cast<std::int32_t>(i);
  }

  contact_.pair = pair_contact_model(scene);
  contact_.wall = wall_contact_model(scene);
  contact_.radius = R;
  contact_.dt = dt_;
  contact_.length = scene.pipe.length;
  contact_.width = scene.pipe.diameter;
  if (scene.wall_roughness > 0) {
    contact_.wall_roughness = scene.wall_roughness * std::numbers::pi / 180.0;
    contact_.roughness_seed = scene.particles.seed;
    p_.enable_rough_walls();
  }

  integ_.dt = dt_;
  integ_.inv_mass = 1.0 / mass_;
  integ_.inv_inertia = 1.0 / inertia_;
  integ_.gx = scene.gravity[0];
  integ_.gy = scene.gravity[1];
  integrator_ = select_integrator(scene.time.integrator, integ_.gx != 0.0 || integ_.gy != 0.0,
                                  scene.time.dashpot_velocity == DashpotVelocity::central);

  periodic_from_ = periodic_from(scene);
  if (scene.gas.enabled) {
    // Decision: before gas.start the gas is at rest and the particles
    // settle freely (the paper's settling stage): no gas stage runs.
    const GasGrid grid = gas_grid_of(scene);
    GasSettings gs = GasSettings::relaxed_for(scene.gas.algorithm);
    gs.density = scene.gas.density;
    gs.viscosity = scene.gas.viscosity;
    gs.inlet_velocity = scene.gas.velocity;
    gs.gravity[0] = scene.gravity[0];
    gs.gravity[1] = scene.gravity[1];
    gs.tolerance = scene.gas.tolerance;
    gs.max_iterations = scene.gas.max_iterations;
    gs.outer_correctors = scene.gas.outer_correctors;
    gs.time_scheme = scene.gas.time_scheme;
    gs.convection = scene.gas.convection;
    gas_ = std::make_unique<GasSolver>(grid, gs);
    CouplingParams cp;
    cp.gas_density = scene.gas.density;
    cp.gas_viscosity = scene.gas.viscosity;
    cp.radius = R;
    cp.particle_volume = std::numbers::pi * d * d * d / 6.0;
    cp.pressure_gradient_force = scene.gas.pressure_gradient_force;
    cp.drag = scene.gas.drag;
    cp.porosity = scene.gas.porosity;
    cp.drag_exchange = scene.gas.drag_exchange;
    cp.porosity_time = scene.gas.porosity_time;
    cp.drag_reaction = scene.gas.drag_reaction;
    cp.lift = scene.gas.lift;
    cp.porosity_3d = scene.gas.porosity_3d;
    coupling_ = std::make_unique<Coupling>(grid, cp);
    p_.enable_gas();
    if (scene.gas.lift.any()) p_.enable_lift();
    if (!scene.time.fluid_dt_auto) fluid_substeps_ = std::max(1L, std::lround(scene.time.fluid_dt / dt_));
  }
  configure_ends(periodic_from_ <= 0.0);
}

void Simulation::configure_ends(bool periodic) {
  periodic_ = periodic;
  const double d = scene_.particles.diameter;
  const double skin = scene_.gas.enabled ? neighbour_skin_conveyed : neighbour_skin_dry;
  neighbours_.configure(scene_.pipe.length, scene_.pipe.diameter, d, skin * d, periodic);
  if (contact_.wall_roughness > 0) neighbours_.set_wall_reach_beyond(element_rise(contact_.wall_roughness, d));
  build_plan();
  neighbours_.rebuild(p_);
}

void Simulation::checkpoint(StateArchive& a) {
  a.section("simulation");
  std::uint64_t n = p_.size();
  a.io(n);
  if (a.loading() && n != p_.size())
    throw CheckpointError("the checkpoint holds " + std::to_string(n) + " particles, the scene " +
                          std::to_string(p_.size()));
  a.io(steps_);
  bool periodic = periodic_, gas_on = gas_on_;
  a.io(periodic), a.io(gas_on);
  if (a.loading()) {
    gas_on_ = gas_on;
    if (periodic != periodic_) configure_ends(periodic);  // builds the plan; the list is read below
    else build_plan();
  }
  a.io(ran_);
  a.io(watch_.max_overlap_ratio), a.io(watch_.sliding_contact_steps), a.io(watch_.wall_impulse[0]);
  a.io(watch_.max_pair_overlap_ratio), a.io(watch_.max_wall_overlap_ratio);
  a.io(watch_.wall_impulse[1]), a.io(watch_.unstable), a.io(watch_.reason), a.io(watch_.unstable_time);
  a.io(fluid_substeps_), a.io(gas_speed_), a.io(gas_speed_before_), a.io(steps_since_fluid_);
  GasWatch& g = gas_watch_;
  a.io(g.fluid_steps), a.io(g.simple_iterations), a.io(g.max_simple_iterations), a.io(g.roundoff_steps);
  a.io(g.max_mass_residual), a.io(g.max_momentum_residual), a.io(g.max_continuity_ratio), a.io(g.max_cfl);
  a.io(g.wall_seconds), a.io(g.pressure_drop_integral), a.io(g.pressure_drop_square_integral), a.io(g.fluid_time);
  a.io(g.min_fluid_dt), a.io(g.max_fluid_dt);
  a.io(g.window_from), a.io(g.window_pressure_drop_integral), a.io(g.window_pressure_drop_square_integral);
  a.io(g.window_time), a.io(g.window_wall_impulse), a.io(g.window_wall_time);
  a.io(g.window_drag_to_particles), a.io(g.window_drag_over_porosity), a.io(g.window_drag_from_gas);
  a.io(g.window_solids_momentum_start), a.io(g.window_interior_drop_integral), a.io(g.interior_length);
  p_.checkpoint(a);
  neighbours_.checkpoint(a);
  bool has_gas = gas_ != nullptr;
  a.io(has_gas);
  if (a.loading() && has_gas != (gas_ != nullptr))
    throw CheckpointError(std::string("the checkpoint was written for a scene ") + (has_gas ? "with" : "without") +
                          " gas");
  if (gas_) {
    gas_->checkpoint(a);
    coupling_->checkpoint(a);
  }
}

void Simulation::set_threads(int n) {
  threads_ = std::max(1, n);
  contact_.threads = threads_;
  integ_.threads = threads_;
  neighbours_.set_threads(threads_);
  if (gas_) gas_->set_threads(threads_);
  if (coupling_) coupling_->set_threads(threads_);
}

void Simulation::build_plan() {
  plan_ = plan_step(scene_, contact_.pair, contact_.wall, periodic_, gas_on_);
  pair_kernel_ = select_pair_kernel(contact_.pair, plan_.pair, plan_.periodic);
  wall_kernel_ = select_wall_kernel(contact_.wall, plan_.wall, !plan_.periodic);
}

std::vector<std::string> Simulation::stages() const {
  std::vector<std::string> s;
  for (int k = 0; k < stage_count; ++k)
    if (ran_.test(k)) s.emplace_back(stage_name(static_cast<Stage>(k)));
  return s;
}

void Simulation::clear_forces() {
  const long n = static_cast<long>(p_.size());
  double* fx = p_.fx.data();
  double* fy = p_.fy.data();
  double* tq = p_.torque.data();
  parallel_blocks(threads_, n, [&](long lo, long hi) {
    std::fill(fx + lo, fx + hi, 0.0);
    std::fill(fy + lo, fy + hi, 0.0);
    std::fill(tq + lo, tq + hi, 0.0);
  });
  if (plan_.rolling) std::fill(p_.rolling_torque.begin(), p_.rolling_torque.end(), 0.0);
}

void Simulation::step() {
  // Switches happen at the first step at or after their time.
  if (!periodic_ && time() >= periodic_from_ - 0.5 * dt_) configure_ends(true);
  if (neighbours_.needs_rebuild(p_)) neighbours_.rebuild(p_);

  clear_forces();
  if (gas_ && !gas_on_ && time() >= scene_.gas.start - 0.5 * dt_) {
    gas_on_ = true;
    gas_->set_inlet_fraction(inlet_fraction_at(scene_.gas.start));
    gas_->start_uniform();
    steps_since_fluid_ = fluid_substeps_;
    build_plan();
  }
  ran_ |= plan_.stages;
  if (plan_.gas) {
    if (steps_since_fluid_ >= fluid_substeps_) fluid_step();
    if (watch_.unstable) return;
    const auto t0 = std::chrono::steady_clock::now();
    if (time() >= gas_watch_.window_from - 0.5 * dt_ && gas_watch_.window_wall_time == 0) {  // the window's first DEM step
      double py;
      momentum(gas_watch_.window_solids_momentum_start, py);
    }
    coupling_->apply_drag(p_, steps_since_fluid_ == 0);
    ++steps_since_fluid_;
    gas_watch_.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  ContactWatch cw;
  contact_.step = steps_;
  pair_kernel_(p_, neighbours_, contact_, cw);
  const double pair_overlap = cw.max_overlap;
  cw.max_overlap = 0;
  wall_kernel_(p_, neighbours_, contact_, cw);
  const double wall_overlap = cw.max_overlap;
  cw.max_overlap = std::max(pair_overlap, wall_overlap);
  if (plan_.rolling) apply_rolling_friction(p_, inertia_, dt_);
  integrator_(p_, integ_, steps_ == 0);
  if (plan_.periodic) wrap_periodic();
  ++steps_;

  const double ratio = cw.max_overlap / scene_.particles.diameter;
  watch_.max_overlap_ratio = std::max(watch_.max_overlap_ratio, ratio);
  const double d = scene_.particles.diameter;
  watch_.max_pair_overlap_ratio = std::max(watch_.max_pair_overlap_ratio, pair_overlap / d);
  watch_.max_wall_overlap_ratio = std::max(watch_.max_wall_overlap_ratio, wall_overlap / d);
  watch_.sliding_contact_steps += cw.sliding_contacts;
  watch_.wall_impulse[0] += cw.wall_fx * dt_;
  watch_.wall_impulse[1] += cw.wall_fy * dt_;
  if (plan_.gas && time() - dt_ >= gas_watch_.window_from - 0.5 * dt_) {  // the step just taken began in the window
    gas_watch_.window_wall_impulse += cw.wall_fx * dt_;
    gas_watch_.window_wall_time += dt_;
  }
  if (ratio > unstable_overlap_ratio) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "overlap of %.3g d exceeds %.2g d: the contact law cannot hold this step", ratio,
                  unstable_overlap_ratio);
    mark_unstable(buf);
  } else if (steps_ % state_check_interval == 0) {
    check_state();
  }
}

double Simulation::steady_pressure_drop_window() const {
  const GasWatch& g = gas_watch_;
  if (!gas_ || g.window_wall_time <= 0) return 0.0;
  double px, py;
  momentum(px, py);
  const double solids_force = (px - g.window_solids_momentum_start) / g.window_wall_time;  // N
  const double area = gas_->grid().ny * gas_->grid().h * gas_->grid().thickness;
  return g.window_pressure_drop_mean() - g.window_drag_weight(scene_.gas.pressure_gradient_force) * solids_force / area;
}

double Simulation::interior_pressure_gradient_window() const {
  const GasWatch& g = gas_watch_;
  if (!gas_ || g.window_time <= 0 || g.interior_length <= 0) return 0.0;
  return g.window_interior_drop_integral / g.window_time / g.interior_length;
}

// One fluid step (every fluid_dt once the gas flows): the porosity and
// the drag of this moment go to the gas (the porosity, with
// gas.porosity_time: end, that of the step's end; the drag, with
// gas.drag_reaction: conserved, with what the last step's sub-steps felt
// beyond what the gas took for them), the gas advances, and the particles
// sample the new field for the DEM sub-steps that follow.
void Simulation::fluid_step() {
  const auto t0 = std::chrono::steady_clock::now();
  if (scene_.time.fluid_dt_auto) fluid_substeps_ = adaptive_fluid_substeps();
  const double fluid_dt = static_cast<double>(fluid_substeps_) * dt_;
  GasWatch& g = gas_watch_;
  // The sub-steps since the last fluid step (none at the gas's start).
  const long past_substeps = g.fluid_steps == 0 ? 0 : steps_since_fluid_;
  const AxialDrag past = coupling_->settle_drag(p_, past_substeps, dt_, fluid_dt);
  if (time() - static_cast<double>(past_substeps) * dt_ >= g.window_from - 0.5 * dt_) {
    g.window_drag_to_particles += past.total;
    g.window_drag_over_porosity += past.over_porosity;
  }
  coupling_->update_porosity(p_, periodic_);
  coupling_->prepare_drag(p_, *gas_);
  coupling_->feed_gas(p_, *gas_, fluid_dt);
  gas_->set_inlet_fraction(inlet_fraction_at(time() + fluid_dt));  // at the step's end (implicit Euler)
  const GasStepReport r = gas_->step(fluid_dt);
  gas_speed_before_ = gas_speed_;
  gas_speed_ = r.max_cfl * scene_.gas.cell / fluid_dt;
  g.min_fluid_dt = g.fluid_steps == 0 ? fluid_dt : std::min(g.min_fluid_dt, fluid_dt);
  g.max_fluid_dt = std::max(g.max_fluid_dt, fluid_dt);
  ++g.fluid_steps;
  g.simple_iterations += r.iterations;
  g.max_simple_iterations = std::max(g.max_simple_iterations, r.iterations);
  g.roundoff_steps += r.at_roundoff;
  // A step that blew up has no residual, CFL or pressure to speak of: its
  // inf (NaN is dropped by std::max) would reach summary.json as null.
  if (r.finite) {
    g.max_mass_residual = std::max(g.max_mass_residual, r.mass_residual);
    g.max_momentum_residual = std::max(g.max_momentum_residual, r.momentum_residual);
    g.max_cfl = std::max(g.max_cfl, r.max_cfl);
    const double drop = gas_->pressure_drop();
    g.pressure_drop_integral += drop * fluid_dt;
    g.pressure_drop_square_integral += drop * drop * fluid_dt;
    g.fluid_time += fluid_dt;
    if (time() >= g.window_from - 0.5 * dt_) {
      g.window_pressure_drop_integral += drop * fluid_dt;
      g.window_pressure_drop_square_integral += drop * drop * fluid_dt;
      g.window_time += fluid_dt;
      g.window_drag_from_gas += gas_->drag_given_x() * fluid_dt;
      const int nx = gas_->grid().nx, from = nx / 4, to = (3 * nx) / 4;
      g.window_interior_drop_integral += gas_->pressure_drop(from, to) * fluid_dt;
      g.interior_length = (to - from) * gas_->grid().h;
    }
  }
  const double inflow = gas_->inflow_rate();
  if (inflow > 0) g.max_continuity_ratio = std::max(g.max_continuity_ratio, gas_->mass_imbalance() / inflow);
  char buf[200];
  if (!r.finite) {
    mark_unstable("non-finite gas velocity or pressure");
  } else if (!r.converged) {
    std::snprintf(buf, sizeof buf,
                  "the gas step (%s) did not converge in %d outer iterations (mass residual %.3g, momentum "
                  "residual %.3g, tolerance %.3g)",
                  std::string(name_of(gas_algorithm_names, scene_.gas.algorithm)).c_str(), r.iterations,
                  r.mass_residual, r.momentum_residual, scene_.gas.tolerance);
    mark_unstable(buf);
  } else if (r.max_cfl > max_fluid_cfl) {
    std::snprintf(buf, sizeof buf, "fluid CFL %.3g exceeds %.3g: lower %s", r.max_cfl, max_fluid_cfl,
                  scene_.time.fluid_dt_auto ? "time.fluid_cfl" : "time.fluid_dt (or use fluid_dt: auto)");
    mark_unstable(buf);
  }
  coupling_->record_gas_take(p_, *gas_);
  coupling_->sample_gas(p_, *gas_, periodic_);
  steps_since_fluid_ = 0;
  g.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

long cfl_fluid_substeps(const SceneParams& s, double speed) {
  const double longest = std::max(1.0, std::floor(s.output.every / s.time.dt * (1 + 1e-9)));
  const double n = speed > 0 ? std::floor(s.time.fluid_cfl * s.gas.cell / (speed * s.time.dt)) : longest;
  return static_cast<long>(std::clamp(n, 1.0, longest));
}

// fluid_dt: auto. The step that brings the CFL of the fastest gas to the
// target: the gas as the last step left it, or the inlet velocity if
// faster (the start-up, and a gas at rest that the inlet will set moving).
// A gas that sped up over the last step is taken to speed up as much again
// over this one (the start-up jet squeezing past a bed). The step may
// shrink at once but grows by at most max_fluid_growth per step, so a
// flow that accelerates within a step is not met with a step sized for
// the calm before it.
double Simulation::inlet_fraction_at(double t) const {
  const GasParams& g = scene_.gas;
  return g.ramp > 0 ? std::clamp((t - g.start) / g.ramp, 0.0, 1.0) : 1.0;
}

long Simulation::adaptive_fluid_substeps() const {
  const double growth = gas_speed_before_ > 0 ? std::max(1.0, gas_speed_ / gas_speed_before_) : 1.0;
  const long n = cfl_fluid_substeps(scene_, std::max(gas_speed_ * growth, scene_.gas.velocity));
  // The first step starts from uniform flow, whose jets past the bed form
  // within it: a quarter of the step the inlet velocity allows, grown from there.
  if (gas_watch_.fluid_steps == 0) return std::max(1L, n / 4);
  return std::min(n, std::max(1L, static_cast<long>(std::ceil(max_fluid_growth * fluid_substeps_))));
}

bool Simulation::advance_to(double t_end) {
  // Step counts, not summed times, decide when to stop: t = steps * dt.
  const long target = static_cast<long>(std::ceil(t_end / dt_ - 1e-9));
  while (steps_ < target && !watch_.unstable) step();
  if (!watch_.unstable) check_state();
  return !watch_.unstable;
}

void Simulation::wrap_periodic() {
  const double L = scene_.pipe.length;
  for (double& x : p_.x) {
    if (x >= L) x -= L;
    else if (x < 0.0) x += L;
  }
}

void Simulation::mark_unstable(const std::string& why) {
  if (watch_.unstable) return;
  watch_.unstable = true;
  watch_.reason = why;
  watch_.unstable_time = time();
}

void Simulation::check_state() {
  const double d = scene_.particles.diameter, L = scene_.pipe.length, D = scene_.pipe.diameter;
  const int n = static_cast<int>(p_.size());
  for (int i = 0; i < n; ++i) {
    const double sum = p_.x[i] + p_.y[i] + p_.vx[i] + p_.vy[i] + p_.omega[i];
    if (!std::isfinite(sum)) {
      mark_unstable("non-finite position or velocity of particle " + std::to_string(p_.id[i]));
      return;
    }
    // A centre a diameter beyond a wall has passed through it.
    if (p_.y[i] < -d || p_.y[i] > D + d || p_.x[i] < -d || p_.x[i] > L + d) {
      mark_unstable("particle " + std::to_string(p_.id[i]) + " left the pipe");
      return;
    }
  }
}

Velocity Simulation::velocity(std::size_t i) const {
  if (steps_ == 0) return {p_.vx[i], p_.vy[i], p_.omega[i]};  // v_0 as given
  return reported_velocity(p_, i, integ_);
}

std::vector<double> Simulation::porosity_field() const {
  if (!coupling_) return {};
  if (gas_on_) return coupling_->porosity();
  std::vector<double> solid, eps;
  coupling_->compute_porosity(p_, periodic_, solid, eps);
  return eps;
}

std::vector<ParticleView> Simulation::snapshot() const {
  std::vector<ParticleView> out(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Velocity v = velocity(i);
    out[p_.id[i]] = {p_.id[i], p_.x[i], p_.y[i], v.vx, v.vy, v.omega};
  }
  return out;
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Velocity v = velocity(i);
    e += 0.5 * mass_ * (v.vx * v.vx + v.vy * v.vy) + 0.5 * inertia_ * v.omega * v.omega;
  }
  return e;
}

void Simulation::momentum(double& px, double& py) const {
  px = py = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Velocity v = velocity(i);
    px += mass_ * v.vx;
    py += mass_ * v.vy;
  }
}

double Simulation::potential_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) e -= mass_ * (integ_.gx * p_.x[i] + integ_.gy * p_.y[i]);
  return e;
}

double Simulation::elastic_energy() const {
  const double R = contact_.radius, contact = 2 * R, L = scene_.pipe.length;
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (int k = neighbours_.first[i]; k < neighbours_.first[i + 1]; ++k) {
      const int j = neighbours_.partner[k];
      double dx = p_.x[j] - p_.x[i];
      if (periodic_) dx -= L * std::round(dx / L);
      const double dy = p_.y[j] - p_.y[i];
      const double r = std::hypot(dx, dy);
      if (r >= contact) continue;
      e += pneumap::elastic_energy(contact_.pair, contact - r, neighbours_.history[k]);
    }
    const double gaps[4] = {p_.y[i], scene_.pipe.diameter - p_.y[i], p_.x[i], L - p_.x[i]};
    for (int k = 0; k < (periodic_ ? 2 : 4); ++k) {
      const double delta = R - gaps[k];
      if (delta <= 0) continue;
      e += pneumap::elastic_energy(contact_.wall, delta, p_.wall_history[k][i]);
    }
  }
  return e;
}

}  // namespace pneumap
