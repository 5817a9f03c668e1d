#pragma once
// One DEM run: the particle state, the step built from the scene, and the
// stability watch.
//
// The step is a fixed list of stages chosen from what the scene enables
// (engine/step_plan.hpp): a scene without friction has no
// friction term and no contact history, one without rolling friction no
// rolling stage, and so on. stages() names what ran.
//
// Sample use:
//   Simulation sim(scene, place_particles(scene));
//   while (sim.time() < scene.time.duration && sim.advance_to(sim.time() + 0.01)) record(sim);
//   if (sim.watch().unstable) ...

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/contact/kernels.hpp"
#include "engine/coupling/coupling.hpp"
#include "engine/gas/gas_solver.hpp"
#include "integrators.hpp"
#include "neighbour_list.hpp"
#include "params.hpp"
#include "particles.hpp"
#include "step_plan.hpp"

namespace pneumap {

// What the gas phase did over the run (scenes with gas).
struct GasWatch {
  long fluid_steps = 0;
  long simple_iterations = 0;         // summed over the fluid steps
  int max_simple_iterations = 0;
  long roundoff_steps = 0;            // converged at the pressure forces' round-off (GasStepReport::at_roundoff)
  double max_mass_residual = 0;       // scaled, engine/gas/gas_solver.hpp
  double max_momentum_residual = 0;
  double max_continuity_ratio = 0;    // mass imbalance / inflow, after each step
  double max_cfl = 0;
  double wall_seconds = 0;            // spent in the gas stages
  // The pressure drop along the pipe (GasSolver::pressure_drop) after each
  // fluid step, integrated over the fluid steps' durations, for its mean
  // over an interval: one step's drop carries the incompressible response
  // to that step's porosity change and swings by far more than its mean.
  double pressure_drop_integral = 0;  // Pa s
  // Its square, integrated the same way, for the pressure noise: how far
  // one step's drop strays from the mean over the fluid steps since gas.start.
  double pressure_drop_square_integral = 0;  // Pa^2 s
  double fluid_time = 0;              // s, the fluid steps' durations summed
  double min_fluid_dt = 0, max_fluid_dt = 0;  // s
  // The same three over the fluid steps that start at or after
  // window_from (Simulation::set_pressure_window; the classification
  // window in a study): the flow as it is labelled, without the gas
  // start's blow through the settled bed, whose pressure (hundreds of kPa
  // for tens of ms at 30 m/s) outweighs a conveying drop of hundreds of Pa
  // in the means since gas.start.
  double window_from = 0;             // s
  double window_pressure_drop_integral = 0;         // Pa s
  double window_pressure_drop_square_integral = 0;  // Pa^2 s
  double window_time = 0;                           // s
  // The walls' impulse on the particles along the pipe axis (x) over the
  // DEM steps from window_from on, and their duration: the mean force the
  // pipe walls and the closed ends exert, which the momentum balance of
  // the column needs beside the drop (tests/gas_coupled_test.cpp): in a
  // vertical bed, drop = (weight - wall force) / A + the gas column, over
  // a window long against the bed's motion; in a horizontal pipe it is
  // the walls' friction on the solids, which the drag balances (with the
  // pressure-gradient force, minus it over A is the solids' share of the
  // drop; without it eps dP/dx balances the drag, and the drop is larger).
  double window_wall_impulse = 0;  // N s
  double window_wall_time = 0;     // s
  // The axial momentum the two phases exchange by drag over the window:
  // what the particles received over the DEM steps (and the same with
  // each particle's drag over the porosity its drag law sees), and what
  // the gas gave over its fluid steps (GasSolver::drag_given_x). The two
  // differ by what a fluid step's exchange leaves out: the particles'
  // change of velocity over its sub-steps, the gas's sampling, and the
  // inlet's half cell, whose drag no u equation takes (the inlet face's
  // velocity is fixed).
  double window_drag_to_particles = 0;      // N s
  double window_drag_over_porosity = 0;     // N s
  double window_drag_from_gas = 0;          // N s
  // The solids' axial momentum at the window's first DEM step.
  double window_solids_momentum_start = 0;  // kg m/s
  // The drop between the centres of the cell columns nearest a quarter
  // and three quarters of the pipe, away from its inlet's and outlet's
  // cells, over the window (Pa s), and their distance (m).
  double window_interior_drop_integral = 0;  // Pa s
  double interior_length = 0;                // m

