#pragma once
// The gas phase: volume-averaged incompressible Navier-Stokes (eqs. 16-17)
// on a uniform staggered grid, solved with SIMPLE (Patankar 1980).
//
//   d(eps)/dt + div(eps u) = 0                                        (16)
//   d(rho eps u)/dt + div(rho eps u u) = -eps grad P + mu lap(eps u)
//                                        + rho eps g - F              (17)
//
// Upwind or limited linear convection (GasConvection), central
// diffusion, implicit Euler or BDF2 in time (GasTimeScheme), outer
// iterations until the mass and momentum residuals fall below a
// tolerance: SIMPLE's, or SIMPLE's with PISO's second pressure corrector
// in each (Issa 1986; GasAlgorithm).
//
// Grid: nx x ny square cells of side h over [0, length] x [0, width].
// Pressure, porosity and the interphase source live at cell centres
// (index i + nx j); u at the x-faces (i + (nx + 1) j, i = 0..nx: face i is
// at x = i h), v at the y-faces (i + nx j, j = 0..ny: face j at y = j h).
// u and v are the interstitial gas velocity.
//
// Boundaries (pipe): uniform inlet velocity at x = 0, fixed pressure 0 and
// zero-gradient velocity at x = length, no slip at y = 0 and y = width.
// (With gravity across the pipe the fixed outlet pressure is the gas's own
// hydrostatic profile, zero on the axis: see gas_solver.cpp.)
// The test-only cavity boundary closes all four sides with no slip and
// moves the wall y = width at lid_velocity (Ghia, Ghia & Shin 1982).
//
// The engine knows nothing of files; this class knows nothing of particles:
// the coupling (engine/coupling/coupling.hpp) writes porosity and drag and reads
// velocity and pressure.

#include <cmath>
#include <memory>
#include <vector>

#include "engine/state_archive.hpp"

