#pragma once
// The validated parameters of one scene (docs/scene.md), in SI units.
//
// This is plain data: the engine reads it and never sees YAML or files.
// study/input/scene_file.cpp fills it from a scene file and resolves every `auto`
// before the engine is built, so nothing here is ever "auto".

#include <cstdint>
#include <string>
#include <vector>

#include "engine/coupling/drag_law.hpp"
#include "engine/coupling/drag_reaction.hpp"
#include "engine/coupling/lift.hpp"
#include "engine/coupling/porosity_3d.hpp"
#include "engine/coupling/porosity_kernel.hpp"
#include "engine/gas/gas_solver.hpp"

namespace pneumap {

enum class Orientation { vertical, horizontal };
enum class Ends { closed, periodic, closed_until_gas };
// What a contact block's `damping` number means (engine/contact/damping.hpp).
enum class DampingIs { ratio, coefficient, restitution, tsuji };
// The normal force law of a contact (engine/contact/): eqs. (3)-(6) as
// written, or Hertz-Mindlin.
enum class NormalModel { linear, hertz };
enum class Integrator { verlet, velocity_verlet };
// The velocity a contact's normal dashpot sees (engine/contact/dashpot_velocity.hpp).
enum class DashpotVelocity { central, drift };
enum class InitKind { block, random, poured, list, file };

// One contact law (eqs. 3-6 and 12): particle-particle or particle-wall.
// The fields a model does not use keep their defaults (the scene reader
// refuses them when given).
struct ContactLaw {
  NormalModel model = NormalModel::linear;
  double stiffness = 5.0e3;             // N/m, normal spring kappa_n (linear)
  double tangential_stiffness = 5.0e3;  // N/m, kappa_t (linear)
  double youngs_modulus = 1.0e9;        // Pa, E (hertz; under wall: the wall's material)
  double poisson_ratio = 0.3;           // nu (hertz)
  double damping = 0.35;                // what damping_is says it is
  DampingIs damping_is = DampingIs::ratio;
  double friction = 0.3;                // tan(phi), Coulomb
  double cohesion = 0.0;                // N, c: added to the Coulomb limit
  double rolling_friction = 0.0;        // m, mu_r (eq. 12)
  // m/s: the impact speed at which a law whose collision time depends on
  // speed (hertz) is timed for dt: auto, the stability limit and check
  // (resolved from auto by the scene reader).
  double reference_speed = 1.0;
};

// A particle's initial state, a row of `particles.list` or of a frames file.
struct ParticleInit {
  double x = 0, y = 0;    // m
  double vx = 0, vy = 0;  // m/s
  double omega = 0;       // rad/s, counter-clockwise positive
};

struct PipeParams {
  Orientation orientation = Orientation::horizontal;
  double length = 1.0;     // m, along x
  double diameter = 0.04;  // m, across y
  double thickness = 2.8e-3;  // m, pseudo-3D depth for volumes
  Ends ends = Ends::closed_until_gas;
};

struct ParticleParams {
  int count = 0;
  double diameter = 2.8e-3;  // m
  double density = 1123;     // kg/m^3
  InitKind init = InitKind::block;
  double spacing = 1.2;      // block lattice spacing, in diameters
  std::uint64_t seed = 1;
  // init: list or file: the particles, already read (count == list.size()).
  std::vector<ParticleInit> list;
  std::string file;          // init: file, the path it came from (for messages)
};

struct GasParams {
  bool enabled = false;      // false: the scene has no gas block at all
  double density = 1.205;    // kg/m^3
  double viscosity = 1.8e-5; // Pa s
  double velocity = 10.0;    // m/s, uniform inlet
  double start = 0.5;        // s
  // s: the inlet velocity rises linearly from 0 to `velocity` over this
  // long after `start`; 0: a step (the paper's: the gas is switched on).
  double ramp = 0;
  double cell = 4.0e-3;      // m
  DragLaw drag = DragLaw::di_felice;                     // engine/coupling/drag_law.hpp
  // smooth, not eq. 19's paper_3x3 (issue 29, README "Accuracy against run
  // time"): paper_3x3 moves a ninth of a particle's volume between cells
  // within one gas step as its centre crosses a face, the incompressible
  // gas answers with a pulse that sharpens as the step shortens, and the
  // paper's 30 m/s / 0.16 horizontal case keeps 0.10, 0.30, 0.34 and 0.43
  // of its solids in suspension at a CFL of 0.5, 0.25, 0.125 and 0.0625 (the
  // last one gas step per DEM step): no limit in the gas step. With the
  // smooth kernel the same case keeps 0.10 to 0.13 from a CFL of 0.5 to
  // 0.0625 (studies/convergence-gas-step-*.yaml).
  PorosityKernel porosity = PorosityKernel::smooth;     // engine/coupling/porosity_kernel.hpp
  DragExchange drag_exchange = DragExchange::cell;      // engine/coupling/porosity_kernel.hpp
  // gas.porosity_time: end, the particles moved on by v fluid_dt. At the
  // defaults (CFL 0.5, one pass) it takes the vertical plug's gap to the
  // tightly coupled step from -2.7 to -0.7 % in solids velocity and from
  // -6.1 to -1.9 % in pressure drop, and keeps the 30 m/s cases within
  // issue 29's suspension and velocity tolerances and the 10 m/s case
  // within its seeds' spread (studies/stationary-porosity-end-*.yaml,
  // README's gas-step section; the 30 m/s pressure gradients are not yet
  // within its 1 %).
  PorosityTime porosity_time = PorosityTime::end;
  // gas.drag_reaction (engine/coupling/drag_reaction.hpp). conserved: at
  // the defaults it takes the 30 m/s steady pressure drops from +2.8 and
  // +2.4 % of the tightly coupled step's to +1.8 and +1.4 %
  // (studies/steady-drop-*.yaml, README's gas-step section).
  DragReaction drag_reaction = DragReaction::conserved;
  Porosity3d porosity_3d = Porosity3d::slab;            // engine/coupling/porosity_3d.hpp
  bool pressure_gradient_force = false;
  // Beyond the paper (engine/coupling/lift.hpp): gas.lift's Magnus and
  // Saffman-Mei lift, and the fluid torque (gas.fluid_torque; auto: on
  // with Magnus lift, resolved by the scene reader).
  LiftModels lift;
  // A fluid step has converged when the scaled mass and momentum residuals
  // are below `tolerance` (engine/gas/gas_solver.hpp); one that has not
  // after max_iterations makes the run unstable. 1e-4: against 1e-6 it kept
  // every statistic of the reference cases within their seeds' spread
  // (vertical 14 m/s / 0.24 and horizontal 30 m/s / 0.16 with three seeds,
  // horizontal 10 m/s / 0.16 with six: within 0.7 SE, labels unchanged) for
  // a fifth less gas time (studies/convergence-gas-tolerance-*.yaml,
  // bench/README.md); 1e-3 moved the vertical plug share by 4 SE.
  double tolerance = 1e-4;
  int max_iterations = 500;
  // gas.outer_correctors: 0 (auto) iterates each step to the tolerance;
  // N >= 1 takes N outer iterations whatever the residuals
  // (GasSettings::outer_correctors). 1, Issa's non-iterative PISO: in the
  // stationary windows of the reference cases at the CFL default 0.5 it
  // keeps every statistic within the seeds' spread of the iterated step
  // and the 30 m/s cases within issue 29's suspension and velocity
  // tolerances of the tightly coupled step, for 0.77-0.84 of the iterated
  // step's run time
  // (studies/stationary-one-pass-*.yaml, README's gas-step section).
  int outer_correctors = 1;
  // The pressure-velocity coupling of an outer iteration (gas_solver.hpp).
  GasAlgorithm algorithm = GasAlgorithm::piso;
  // The gas's time derivatives and its convective face values
  // (engine/gas/gas_solver.hpp).
  GasTimeScheme time_scheme = GasTimeScheme::euler;
  GasConvection convection = GasConvection::upwind;
};

struct TimeParams {
  double duration = 2.0;     // s
  double dt = 0;             // s, DEM step (auto already resolved)
  bool dt_was_auto = true;   // for reporting only
  // dt: auto = the collision time / steps_per_collision (or the critical
  // dt if that is smaller). 20: the analytic impact errors stay under 1 %
  // from 20 steps (the central pair restitution 0.83 %; the tangential
  // impacts 1e-4 of their speed, tests/tangential_order_test.cpp), and with
  // the tangential terms second order both reference cases stay within
  // their seeds' spread of 100 steps down to 20 (the vertical plug's
  // velocity -0.2 %, the horizontal solids' 0.0 %, every share within a
  // standard error; at 15 the vertical plug share falls 12 % and two of
  // three labels are lost: studies/convergence-dem-step-*.yaml, three
  // seeds, 2026-12-22). Before the tangential terms were second order the
  // plug sped up as the step grew (+2.3 % at 20), and the default was 50.
  double steps_per_collision = 20.0;
  double fluid_dt = 1.0e-4;  // s, the fluid step when fixed
  // fluid_dt: auto: each fluid step is the whole number of DEM steps that
  // brings the gas CFL nearest fluid_cfl from below (Simulation::adaptive_fluid_substeps).
  // The default target, 0.5: the cheapest that keeps the paper's 30 m/s
  // horizontal cases (0.08 and 0.16) within 0.02 of the tightly coupled
  // suspension and 1 % of its solids velocity over their stationary
  // windows (6-8 s, studies/stationary-long-30-0{08,16}.yaml), with the
  // 10 m/s / 0.16 case within its seeds' spread (CFL 1 is 1.9 % fast
  // there: studies/convergence-gas-step-10-016.yaml); README, "The gas step".
  bool fluid_dt_auto = true;
  double fluid_cfl = 0.5;
  // A dt above the critical dt is refused unless this is set: then it runs,
  // and the engine's instability checks must stop it (stability studies).
  bool run_above_critical_dt = false;
  Integrator integrator = Integrator::verlet;
  bool contact_onset = true; // eq. (13)
  // central: the normal dashpot sees the estimate of v_n, second order in
  // dt; drift: v_{n-1/2}, first order (LAMMPS' reading).
  DashpotVelocity dashpot_velocity = DashpotVelocity::central;
};

struct OutputParams {
  double every = 0.01;       // s between recorded frames
  bool frames = true;
  bool gas = true;
  bool vtk = false;
  // s of simulated time between checkpoints (study/run/checkpoint_file.hpp);
  // 0: one only when the run is stopped (SIGTERM, Ctrl-C).
  double checkpoint = 0;
};

struct SceneParams {
  std::string name;
  PipeParams pipe;
  double gravity[2] = {0.0, -9.81};  // m/s^2, (gx, gy) resolved from orientation
  ParticleParams particles;
  ContactLaw contact;
  ContactLaw wall;
  // deg: wall.roughness, the standard deviation of the pipe walls' virtual
  // inclination per impact (engine/contact/wall_roughness.hpp); 0: smooth.
  double wall_roughness = 0;
  GasParams gas;
  TimeParams time;
  OutputParams output;
};

// Derived quantities every layer agrees on.
double particle_mass(const ParticleParams& p);     // rho*pi*d^3/6, kg
double particle_inertia(const ParticleParams& p);  // 2/5 m R^2, kg m^2
// alpha = particle volume / pipe volume / 0.65 with pseudo-3D volumes.
inline constexpr double max_packing_fraction = 0.65;
double loading_of_count(const SceneParams& s, int count);
int count_of_loading(const SceneParams& s, double loading);
// The gas grid of a scene with gas: square cells of gas.cell, as many as
// fit the pipe's length and diameter to the nearest whole number.
GasGrid gas_grid_of(const SceneParams& s);

}  // namespace pneumap