  // The time means since gas.start (fluid steps of different lengths, with
  // fluid_dt: auto, weigh by their length).
  double pressure_drop_mean() const { return fluid_time > 0 ? pressure_drop_integral / fluid_time : 0.0; }
  // The standard deviation of the per-step drop over the fluid steps since
  // gas.start; max(0, .) guards the rounding of a noiseless run.
  double pressure_noise() const { return deviation(pressure_drop_integral, pressure_drop_square_integral, fluid_time); }
  // Over the window (window_from on).
  double window_pressure_drop_mean() const {
    return window_time > 0 ? window_pressure_drop_integral / window_time : 0.0;
  }
  double window_pressure_noise() const {
    return deviation(window_pressure_drop_integral, window_pressure_drop_square_integral, window_time);
  }
  double window_wall_force() const { return window_wall_time > 0 ? window_wall_impulse / window_wall_time : 0.0; }
  // The share of the particles' drag the gas did not give (0 for an
  // exchange that conserves momentum).
  double window_drag_imbalance() const {
    return window_drag_to_particles != 0 ? 1.0 - window_drag_from_gas / window_drag_to_particles : 0.0;
  }
  // The weight the drop gives a change of the drag on the solids: the
  // drag-weighted mean of 1 / eps when the gas's momentum carries
  // eps grad P (eq. 17), 1 when the particles take -V_p grad P themselves
  // and the gas grad P.
  double window_drag_weight(bool pressure_gradient_force) const {
    if (pressure_gradient_force || window_drag_to_particles == 0) return 1.0;
    return window_drag_over_porosity / window_drag_to_particles;
  }
  static double deviation(double integral, double square_integral, double time) {
    if (time <= 0) return 0.0;
    const double mean = integral / time;
    return std::sqrt(std::max(0.0, square_integral / time - mean * mean));
  }
};

// Beyond two cells per fluid step, the frozen gas field that the DEM
// sub-steps see lags the gas by more than the 3 x 3 porosity neighbourhood
// spans; the coupling no longer describes the flow.
inline constexpr double max_fluid_cfl = 2.0;

// fluid_dt: auto lets a fluid step be at most this much longer than the one before.
inline constexpr double max_fluid_growth = 1.2;

struct StabilityWatch {
  double max_overlap_ratio = 0;  // largest overlap / d seen so far
  double max_pair_overlap_ratio = 0, max_wall_overlap_ratio = 0;  // of which between particles, at a wall
  long sliding_contact_steps = 0;  // contact-steps at the Coulomb limit so far
  double wall_impulse[2] = {0, 0};  // N s, of the walls on the particles so far
  bool unstable = false;
  std::string reason;            // why, when unstable
  double unstable_time = 0;      // s
};

// A particle as the outside sees it, by id.
struct ParticleView {
  int id;
  double x, y, vx, vy, omega;
};

class Simulation {
 public:
  Simulation(const SceneParams& scene, const std::vector<ParticleInit>& particles);

  // Steps until time() >= t_end (at least one step when t_end > time()).
  // Returns false, and stops, when the run has gone unstable.
  bool advance_to(double t_end);
  void step();

  // The whole state between two steps, for a checkpoint
  // (engine/state_archive.hpp): the step count, which stages are on, the
  // watches, the particles with their integrator state and contact
  // history, the neighbour list, the gas and the coupling. A Simulation
  // built from the same scene and restored from it steps on exactly as the
  // one that wrote it. The wall roughness's draws need no state: they are
  // a hash of (seed, particle, wall, step).
  void checkpoint(StateArchive& a);

  // Runs each step's loops on n OpenMP threads (sim --threads; default 1).
  // Every sum is added in the one-thread order, so a run is the same to the
  // bit on any n.
  void set_threads(int n);
  // The pressure drop's window means start at t (GasWatch::window_from;
  // default 0, every fluid step).
  void set_pressure_window(double t) { gas_watch_.window_from = t; }
  int threads() const { return threads_; }

  double time() const { return static_cast<double>(steps_) * dt_; }
  long steps() const { return steps_; }
  double dt() const { return dt_; }
  std::size_t size() const { return p_.size(); }
  const StabilityWatch& watch() const { return watch_; }
  bool periodic() const { return periodic_; }