namespace pneumap {

struct GasGrid {
  int nx = 0, ny = 0;
  double h = 0;          // m, cell side
  double thickness = 0;  // m, pseudo-3D depth of a cell (its volume is h^2 thickness)
  double length() const { return nx * h; }
  double width() const { return ny * h; }
  double cell_volume() const { return h * h * thickness; }
  int cell(int i, int j) const { return i + nx * j; }
  int u_face(int i, int j) const { return i + (nx + 1) * j; }
  int v_face(int i, int j) const { return i + nx * j; }
};

enum class GasBoundary { pipe, lid_driven_cavity };

// The pressure-velocity coupling of one outer iteration.
//   simple: one momentum solve, one pressure correction (Patankar 1980,
//     6.7), under-relaxed.
//   piso: the same, then PISO's second corrector (Issa 1986): the velocity
//     correction the first one left out, sum(a_nb u'_nb) / aP, is added and
//     a second pressure correction restores continuity. SIMPLE's error
//     within an iteration is that neglected term (a_nb / aP is the
//     convective CFL over 1 + CFL, about 0.2 in the pipe); with it the
//     residuals of a real run fall about tenfold an iteration, where
//     SIMPLE's fall four- to fivefold; unrelaxed.
// Both iterate to the same residuals (GasSettings::tolerance): the
// converged fields are the same discrete solution.
enum class GasAlgorithm { simple, piso };

// The time derivatives of eqs. (16) and (17), the same scheme in both.
//   euler: implicit Euler, (y^{n+1} - y^n) / dt: first order; it damps a
//     resolved fluctuation of frequency w by 1 / |1 + i w dt| a step.
//   bdf2: the second-order backward difference on the last three time
//     levels, for a step dt after one of dt_old (omega = dt / dt_old):
//       dy/dt = (c0 y^{n+1} + c1 y^n + c2 y^{n-1}) / dt,
//       c0 = (1 + 2 omega)/(1 + omega), c1 = -(1 + omega),
//       c2 = omega^2 / (1 + omega)
//     (Hairer & Wanner's variable-step BDF2; omega = 1: 3/2, -2, 1/2).
//     The first step after the gas starts has no y^{n-1} and is Euler's
//     (omega = 0 gives it). Second order, A-stable.
enum class GasTimeScheme { euler, bdf2 };

// The convective face value of the momentum equations (17).
//   upwind: the upstream node's value, first order (numerical diffusion
//     |F| h / 2 at a cell's face).
//   limited_linear: the linear (central) face value limited by van Leer's
//     harmonic limiter (1974), u_U + a b / (a + b) where a = u_U - u_UU and
//     b = u_D - u_U have one sign, u_U where they differ (an extremum):
//     second order where the field is smooth, bounded (TVD: no new
//     extrema) across steps. Taken by deferred correction: upwind in the
//     matrix, the limited part in the source at the iterate, so the outer
//     iterations converge to the limited scheme's discrete solution.
//     Within a cell of a boundary, where u_UU would lie beyond it, upwind.
enum class GasConvection { upwind, limited_linear };

struct GasSettings {
  double density = 1.205;     // kg/m^3
  double viscosity = 1.8e-5;  // Pa s
  double inlet_velocity = 0;  // m/s, pipe: uniform u at x = 0
  double lid_velocity = 0;    // m/s, cavity: u of the wall y = width
  double gravity[2] = {0, 0}; // m/s^2, the rho eps g term
  GasBoundary boundary = GasBoundary::pipe;
  // A fluid step has converged when both scaled residuals are below this:
  // mass, the largest cell imbalance of eq. (16) over the inflow rate;
  // momentum, the norm of the momentum equations' imbalance over that of
  // their convective flux (Patankar's normalisation). Exactly: the L1 sum
  // over every u and v control volume of |aP u_P - sum a_nb u_nb - b| of
  // the unrelaxed equations at the iterate (N per m of depth), over the
  // momentum that flows in, rho eps U^2 summed over the inlet faces
  // (cavity: rho U_lid^2 width). The momentum residual is that of the
  // iterate an iteration starts from, the mass residual that of the
  // velocities its momentum solve predicts, before the pressure
  // correction (which leaves continuity satisfied to round-off).
  // A step whose momentum residual stops above the tolerance at the
  // round-off of its pressure forces (GasSolver::pressure_roundoff) is
  // taken as converged: no iteration can go below it. Only where the gas
  // needs very high pressures (a long packed bed: GPa, where the tolerance
  // asks for more digits than a double holds); at the paper's pressures
  // (1e4 Pa) the floor is about 4e-10 of the inlet's momentum flux.
  // The solver's own default; a scene's is SceneParams' (1e-4, params.hpp).
  double tolerance = 1e-6;
  int max_iterations = 500;
  // Outer iterations a step takes whatever its residuals: 0 iterates
  // until the tolerance (above); N >= 1 takes N and stops, as OpenFOAM's
  // PIMPLE with nOuterCorrectors N (1 with piso: Issa's non-iterative
  // PISO, DPMFoam's default). See gas_solver.cpp, step 3. The solver's
  // own default iterates; a scene's is one pass (SceneParams, params.hpp).
  int outer_correctors = 0;
  GasAlgorithm algorithm = GasAlgorithm::piso;
  GasTimeScheme time_scheme = GasTimeScheme::euler;
  GasConvection convection = GasConvection::upwind;
  // Start each step (from the second) with a pressure correction of the
  // first iterate, before the first momentum solve (gas_solver.cpp, step
  // 1b). With particles the continuity source rho (eps - eps_old) h^2/dt
  // changes every step: eq. (19)'s kernel moves a ninth of a particle's
  // volume between columns as its centre crosses a face, and the
  // incompressible gas answers with a pressure pulse. The last step's
  // pressure then misses this step's pulses: traced in the paper's
  // vertical 24 m/s / 0.32 case, a step starts at momentum residuals of
  // 1e2-1e4 and mass residuals of 0.2-0.6, and PISO's iterations cut them
  // about thirtyfold each. The first momentum solve, given the old
  // pressure, moves the velocities the wrong way before the correction
  // puts them back; projecting the start first gives it a pressure that
  // already holds the new pulses. Measured (one seed, 0.2 s and 0.1 s of
  // gas): outer iterations a step 7.02 -> 5.63 there, 6.36 -> 5.14 in the
  // horizontal 30 m/s / 0.24 case; the bench's creeping bed, whose
  // porosity drifts smoothly, takes 4.08 either way. So it runs only where
  // the start's continuity imbalance is above 30 tolerances (gas_solver.cpp,
  // kPredictAbove): nearly every step of the paper's cases (99.4 % and
  // 99.96 % of horizontal 30 / 0.24's and vertical 24 / 0.32's), 3 % of
  // the bench's at 10 m/s and all of them at 30 m/s (7 iterations either
  // way). It changes where the iterations start, not where they
  // stop (the same tolerance).
  bool pressure_predictor = true;
  // Patankar's under-relaxation of u and v, and of the pressure correction.
  // Measured on the 250 x 10 pipe with a creeping bed at fluid_dt 1e-4
  // (bench/gas_step.cpp), iterations a step at 10 and 30 m/s: simple at
  // 0.85 / 0.8, 6.3 and 11 (the textbook steady pair 0.7 / 0.3 takes 18
  // and 27; 0.95 / 0.9, 5.1 at 10 m/s, slows to 30 at 30 m/s; unrelaxed,
  // 5.8 and 127); piso unrelaxed, 4.1 and 7 (0.85 / 0.8: 6.4 and 10.8).
  // A steady problem at large dt (the test cavity) wants a lighter
  // pressure: 0.9 / 0.1 there. relaxed_for() gives each algorithm's pair.
  double relax_velocity = 1.0;
  double relax_pressure = 1.0;
  static GasSettings relaxed_for(GasAlgorithm a) {
    GasSettings s;
    s.algorithm = a;
    s.relax_velocity = a == GasAlgorithm::simple ? 0.85 : 1.0;
    s.relax_pressure = a == GasAlgorithm::simple ? 0.8 : 1.0;
    return s;
  }
};

struct GasStepReport {
  int iterations = 0;
  bool converged = false;
  double mass_residual = 0;      // scaled, see GasSettings::tolerance
  double momentum_residual = 0;  // scaled
  double max_cfl = 0;            // max over faces of |u| dt / h
  bool finite = true;
  bool at_roundoff = false;      // converged at the pressure forces' round-off, above the tolerance
};

class GasSolver {
 public:
  GasSolver(const GasGrid& grid, const GasSettings& settings);
  ~GasSolver();
  GasSolver(GasSolver&&) noexcept;
  GasSolver& operator=(GasSolver&&) noexcept;

  // Advances the fields by one step of dt (GasTimeScheme) from the current
  // state, with the porosity and source now in porosity / drag_x / drag_y.
  // The porosities and velocities of the previous steps are remembered
  // for the time derivatives.
  GasStepReport step(double dt);

  // What the pressure forces' round-off leaves of the momentum residual
  // at the current p (N/m, unscaled): machine epsilon times the sum over
  // faces of arm (|p_P| + |p_nb|), each force being arm (p_P - p_nb) of
  // two values rounded to their own magnitude.
  double pressure_roundoff() const;

  // Uniform flow u = inlet velocity, v = 0, hydrostatic-free p = 0: the
  // state at gas.start.
  void start_uniform();

  // The fields, the last step's fields and equations, the start's and the
  // pressure correction's state, for a checkpoint. Reading factorises the
  // kept couplings again (the same arithmetic as when they were kept).
  void checkpoint(StateArchive& a);

  // The inlet blows at this fraction of settings().inlet_velocity from the
  // next step on (gas.ramp; 1 unless set). The residuals stay scaled by
  // the full inlet's flow, so a ramp's slow start is converged to the
  // same absolute residuals as the flow it ramps to.
  void set_inlet_fraction(double f) { inlet_fraction_ = f; }
  double inlet_velocity_now() const { return inlet_fraction_ * settings_.inlet_velocity; }

  // With n > 1, the u and v momentum equations are assembled and swept on
  // two threads at once, and the pressure solve runs its two chains on two
  // (sim --threads). The same arithmetic in the same order: the fields are
  // the same to the bit.
  void set_threads(int n);

  // The memory a solver of this grid takes, about (bytes): some 110
  // doubles a cell for the fields, their equations and the work arrays,
  // and the pressure correction's factorisation, a column's ny doubles
  // (rounded up to whole vector registers) a cell (gas_pressure.hpp).
  // Measured 2026-12-22 (peak RSS less the engine's own): 44 MB for
  // 1000 x 40 cells, 229 MB for 2000 x 80; this gives 47 and 239 MB.
  static double memory_bytes(const GasGrid& g) {
    const double cells = static_cast<double>(g.nx) * g.ny, column = std::ceil(g.ny / 8.0) * 8.0;
    return cells * 8.0 * (110.0 + column);
  }

  const GasGrid& grid() const { return grid_; }
  const GasSettings& settings() const { return settings_; }