  // The physics terms and stages this run has executed, in step order.
  // (The stages of the plans that ran at least one step.)
  std::vector<std::string> stages() const;

  // Particles sorted by id.
  std::vector<ParticleView> snapshot() const;

  // Energies, J. The elastic energy counts the normal and tangential
  // springs of current contacts; potential energy is -m g.r.
  double kinetic_energy() const;
  // Total momentum of the particles, kg m/s.
  void momentum(double& px, double& py) const;
  double potential_energy() const;
  double elastic_energy() const;
  double total_energy() const { return kinetic_energy() + potential_energy() + elastic_energy(); }

  long neighbour_rebuilds() const { return neighbours_.rebuilds(); }
  std::size_t neighbour_pairs() const { return neighbours_.pair_count(); }

  // Direct state access for tests and the engine's own stages.
  const Particles& particles() const { return p_; }
  const StepPlan& plan() const { return plan_; }
  const ContactContext& contact() const { return contact_; }

  // The gas phase, null for scenes without gas; it flows from gas.start.
  const GasSolver* gas() const { return gas_.get(); }
  const Coupling* coupling() const { return coupling_.get(); }
  bool gas_flowing() const { return gas_on_; }
  // The cell porosity (eq. 19) of the particles as they are now.
  std::vector<double> porosity_field() const;
  const GasWatch& gas_watch() const { return gas_watch_; }
  // The window's mean pressure drop less what sped the solids up over it,
  // w (P_end - P_start) / (T A): the solids' axial momentum change over the
  // window's DEM steps over its duration and the cross-section, weighted
  // as the drop weighs the drag (GasWatch::window_drag_weight). A steady
  // flow's drop to the same expectation, without the swings of the whole
  // solids' speed that dominate a short window's mean (README, "The gas
  // step"). Pa; 0 before the window.
  double steady_pressure_drop_window() const;
  // The pressure gradient of the pipe's middle half over the window
  // (GasWatch::window_interior_drop_integral), Pa/m; 0 before the window.
  double interior_pressure_gradient_window() const;

 private:
  void configure_ends(bool periodic);
  void build_plan();
  void clear_forces();
  void check_state();
  void mark_unstable(const std::string& why);
  void wrap_periodic();
  void fluid_step();
  long adaptive_fluid_substeps() const;
  // gas.ramp: the share of gas.velocity the inlet blows at time t (1 without a ramp).
  double inlet_fraction_at(double t) const;
  Velocity velocity(std::size_t slot) const;  // at time(), second order

  SceneParams scene_;
  Particles p_;
  NeighbourList neighbours_;
  ContactContext contact_;
  IntegratorContext integ_;
  int threads_ = 1;
  PairKernel pair_kernel_ = nullptr;
  WallKernel wall_kernel_ = nullptr;
  IntegratorKernel integrator_ = nullptr;
  StepPlan plan_;
  std::bitset<stage_count> ran_;  // stages of every plan that ran a step
  bool periodic_ = false;
  double periodic_from_ = 0;  // s: when the ends open (infinity: never)
  double dt_ = 0;
  long steps_ = 0;
  double mass_ = 0, inertia_ = 0;
  StabilityWatch watch_;

  std::unique_ptr<GasSolver> gas_;
  std::unique_ptr<Coupling> coupling_;
  bool gas_on_ = false;
  long fluid_substeps_ = 1;       // DEM steps per fluid step (the current one, with fluid_dt: auto)
  double gas_speed_ = 0;          // m/s, the fastest gas after the last fluid step
  double gas_speed_before_ = 0;   // m/s, and after the one before
  long steps_since_fluid_ = 0;
  GasWatch gas_watch_;
};

// fluid_dt: auto: the DEM steps in a fluid step whose CFL at this gas speed
// is nearest fluid_cfl from below, at least one, and at most a frame
// interval (so a gas at rest is still stepped).
long cfl_fluid_substeps(const SceneParams& s, double speed);

// When a scene's ends become periodic: 0 for periodic, infinity for closed,
// gas.start for closed_until_gas with gas.
double periodic_from(const SceneParams& s);

}  // namespace pneumap