  // Gas velocity at a point, bilinear from the staggered faces (walls and
  // inlet as their boundary values).
  void velocity_at(double x, double y, double& ux, double& uy) const;
  // Pressure gradient at a point (Pa/m), from the cell-centre pressures.
  void pressure_gradient_at(double x, double y, double& dpdx, double& dpdy) const;
  // Cell-centre velocity (the average of the cell's two faces in each
  // direction), for output.
  void cell_velocity(int i, int j, double& ux, double& uy) const;

  // Mean pressure of the first cell column less that of the last (Pa): the
  // drop along the pipe between those cell centres.
  double pressure_drop() const;
  // The same between the centres of cell columns `from` and `to` (Pa).
  double pressure_drop(int from, int to) const;
  // The axial drag the gas gave the particles over its last step (N):
  // the u equations' drag source F + K (u - u_old) (prepare_momentum),
  // summed over the faces' volumes. A fixed face (the inlet) takes none.
  double drag_given_x() const;
  // The change over the last step of the velocity a cell's drag source
  // meets in the momentum equations: the mean of its two u faces' and of
  // its two v faces' (a cell's source goes half to each; u_new - u_old).
  void cell_change(int cell, double& du, double& dv) const;

  // Discrete continuity imbalance of eq. (16) of the last step, largest
  // over the cells, in kg/s, and the inflow rate rho eps U width thickness.
  double mass_imbalance() const;
  double inflow_rate() const;

  // How many times the pressure correction has been factorised (a fluid
  // step keeps the last factorisation while its couplings hold).
  long factorisations() const;
  // How many fluid steps started from the last step's fields rather than
  // from their extrapolation (gas_solver.cpp, warm_start).
  long unextrapolated_starts() const;
  // Steps that began with the pressure predictor (GasSettings::pressure_predictor).
  long predicted_starts() const;

  // Fields. porosity, drag_x, drag_y are written by the coupling before
  // each step: drag is F of eq. (17), the force per unit volume (N/m^3)
  // that the gas exerts on the particles of a cell (eq. 18); the gas feels -F.
  std::vector<double> u, v, p;
  std::vector<double> porosity;
  std::vector<double> drag_x, drag_y;
  // Optional, for dense beds: dF/du of each cell's drag (N s/m^4), the sum
  // of its particles' drag coefficients (beta of eq. 7) over the cell
  // volume. With it the gas feels -(F + K (u - u_sampled)), u_sampled the
  // gas velocity at the start of the step that F was computed from: the
  // same force once the flow is steady, but implicit in u, so a step is
  // stable however dense the bed (drag left explicit needs
  // K dt / (rho eps) below about 1, which a packed bed at a few m/s of
  // slip exceeds at fluid_dt = 1e-4). Zero, the default: explicit drag.
  std::vector<double> drag_coefficient;

 private:
  GasGrid grid_;
  GasSettings settings_;
  int threads_ = 1;
  // Implementation state (coefficients, face porosities and fluxes, the
  // pressure-correction factorisation, solver work arrays): gas_solver.cpp.
  struct Work;
  std::vector<double> porosity_old_, u_old_, v_old_;
  // The level before those (BDF2): eps^{n-1}, u^{n-1}, v^{n-1}.
  std::vector<double> porosity_older_, u_older_, v_older_;
  bool have_porosity_old_ = false;
  long steps_since_start_ = 0;  // fluid steps since start_uniform()
  double last_dt_ = 0;
  double last_mass_imbalance_ = 0;
  double inlet_fraction_ = 1.0;  // set_inlet_fraction
  std::unique_ptr<Work> work_;

  bool extrapolates() const;
  void warm_start(double dt, bool extrapolate);
  // The weights c0, c1, c2 of the time derivative (GasTimeScheme) for a
  // step of dt.
  struct TimeWeights {
    double now, old, older;
  };
  TimeWeights time_weights(double dt) const;
  TimeWeights weights_{1, -1, 0};  // this step's
  void face_porosities();
  void limited_linear_u();
  void limited_linear_v();
  void prepare_momentum(double dt);
  void mass_fluxes();
  double assemble_u();
  double assemble_v();
  void refactor_pressure_correction(bool may_keep);
  double continuity_source(double dt);
  void correct();
  void neighbour_correction();
  double pressure_correction(double dt);
  void correct_from_source();
  double flux_scale() const;
  double momentum_scale() const;
};

}  // namespace pneumap
