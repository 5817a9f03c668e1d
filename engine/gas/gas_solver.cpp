// The gas phase, eqs. (16)-(17), by SIMPLE on the staggered grid of
// gas_solver.hpp (Patankar 1980, ch. 6). Finite volumes per unit depth:
// a cell is h x h, a face is h long; everything below is per metre of
// thickness until mass_imbalance() multiplies by it.
//
// One step:
//   1. the first iterate: the last two steps extrapolated in time;
//   1b. with pressure_predictor, where that iterate is far from this
//      step's continuity, its projection onto it (steps c and d below,
//      with the last step's factorisation) before the first momentum solve;
//   2. face porosities (the average of the two cells beside a face; a
//      boundary face takes its cell's), now and at the previous step, and
//      the terms of (17) that stay fixed through the step (diffusion,
//      transient, gravity, drag);
//   3. SIMPLE iterations until the scaled residuals are below tolerance:
//      a. mass fluxes rho eps_f u h through the cell faces,
//      b. u and v momentum equations completed with upwind convection and
//         pressure, under-relaxed, one line sweep each (a TDMA along every
//         row; the cavity adds one along every column, gas_lines.hpp),
//      c. the pressure correction p' that makes those velocities satisfy
//         continuity exactly, solved directly (gas_pressure.hpp),
//      d. u += d (p'_W - p'_E), p += relax_pressure p';
//      e. piso only: u += sum(a_nb u'_nb) / aP with the u' of d (the part
//         of the velocity correction SIMPLE leaves out), then c and d
//         again (Issa 1986's second corrector).
//      An iteration whose iterate already meets both tolerances when its
//      equations are assembled (b) ends there: its sweep and corrections
//      would only confirm the iterate.
// The velocities of 3d satisfy the discrete eq. (16) to round-off whatever
// the momentum residual, so mass_imbalance() checks the discretisation,
// not the convergence.

#include "engine/gas/gas_solver.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "engine/gas/gas_lines.hpp"
#include "engine/gas/gas_pressure.hpp"
#include "engine/gas/limited_linear.hpp"

namespace pneumap {

using gas_detail::FivePointSystem;
using gas_detail::PressureCorrection;

namespace {

// The pressure-correction matrix holds SIMPLE's d = eps h / aP of the
// momentum equations. aP changes little within a fluid step (the transient
// rho eps h^2/dt dominates it in the pipe), so the matrix is looked at the
// first iteration of a step and refreshed when a step runs long (16, 32,
// 64, ... iterations: a steady cavity).
bool refactor_at(int iteration) {
  return iteration == 0 || (iteration >= 16 && (iteration & (iteration - 1)) == 0);
}

// At a step's first iteration the last factorisation is kept while every
// coupling rho eps_f h d is within this fraction of the one it holds; the
// velocities are then corrected with the d that the kept coupling implies
// at today's eps_f, so continuity still holds exactly. Any d gives the
// same converged solution (p' is 0 there); d only sets how fast SIMPLE
// gets there, and SIMPLE's d is itself off by the neighbour share it
// neglects (a_nb / aP, about 20 % in the pipe): a d within 5 % of the
// current one costs no measurable iterations (bench/gas_step.cpp).
constexpr double kCouplingDrift = 0.05;

// A step still above the tolerance after this many outer iterations is
// checked against its round-off floor (pressure_roundoff); the steps of
// the paper's cases take 4 to 15.
constexpr int kRoundoffCheckFrom = 20;

// The pressure predictor (step 1b) runs where the start's continuity
// imbalance is above this many tolerances: an outer iteration cuts the
// residuals 20- to 30-fold, so a start within it converges as fast
// without the predictor's solve and assembly (about 8 % of a step).
constexpr double kPredictAbove = 30;

// How often the start is weighed (step 1): every this many steps, the
// verdict holding for the steps between.
constexpr int kStartReview = 8;

// Where a point falls between interpolation nodes: between node lo and
// lo + 1, at fraction t.
struct Bracket {
  int lo;
  double t;
};

// Nodes at the faces k h, k = 0..n (s = coordinate / h).
Bracket between_faces(double s, int n) {
  s = s > 0 ? std::min(s, static_cast<double>(n)) : 0.0;  // NaN too: a point nowhere reads the corner
  const int k = std::min(static_cast<int>(std::floor(s)), n - 1);
  return {k, s - k};
}

// Nodes at the cell centres (k + 1/2) h, k = 0..n-1, plus the two ends:
// node -1 is the boundary at 0, node n the boundary at n h.
Bracket between_centres(double s, int n) {
  if (!(s > 0.5)) return {-1, std::clamp(s / 0.5, 0.0, 1.0)};
  if (s >= n - 0.5) return {n - 1, std::clamp((s - (n - 0.5)) / 0.5, 0.0, 1.0)};
  const double k = std::floor(s - 0.5);
  return {static_cast<int>(k), s - 0.5 - k};
}

template <class Value>
double bilinear(Bracket bx, Bracket by, Value value) {
  const double a = value(bx.lo, by.lo), b = value(bx.lo + 1, by.lo);
  const double c = value(bx.lo, by.lo + 1), d = value(bx.lo + 1, by.lo + 1);
  return (1 - by.t) * ((1 - bx.t) * a + bx.t * b) + by.t * ((1 - bx.t) * c + bx.t * d);
}

}  // namespace

struct GasSolver::Work {
  explicit Work(const GasGrid& g) : pressure(g.nx, g.ny) {
    const std::size_t nu = static_cast<std::size_t>(g.nx + 1) * g.ny;
    const std::size_t nv = static_cast<std::size_t>(g.nx) * (g.ny + 1);
    const std::size_t nc = static_cast<std::size_t>(g.nx) * g.ny;
    for (auto* a : {&eps_u, &eps_u_old, &eps_u_older, &flux_u, &d_u, &u_prev, &du, &deferred_u}) a->assign(nu, 0.0);
    for (auto* a : {&eps_v, &eps_v_old, &eps_v_older, &flux_v, &d_v, &v_prev, &dv, &deferred_v}) a->assign(nv, 0.0);
    for (auto* a : {&mass_source, &p_corr, &p_prev}) a->assign(nc, 0.0);
    p_outlet.assign(g.ny, 0.0);
    zero_row.assign(g.nx + 1, 0.0);
    for (auto* m : {&mom_u, &still_u, &kept_u}) m->resize(g.nx + 1, g.ny);
    for (auto* m : {&mom_v, &still_v, &kept_v}) m->resize(g.nx, g.ny + 1);
  }
  std::vector<double> eps_u, eps_v, eps_u_old, eps_v_old;  // face porosity, now and last step
  std::vector<double> eps_u_older, eps_v_older;            // and the step before (bdf2)
  // limited_linear: each control volume's deferred convection, the limited
  // part of its net inflow at the iterate (N/m), a source in b.
  std::vector<double> deferred_u, deferred_v;
  std::vector<double> flux_u, flux_v;  // kg/(m s): rho eps_f u h through each face
  // The parts of the momentum equations that stay fixed through a step's
  // iterations: in aE..aS the diffusion, in aP the diffusion, the transient
  // and the implicit drag, in b the old time level, gravity and the drag.
  FivePointSystem still_u, still_v;
  std::vector<double> arm_u, arm_v;    // m: eps h, the pressure difference's lever
  FivePointSystem mom_u, mom_v;        // the whole under-relaxed equations
  // The equations of the fields as the last step left them, assembled to
  // weigh the extrapolated start against (step 1), kept for when they win.
  FivePointSystem kept_u, kept_v;
  std::vector<double> d_u, d_v;        // SIMPLE's u' = d (p'_W - p'_E), as factorised
  std::vector<double> p_outlet;        // Pa, the fixed pressure at x = length, per row
  std::vector<double> mass_source, p_corr;
  std::vector<double> zero_row;        // the missing neighbours of the first and last rows
  PressureCorrection pressure;
  std::vector<double> u_prev, v_prev, p_prev;  // the step before last, for the warm start
  std::vector<double> du, dv;          // the last velocity correction d (p'_W - p'_E)
  bool have_history = false;
  double last_cfl = 0;
  // The start's verdict (step 1): whether the extrapolation won the last
  // weighing, and the steps left until the next one.
  bool extrapolation_won = true;
  int steps_to_review = 0;
  bool factorised = false;   // the pressure correction holds a factorisation
  long factorisations = 0;
  long unextrapolated_starts = 0;  // steps that started from the last step's fields
  long predicted_starts = 0;       // steps whose start took the pressure predictor
};

GasSolver::GasSolver(const GasGrid& grid, const GasSettings& settings) : grid_(grid), settings_(settings) {
  if (grid.nx < 2 || grid.ny < 2 || !(grid.h > 0) || !(grid.thickness > 0))
    throw std::invalid_argument("gas grid: need nx, ny >= 2 and positive cell size and thickness");
  if (!(settings.density > 0) || !(settings.viscosity > 0))
    throw std::invalid_argument("gas: density and viscosity must be positive");
  if (!(settings.relax_velocity > 0 && settings.relax_velocity <= 1) ||
      !(settings.relax_pressure > 0 && settings.relax_pressure <= 1))
    throw std::invalid_argument("gas: relaxation factors must be in (0, 1]");
  const int nx = grid.nx, ny = grid.ny;
  const std::size_t nu = static_cast<std::size_t>(nx + 1) * ny;
  const std::size_t nv = static_cast<std::size_t>(nx) * (ny + 1);
  const std::size_t nc = static_cast<std::size_t>(nx) * ny;
  u.assign(nu, 0.0);
  v.assign(nv, 0.0);
  p.assign(nc, 0.0);
  porosity.assign(nc, 1.0);
  drag_x.assign(nc, 0.0);
  drag_y.assign(nc, 0.0);
  drag_coefficient.assign(nc, 0.0);
  porosity_old_.assign(nc, 1.0);
  porosity_older_.assign(nc, 1.0);
  u_old_.assign(nu, 0.0);
  v_old_.assign(nv, 0.0);
  u_older_.assign(nu, 0.0);
  v_older_.assign(nv, 0.0);
  work_ = std::make_unique<Work>(grid);
  work_->arm_u.assign(nu, 0.0);
  work_->arm_v.assign(nv, 0.0);
  // Decision: the outlet holds the hydrostatic pressure of the gas across
  // the pipe, p = rho g_y (y - width/2), zero on the axis (p = 0 exactly
  // when gravity is along the pipe). A uniform p = 0 across a horizontal
  // pipe would contradict -eps dP/dy + rho eps g_y = 0 and drive a
  // spurious circulation at the outlet.
  for (int j = 0; j < ny; ++j)
    work_->p_outlet[j] = settings.density * settings.gravity[1] * ((j + 0.5) * grid.h - 0.5 * grid.width());
  if (settings.boundary == GasBoundary::lid_driven_cavity) work_->pressure.pinned = 0;
}

GasSolver::~GasSolver() = default;
GasSolver::GasSolver(GasSolver&&) noexcept = default;
GasSolver& GasSolver::operator=(GasSolver&&) noexcept = default;

void GasSolver::checkpoint(StateArchive& a) {
  a.section("gas");
  a.io(u), a.io(v), a.io(p), a.io(porosity), a.io(drag_x), a.io(drag_y), a.io(drag_coefficient);
  a.io(porosity_old_), a.io(u_old_), a.io(v_old_), a.io(have_porosity_old_), a.io(last_dt_);
  a.io(porosity_older_), a.io(u_older_), a.io(v_older_), a.io(steps_since_start_);
  a.io(last_mass_imbalance_), a.io(inlet_fraction_);
  Work& w = *work_;
  for (auto* f : {&w.eps_u, &w.eps_v, &w.eps_u_old, &w.eps_v_old, &w.eps_u_older, &w.eps_v_older, &w.flux_u, &w.flux_v, &w.arm_u, &w.arm_v, &w.d_u,
                  &w.d_v, &w.p_outlet, &w.mass_source, &w.p_corr, &w.u_prev, &w.v_prev, &w.p_prev, &w.du, &w.dv})
    a.io(*f);
  for (FivePointSystem* m : {&w.still_u, &w.still_v, &w.mom_u, &w.mom_v, &w.kept_u, &w.kept_v}) {
    a.io(m->ni), a.io(m->nj);
    for (auto* c : {&m->aP, &m->aE, &m->aW, &m->aN, &m->aS, &m->b}) a.io(*c);
  }
  a.io(w.have_history), a.io(w.last_cfl), a.io(w.extrapolation_won), a.io(w.steps_to_review);
  a.io(w.factorised), a.io(w.factorisations), a.io(w.unextrapolated_starts), a.io(w.predicted_starts);
  PressureCorrection& pc = w.pressure;
  a.io(pc.a_east), a.io(pc.a_north), a.io(pc.a_fixed), a.io(pc.pinned);
  if (a.loading() && w.factorised) pc.factorize();
}

void GasSolver::start_uniform() {
  const double U = settings_.boundary == GasBoundary::pipe ? inlet_velocity_now() : 0.0;
  std::fill(u.begin(), u.end(), U);
  std::fill(v.begin(), v.end(), 0.0);
  std::fill(p.begin(), p.end(), 0.0);
  // The first step takes its own porosity as the previous one: the bed was
  // there before the gas started, it did not appear in one step.
  have_porosity_old_ = false;
  steps_since_start_ = 0;
  work_->have_history = false;
  work_->extrapolation_won = true;
  work_->steps_to_review = 0;
}

void GasSolver::set_threads(int n) {
  threads_ = n;
  work_->pressure.set_threads(n);
}

double GasSolver::pressure_roundoff() const {
  const Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  double sum = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i)
      sum += w.arm_u[su * j + i] * (std::abs(p[nx * j + i - 1]) + std::abs(p[nx * j + i]));
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      sum += w.arm_v[nx * j + i] * (std::abs(p[nx * (j - 1) + i]) + std::abs(p[nx * j + i]));
  return std::numeric_limits<double>::epsilon() * sum;
}

double GasSolver::flux_scale() const {
  // The mass residual is relative to what flows in (pipe) or what the lid
  // sweeps round (cavity); 1 kg/(m s) for a pipe at rest.
  const double s = settings_.boundary == GasBoundary::pipe
                       ? inflow_rate() / grid_.thickness
                       : settings_.density * std::abs(settings_.lid_velocity) * grid_.width();
  return s > 0 ? s : 1.0;
}

double GasSolver::momentum_scale() const {
  // The momentum residual is relative to the momentum that flows in per
  // second, rho eps U^2 over the inlet (Versteeg & Malalasekera 6.8:
  // normalise by the inlet flux), rho U_lid^2 width for the cavity.
  double s = 0;
  if (settings_.boundary == GasBoundary::pipe) {
    const double U = settings_.inlet_velocity;
    for (int j = 0; j < grid_.ny; ++j) s += settings_.density * porosity[grid_.cell(0, j)] * U * U * grid_.h;
  } else {
    s = settings_.density * settings_.lid_velocity * settings_.lid_velocity * grid_.width();
  }
  return s > 0 ? s : 1.0;
}

// The first iterate of a step: the last two steps extrapolated linearly in
// time. Where the fields drift smoothly with the bed (the bench's creeping
// bed) this start takes about two iterations off each step; where the
// particles' porosity jumps from cell to cell, the last step's fields
// carry that step's jumps and doubling them is worse than keeping them
// (step() then takes the fields as they are: whichever of the two has the
// smaller momentum residual, weighed every kStartReview steps; the
// unextrapolated start wins 91 % of the weighings in the paper's cases,
// the extrapolated one nearly all in the bench). Only while the steps resolve the motion
// (the last step's CFL at most 1): a step of many transit times is nearly
// a steady solve, and its fields are the better guess for the next.
bool GasSolver::extrapolates() const {
  const Work& w = *work_;
  return w.have_history && last_dt_ > 0 && w.last_cfl <= 1.0;
}

void GasSolver::warm_start(double dt, bool extrapolate) {
  Work& w = *work_;
  if (extrapolate) {
    const double r = dt / last_dt_;
    for (std::size_t f = 0; f < u.size(); ++f) u[f] += r * (u[f] - w.u_prev[f]);
    for (std::size_t f = 0; f < v.size(); ++f) v[f] += r * (v[f] - w.v_prev[f]);
    for (std::size_t c = 0; c < p.size(); ++c) {
      const double now = p[c];
      p[c] += r * (now - w.p_prev[c]);
      w.p_prev[c] = now;
    }
  } else {
    w.p_prev = p;
  }
  w.u_prev = u_old_;
  w.v_prev = v_old_;
  w.have_history = true;
}

void GasSolver::face_porosities() {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny;
  const int passes = settings_.time_scheme == GasTimeScheme::bdf2 ? 3 : 2;
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<double>& eps = pass == 0 ? porosity : pass == 1 ? porosity_old_ : porosity_older_;
    std::vector<double>& eu = pass == 0 ? w.eps_u : pass == 1 ? w.eps_u_old : w.eps_u_older;
    std::vector<double>& ev = pass == 0 ? w.eps_v : pass == 1 ? w.eps_v_old : w.eps_v_older;
    for (int j = 0; j < ny; ++j) {
      const double* row = eps.data() + nx * j;
      double* f = eu.data() + (nx + 1) * j;
      f[0] = row[0];
      for (int i = 1; i < nx; ++i) f[i] = 0.5 * (row[i - 1] + row[i]);
      f[nx] = row[nx - 1];
    }
    for (int i = 0; i < nx; ++i) {
      ev[i] = eps[i];
      ev[i + nx * ny] = eps[i + nx * (ny - 1)];
    }
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) ev[i + nx * j] = 0.5 * (eps[i + nx * (j - 1)] + eps[i + nx * j]);
  }
}

// The time derivative's weights for a step of dt after one of last_dt_
// (GasTimeScheme): BDF2's from the second step after the start, Euler's
// (omega = 0) before that and for euler.
GasSolver::TimeWeights GasSolver::time_weights(double dt) const {
  const bool second_order = settings_.time_scheme == GasTimeScheme::bdf2 && steps_since_start_ > 0 && last_dt_ > 0;
  const double omega = second_order ? dt / last_dt_ : 0.0;  // 0: Euler's weights
  return {(1 + 2 * omega) / (1 + omega), -(1 + omega), omega * omega / (1 + omega)};
}

// The terms of eq. (17) that do not change during a step's iterations.
//
// mu lap(eps u), central: a neighbour's coefficient is mu eps_nb, aP's
// share mu eps_P per face (the Laplacian acts on eps u, not on u). A wall
// h/2 away uses the quadratic through the wall value and the two nearest
// faces, d(eps u)/dn = (9 psi_P - psi_nb - 8 psi_wall) / (3h): exact for a
// parabola, where the one-sided (psi_P - psi_wall) / (h/2) would put
// Poiseuille's pressure gradient 2 % low at 10 cells across. The wall's
// eps is its cell's.
//
// d(rho eps u)/dt, implicit Euler with the previous step's eps: a0 u with
// a0 = rho eps_old h^2/dt in aP and a0 u_old in b. With continuity (16) in
// each cell, rho (eps u - eps_old u_old)/dt + div(rho eps u u) equals
// rho eps_old (u - u_old)/dt + div(rho eps u u) - u div(rho eps u) to the
// convective flux's interpolation, and the latter form (Patankar 5.9-5.10)
// keeps aP >= sum(a_nb) while the iterations have not yet reached
// continuity. BDF2 the same way: rho (c0 (eps u)^{n+1} + c1 (eps u)^n
// + c2 (eps u)^{n-1}) / dt less u^{n+1} times continuity's own
// rho (c0 eps^{n+1} + c1 eps^n + c2 eps^{n-1}) / dt leaves
//   rho (-c1 eps^n (u^{n+1} - u^n) - c2 eps^{n-1} (u^{n+1} - u^{n-1})) / dt:
// a_old = -c1 rho eps^n h^2/dt and a_older = -c2 rho eps^{n-1} h^2/dt in
// aP, a_old u^n + a_older u^{n-1} in b (a_older < 0; their sum is
// c0 rho eps h^2/dt at a steady eps, positive while eps^n / eps^{n-1}
// exceeds omega^2 / (1 + omega)^2, 0.30 at the largest growth of a step, 1.2).
//
// rho eps g and -F (the drag of eq. 18, the average of the two cells
// beside the face), with -K (u - u_sampled) implicit where given.
void GasSolver::prepare_momentum(double dt) {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const TimeWeights tw = weights_;
  const bool older = tw.older != 0.0;
  const double h = grid_.h, vol = h * h;
  const double rho = settings_.density, mu = settings_.viscosity;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  const double u_top = pipe ? 0.0 : settings_.lid_velocity;  // the wall y = width
  const double* zero = w.zero_row.data();  // the missing neighbours of the first and last rows (nx + 1 zeros)

  FivePointSystem& fixed_u = w.still_u;
  for (int j = 0; j < ny; ++j) {
    const int row = su * j;
    const bool north = j + 1 < ny, south = j > 0;  // else the wall y = width, y = 0
    const double* eu = w.eps_u.data() + row;
    const double* euN = north ? eu + su : zero;
    const double* euS = south ? eu - su : zero;
    const double *e_old = w.eps_u_old.data() + row, *e_older = w.eps_u_older.data() + row;
    const double *u0 = u_old_.data() + row, *u00 = u_older_.data() + row;
    const double *K_cells = drag_coefficient.data() + nx * j, *F_cells = drag_x.data() + nx * j;
    double *aP = fixed_u.aP.data() + row, *aE = fixed_u.aE.data() + row, *aW = fixed_u.aW.data() + row;
    double *aN = fixed_u.aN.data() + row, *aS = fixed_u.aS.data() + row, *b = fixed_u.b.data() + row;
    double* arm = w.arm_u.data() + row;
    // The CV of face i reaches from cell centre i - 1 (cw) to i (ce). At
    // the pipe outlet (i = nx) it reaches into a ghost cell that mirrors
    // the last one: zero-gradient u and v beyond x = length, no diffusive
    // flux through it, and the fixed pressure h/2 away.
    const auto face = [&](int i, bool outlet) __attribute__((always_inline)) {
      const int cw = i - 1, ce = outlet ? cw : i;
      const double eP = eu[i];
      const double e_east = outlet ? 0.0 : 1.0;  // the east face's diffusion, none at the outlet
      const double cE = e_east * (mu * (outlet ? 0.0 : eu[i + 1])), cW = mu * eu[i - 1];
      // North and south: a neighbour's mu eps_nb, or at a wall the
      // quadratic closure (the far face's third, thrice aP's share).
      const double cN = (north ? mu * euN[i] : 0.0) + (south ? 0.0 : mu * euN[i] / 3.0);
      const double cS = (north ? 0.0 : mu * euS[i] / 3.0) + (south ? mu * euS[i] : 0.0);
      const double diffusion = mu * eP + e_east * (mu * eP) + (north ? 1.0 : 3.0) * mu * eP + (south ? 1.0 : 3.0) * mu * eP;
      const double a_old = -tw.old * rho * e_old[i] * vol / dt;  // d(rho eps u)/dt
      const double a_older = older ? -tw.older * rho * e_older[i] * vol / dt : 0.0;
      const double K = 0.5 * (K_cells[cw] + K_cells[ce]) * vol;  // -K (u - u_sampled)
      aP[i] = diffusion + a_old + a_older + K;
      aE[i] = cE;
      aW[i] = cW;
      aN[i] = cN;
      aS[i] = cS;
      double bi = (north ? 0.0 : 8.0 / 3.0 * mu * eP * u_top) + (a_old + K) * u0[i];
      if (older) bi += a_older * u00[i];
      bi += rho * eP * settings_.gravity[0] * vol;
      bi -= 0.5 * (F_cells[cw] + F_cells[ce]) * vol;
      b[i] = bi;
      arm[i] = outlet ? 2.0 * eP * h : eP * h;
    };
    const auto fixed = [&](int i, double value) {  // the inlet u = U, or a cavity wall
      aP[i] = 1;
      aE[i] = aW[i] = aN[i] = aS[i] = 0;
      b[i] = value;
      arm[i] = 0;
    };
    fixed(0, pipe ? inlet_velocity_now() : 0.0);
#pragma omp simd
    for (int i = 1; i < nx; ++i) face(i, false);
    if (pipe)
      face(nx, true);
    else
      fixed(nx, 0.0);
  }

  FivePointSystem& fixed_v = w.still_v;
  for (int j = 0; j <= ny; ++j) {
    const int row = nx * j;
    double *aP = fixed_v.aP.data() + row, *aE = fixed_v.aE.data() + row, *aW = fixed_v.aW.data() + row;
    double *aN = fixed_v.aN.data() + row, *aS = fixed_v.aS.data() + row, *b = fixed_v.b.data() + row;
    double* arm = w.arm_v.data() + row;
    if (j == 0 || j == ny) {  // the walls y = 0, width
      for (int i = 0; i < nx; ++i) {
        aP[i] = 1;
        aE[i] = aW[i] = aN[i] = aS[i] = 0;
        b[i] = 0;
        arm[i] = 0;
      }
      continue;
    }
    const double* ev = w.eps_v.data() + row;
    const double *e_old = w.eps_v_old.data() + row, *e_older = w.eps_v_older.data() + row;
    const double *v0 = v_old_.data() + row, *v00 = v_older_.data() + row;
    const double* Ks = drag_coefficient.data() + nx * (j - 1);  // the cells below the row's faces
    const double* Kn = Ks + nx;                                 // and above
    const double* Fs = drag_y.data() + nx * (j - 1);
    const double* Fn = Fs + nx;
    // The walls x = 0 (the pipe inlet too: v = 0 there) and x = length
    // (cavity) with the quadratic closure; the pipe outlet carries none.
    const auto face = [&](int i, bool west_end, bool east_end) __attribute__((always_inline)) {
      const double eP = ev[i];
      const double aN_ = mu * ev[i + nx], aS_ = mu * ev[i - nx];
      const double vE = east_end ? 0.0 : ev[i + 1], vW = west_end ? 0.0 : ev[i - 1];
      const double wall_east = east_end && !pipe ? 1.0 : 0.0;
      const double cE = (east_end ? 0.0 : mu * vE) + (west_end ? mu * ev[i + 1] / 3.0 : 0.0);
      const double cW = (east_end && !pipe ? mu * ev[i - 1] / 3.0 : 0.0) + (west_end ? 0.0 : mu * vW);
      const double diffusion = 2.0 * mu * eP + (east_end ? wall_east * 3.0 : 1.0) * mu * eP + (west_end ? 3.0 : 1.0) * mu * eP;
      const double a_old = -tw.old * rho * e_old[i] * vol / dt;
      const double a_older = older ? -tw.older * rho * e_older[i] * vol / dt : 0.0;
      const double K = 0.5 * (Ks[i] + Kn[i]) * vol;
      aP[i] = diffusion + a_old + a_older + K;
      aE[i] = cE;
      aW[i] = cW;
      aN[i] = aN_;
      aS[i] = aS_;
      b[i] = (a_old + K) * v0[i] + (older ? a_older * v00[i] : 0.0) + rho * eP * settings_.gravity[1] * vol -
             0.5 * (Fs[i] + Fn[i]) * vol;
      arm[i] = eP * h;
    };
    face(0, true, false);
#pragma omp simd
    for (int i = 1; i < nx - 1; ++i) face(i, false, false);
    face(nx - 1, false, true);
  }
}

void GasSolver::mass_fluxes() {
  Work& w = *work_;
  const double rh = settings_.density * grid_.h;
  for (std::size_t f = 0; f < u.size(); ++f) w.flux_u[f] = rh * w.eps_u[f] * u[f];
  for (std::size_t f = 0; f < v.size(); ++f) w.flux_v[f] = rh * w.eps_v[f] * v[f];
}

namespace {

// Raw views of one row of a step's fixed terms (still) and of the whole
// equations being built (out). Distinct arrays: restrict lets the
// compiler vectorise the loops that fill them.
struct RowView {
  const double* __restrict sP;
  const double* __restrict sE;
  const double* __restrict sW;
  const double* __restrict sN;
  const double* __restrict sS;
  const double* __restrict sb;
  double* __restrict aP;
  double* __restrict aE;
  double* __restrict aW;
  double* __restrict aN;
  double* __restrict aS;
  double* __restrict b;
  RowView(const FivePointSystem& still, FivePointSystem& m, int offset)
      : sP(still.aP.data() + offset), sE(still.aE.data() + offset), sW(still.aW.data() + offset),
        sN(still.aN.data() + offset), sS(still.aS.data() + offset), sb(still.b.data() + offset),
        aP(m.aP.data() + offset), aE(m.aE.data() + offset), aW(m.aW.data() + offset), aN(m.aN.data() + offset),
        aS(m.aS.data() + offset), b(m.b.data() + offset) {}
};

// One control volume's equation (entry k of the row), completed with
// convection and pressure, checked against the current iterate and
// under-relaxed (Patankar 6.8-2: aP/alpha x = sum(a_nb x_nb) + b
// + (1 - alpha)/alpha aP x_prev). c*: upwind convection coefficients,
// max(inflow through that face, 0). Returns |residual| of the unrelaxed
// equation. With cross_in_b = 1 (the pipe, whose lines are solved along
// the rows only) b takes the N/S neighbours' terms at the iterate too,
// which the row sweep would otherwise add itself
// (FivePointSystem::sweep_rows); 0 leaves them to the sweeps. A factor,
// not a branch, so that the loops calling this stay vectorised.
inline double complete(const RowView& row, int k, double inv_alpha, double cross_in_b, double cE, double cW,
                       double cN, double cS, double pressure_force, double x, double xE, double xW, double xN,
                       double xS) {
  const double aE = row.sE[k] + cE, aW = row.sW[k] + cW;
  const double aN = row.sN[k] + cN, aS = row.sS[k] + cS;
  const double aP = row.sP[k] + cE + cW + cN + cS;
  const double b = row.sb[k] + pressure_force;
  const double r = aP * x - aE * xE - aW * xW - aN * xN - aS * xS - b;
  const double aPr = aP * inv_alpha;
  row.aP[k] = aPr;
  row.aE[k] = aE;
  row.aW[k] = aW;
  row.aN[k] = aN;
  row.aS[k] = aS;
  row.b[k] = b + (aPr - aP) * x + cross_in_b * (aN * xN + aS * xS);
  return std::abs(r);
}

}  // namespace

// limited_linear: the deferred convection of the u and v control volumes
// at the current iterate (limited_linear.hpp), with the CV faces' mass
// fluxes that assemble_u and assemble_v give upwind's coefficients.
void GasSolver::limited_linear_u() {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  const double* Fu = w.flux_u.data();
  const double* Fv = w.flux_v.data();
  gas_detail::limited_linear_sources(
      u.data(), su, ny, [&](int i, int j) { return 0.5 * (Fu[i + su * j] + Fu[i + 1 + su * j]); },
      [&](int i, int j) {
        const double* Fn = Fv + nx * (j + 1);  // the v faces between rows j and j + 1
        if (i == 0) return 0.0;                 // the inlet, or a cavity wall
        if (i == nx) return pipe ? Fn[nx - 1] : 0.0;
        return 0.5 * (Fn[i - 1] + Fn[i]);
      },
      w.deferred_u.data());
}

void GasSolver::limited_linear_v() {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double* Fu = w.flux_u.data();
  const double* Fv = w.flux_v.data();
  gas_detail::limited_linear_sources(
      v.data(), nx, ny + 1,
      [&](int i, int j) {
        if (j == 0 || j == ny) return 0.0;  // the walls
        return 0.5 * (Fu[i + 1 + su * (j - 1)] + Fu[i + 1 + su * j]);
      },
      [&](int i, int j) { return 0.5 * (Fv[i + nx * j] + Fv[i + nx * (j + 1)]); }, w.deferred_v.data());
}

// The x-momentum equation (17) on the control volume of each u face, from
// cell centre i-1 to cell centre i. Returns the L1 residual of the
// unrelaxed equations at the current u (N/m).
//
// div(rho eps u u), first-order upwind: the CV's mass fluxes are the
// averages of its two cells' face fluxes, so that they satisfy those
// cells' continuity. -eps dP/dx: arm (p_W - p_E), arm = eps h.
double GasSolver::assemble_u() {
  Work& w = *work_;
  const FivePointSystem& st = w.still_u;
  FivePointSystem& m = w.mom_u;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double inv_alpha = 1.0 / settings_.relax_velocity;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  if (settings_.convection == GasConvection::limited_linear) limited_linear_u();  // else deferred_u stays 0
  double residual = 0;
  for (int j = 0; j < ny; ++j) {
    const RowView row(st, m, su * j);
    const double* deferred = w.deferred_u.data() + su * j;
    const double* Fu = w.flux_u.data() + su * j;        // this row's u faces
    const double* Fn = w.flux_v.data() + nx * (j + 1);  // the v faces above its cells
    const double* Fs = w.flux_v.data() + nx * j;        // and below
    const double* arm = w.arm_u.data() + su * j;
    const double* pr = p.data() + nx * j;
    const double* ur = u.data() + su * j;
    const double* uN = j + 1 < ny ? ur + su : w.zero_row.data();  // no neighbour: its coefficient is 0
    const double* uS = j > 0 ? ur - su : w.zero_row.data();
    for (int k : {0, nx}) {  // the fixed faces keep their rows from prepare_momentum
      if (k == nx && pipe) continue;
      row.aP[k] = row.sP[k];
      row.aE[k] = row.aW[k] = row.aN[k] = row.aS[k] = 0;
      row.b[k] = row.sb[k];
    }
    double row_residual = 0;
#pragma omp simd reduction(+ : row_residual)
    for (int i = 1; i < nx; ++i) {
      const double Fe = 0.5 * (Fu[i] + Fu[i + 1]), Fw = 0.5 * (Fu[i - 1] + Fu[i]);
      const double Fnf = 0.5 * (Fn[i - 1] + Fn[i]), Fsf = 0.5 * (Fs[i - 1] + Fs[i]);
      row_residual += complete(row, i, inv_alpha, pipe ? 1.0 : 0.0, std::max(-Fe, 0.0), std::max(Fw, 0.0), std::max(-Fnf, 0.0),
                           std::max(Fsf, 0.0), arm[i] * (pr[i - 1] - pr[i]) + deferred[i], ur[i], ur[i + 1], ur[i - 1], uN[i],
                           uS[i]);
    }
    residual += row_residual;
    if (pipe) {  // the outlet face: the ghost cell's u is u_P, no east coefficient
      const int i = nx;
      const double Fw = 0.5 * (Fu[i - 1] + Fu[i]);
      residual += complete(row, i, inv_alpha, pipe ? 1.0 : 0.0, 0.0, std::max(Fw, 0.0), std::max(-Fn[nx - 1], 0.0),
                           std::max(Fs[nx - 1], 0.0), arm[i] * (pr[nx - 1] - w.p_outlet[j]) + deferred[i], ur[i], 0.0, ur[i - 1],
                           uN[i], uS[i]);
    }
  }
  return residual;
}

// The y-momentum equation (17) on the control volume of each v face, from
// cell centre j-1 to cell centre j. Returns the L1 residual (N/m).
// At x = 0 the inflow (pipe) brings v = 0 in, so its upwind coefficient
// stays in aP with no neighbour; at the pipe outlet the ghost v is v_P.
double GasSolver::assemble_v() {
  Work& w = *work_;
  const FivePointSystem& st = w.still_v;
  FivePointSystem& m = w.mom_v;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double inv_alpha = 1.0 / settings_.relax_velocity;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  if (settings_.convection == GasConvection::limited_linear) limited_linear_v();  // else deferred_v stays 0
  double residual = 0;
  for (int j : {0, ny}) {  // the walls keep v = 0
    const RowView row(st, m, nx * j);
    for (int i = 0; i < nx; ++i) {
      row.aP[i] = 1;
      row.aE[i] = row.aW[i] = row.aN[i] = row.aS[i] = 0;
      row.b[i] = 0;
    }
  }
  for (int j = 1; j < ny; ++j) {
    const RowView row(st, m, nx * j);
    const double* Fv = w.flux_v.data() + nx * j;                // this row's v faces
    const double* Fe_lo = w.flux_u.data() + su * (j - 1) + 1;  // east faces of the cells below
    const double* Fe_hi = w.flux_u.data() + su * j + 1;        // and above
    const double* arm = w.arm_v.data() + nx * j;
    const double* ps = p.data() + nx * (j - 1);
    const double* pn = p.data() + nx * j;
    const double* vr = v.data() + nx * j;
    const double* deferred = w.deferred_v.data() + nx * j;
    auto face = [&](int i, double cE, double vE, double vW) {
      const double Fnf = 0.5 * (Fv[i] + Fv[i + nx]), Fsf = 0.5 * (Fv[i - nx] + Fv[i]);
      const double Fw = 0.5 * (Fe_lo[i - 1] + Fe_hi[i - 1]);
      return complete(row, i, inv_alpha, pipe ? 1.0 : 0.0, cE, std::max(Fw, 0.0), std::max(-Fnf, 0.0), std::max(Fsf, 0.0),
                      arm[i] * (ps[i] - pn[i]) + deferred[i], vr[i], vE, vW, vr[i + nx], vr[i - nx]);
    };
    double row_residual = 0;
#pragma omp simd reduction(+ : row_residual)
    for (int i = 1; i < nx - 1; ++i) {
      const double Fe = 0.5 * (Fe_lo[i] + Fe_hi[i]);
      row_residual += face(i, std::max(-Fe, 0.0), vr[i + 1], vr[i - 1]);
    }
    residual += row_residual;
    // x = 0: the boundary's v is 0, so the inflow's upwind coefficient
    // stays in aP only.
    residual += face(0, std::max(-0.5 * (Fe_lo[0] + Fe_hi[0]), 0.0), vr[1], 0.0);
    row.aW[0] = 0;
    // x = length: the pipe's ghost v is v_P (no coefficient); the cavity's
    // wall carries no flux.
    const int e = nx - 1;
    residual += face(e, pipe ? 0.0 : std::max(-0.5 * (Fe_lo[e] + Fe_hi[e]), 0.0), 0.0, vr[e - 1]);
    row.aE[e] = 0;
  }
  return residual;
}

// The couplings of the pressure-correction equation: a face passes
// rho eps_f h d (p'_P - p'_nb) of mass for a pressure-correction jump.
// Cell c's east coupling is that of u face (i + 1, j) (the outlet's is
// a_fixed), its north one that of v face (i, j + 1).
void GasSolver::refactor_pressure_correction(bool may_keep) {
  Work& w = *work_;
  PressureCorrection& pc = w.pressure;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double h = grid_.h, rh = settings_.density * h;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  for (int j = 0; j < ny; ++j) {
    const int row = su * j;
    const double *eps_f = w.eps_u.data() + row, *aP = w.mom_u.aP.data() + row;
    double* d = w.d_u.data() + row;
#pragma omp simd
    for (int i = 1; i < nx; ++i) d[i] = eps_f[i] * h / aP[i];
    if (pipe) d[nx] = eps_f[nx] * (2.0 * h) / aP[nx];  // outlet: p fixed h/2 away
  }
  for (int j = 1; j < ny; ++j) {
    const int row = nx * j;
    const double *eps_f = w.eps_v.data() + row, *aP = w.mom_v.aP.data() + row;
    double* d = w.d_v.data() + row;
#pragma omp simd
    for (int i = 0; i < nx; ++i) d[i] = eps_f[i] * h / aP[i];
  }
  // Each coupling of the matrix (0 where the cell has none) and the face
  // whose d it holds: cell c = i + nx j's east one, that of u face
  // (i + 1, j) (a_fixed at the pipe's outlet, p' = 0 beyond), and its
  // north one, that of v face (i, j + 1). visit(held, d, eps_f) runs over
  // each row's links in turn, in loops the compiler can vectorise.
  const auto links = [&](auto&& visit) __attribute__((always_inline)) {
    for (int j = 0; j < ny; ++j) {
      const int row = nx * j, faces = su * j + 1;  // u face (i + 1, j) is faces + i
      visit(pc.a_east.data() + row, w.d_u.data() + faces, w.eps_u.data() + faces, nx - 1);
      if (pipe) visit(pc.a_fixed.data() + row + nx - 1, w.d_u.data() + faces + nx - 1, w.eps_u.data() + faces + nx - 1, 1);
      if (j + 1 < ny) visit(pc.a_north.data() + row, w.d_v.data() + row + nx, w.eps_v.data() + row + nx, nx);
    }
  };
  bool keep = may_keep && w.factorised && pc.ok();
  if (keep) {
    double drifted = 0;  // how many couplings have drifted beyond kCouplingDrift
    links([&](double* held, const double* d, const double* eps_f, int n) {
#pragma omp simd reduction(+ : drifted)
      for (int k = 0; k < n; ++k) drifted += std::abs(rh * eps_f[k] * d[k] - held[k]) <= kCouplingDrift * held[k] ? 0.0 : 1.0;
    });
    keep = drifted == 0;
  }
  if (keep) {  // the d of the kept couplings at today's face porosities
    links([&](const double* held, double* d, const double* eps_f, int n) {
#pragma omp simd
      for (int k = 0; k < n; ++k) d[k] = held[k] / (rh * eps_f[k]);
    });
    return;
  }
  std::fill(pc.a_east.begin(), pc.a_east.end(), 0.0);
  std::fill(pc.a_north.begin(), pc.a_north.end(), 0.0);
  std::fill(pc.a_fixed.begin(), pc.a_fixed.end(), 0.0);
  links([&](double* held, const double* d, const double* eps_f, int n) {
#pragma omp simd
    for (int k = 0; k < n; ++k) held[k] = rh * eps_f[k] * d[k];
  });
  pc.factorize();
  w.factorised = true;
  ++w.factorisations;
}

// Eq. (16) times rho over each cell, with the current fluxes:
//   rho (eps - eps_old) h^2 / dt + sum over the faces of the outward flux
// (bdf2: rho (c0 eps + c1 eps_old + c2 eps_older) h^2 / dt).
// Stores minus it, the source of the pressure correction; returns the
// largest |imbalance| (kg/(m s)).
double GasSolver::continuity_source(double dt) {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double storage = settings_.density * grid_.h * grid_.h / dt;
  const TimeWeights tw = weights_;
  const double c0 = tw.now, c1 = tw.old, c2 = tw.older;
  double largest = 0;
  for (int j = 0; j < ny; ++j) {
    const double* eps = porosity.data() + nx * j;
    const double* eps_old = porosity_old_.data() + nx * j;
    const double* eps_older = porosity_older_.data() + nx * j;
    const double* Fu = w.flux_u.data() + su * j;  // face i is the cell's west, i + 1 its east
    const double* Fs = w.flux_v.data() + nx * j;  // and the v faces below
    const double* Fn = Fs + nx;                   // and above
    double* source = w.mass_source.data() + nx * j;
#pragma omp simd reduction(max : largest)
    for (int i = 0; i < nx; ++i) {
      const double imbalance =
          storage * (c0 * eps[i] + c1 * eps_old[i] + c2 * eps_older[i]) + Fu[i + 1] - Fu[i] + Fn[i] - Fs[i];
      source[i] = -imbalance;
      largest = std::max(largest, std::abs(imbalance));
    }
  }
  return largest;
}

// SIMPLE's correction: u += d (p'_W - p'_E) makes the fluxes satisfy the
// cells' continuity exactly; the pressure takes relax_pressure of p'.
void GasSolver::correct() {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  for (int j = 0; j < ny; ++j) {
    const double* pc = w.p_corr.data() + nx * j;  // p' of the row's cells: face i has cell i-1 west, i east
    const double* d = w.d_u.data() + su * j;
    double* __restrict du = w.du.data() + su * j;  // the fixed faces' entries stay 0
    double* __restrict ur = u.data() + su * j;
    for (int i = 1; i < nx; ++i) {
      du[i] = d[i] * (pc[i - 1] - pc[i]);
      ur[i] += du[i];
    }
    if (pipe) {  // p' = 0 beyond the outlet
      du[nx] = d[nx] * pc[nx - 1];
      ur[nx] += du[nx];
    }
  }
  for (int j = 1; j < ny; ++j) {
    const double* ps = w.p_corr.data() + nx * (j - 1);  // the cells below the row's v faces
    const double* pn = ps + nx;                         // and above
    const double* d = w.d_v.data() + nx * j;
    double* __restrict dv = w.dv.data() + nx * j;
    double* __restrict vr = v.data() + nx * j;
    for (int i = 0; i < nx; ++i) {
      dv[i] = d[i] * (ps[i] - pn[i]);
      vr[i] += dv[i];
    }
  }
  const double ap = settings_.relax_pressure;
  const double* pc = w.p_corr.data();
  for (std::size_t c = 0; c < p.size(); ++c) p[c] += ap * pc[c];
}

namespace {

// One row of a 5-point system's coefficients, from entry `offset` on.
struct CoefficientRow {
  const double *aP, *aE, *aW, *aN, *aS;
  CoefficientRow(const FivePointSystem& m, int offset)
      : aP(m.aP.data() + offset), aE(m.aE.data() + offset), aW(m.aW.data() + offset), aN(m.aN.data() + offset),
        aS(m.aS.data() + offset) {}
};

}  // namespace

// PISO's second corrector, its first half: the velocity correction u' of
// the last pressure correction moves each face's neighbours too, and the
// momentum equations say by how much it moves the face itself:
// u'_P = (sum(a_nb u'_nb) + arm (p'_W - p'_E)) / aP. SIMPLE keeps only the
// pressure term; this adds the rest, with the coefficients of the
// momentum solve (a fixed face has none, and its u' is 0).
void GasSolver::neighbour_correction() {
  Work& w = *work_;
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double* du = w.du.data();
  for (int j = 0; j < ny; ++j) {
    const int row = su * j;
    const auto [aP, aE, aW, aN, aS] = CoefficientRow(w.mom_u, row);
    const double* d = du + row;
    const double* dN = j + 1 < ny ? d + su : w.zero_row.data();  // no neighbour: its coefficient is 0
    const double* dS = j > 0 ? d - su : w.zero_row.data();
    double* ur = u.data() + row;
    for (int i = 1; i < nx; ++i)
      ur[i] += (aE[i] * d[i + 1] + aW[i] * d[i - 1] + aN[i] * dN[i] + aS[i] * dS[i]) / aP[i];
    // The last face: the pipe outlet has no east neighbour; a cavity wall
    // has no coefficients at all.
    ur[nx] += (aW[nx] * d[nx - 1] + aN[nx] * dN[nx] + aS[nx] * dS[nx]) / aP[nx];
  }
  const double* dv = w.dv.data();
  for (int j = 1; j < ny; ++j) {
    const int row = nx * j;
    const auto [aP, aE, aW, aN, aS] = CoefficientRow(w.mom_v, row);
    const double* d = dv + row;
    double* __restrict vr = v.data() + row;
    // The first and last faces of the row have no west and no east
    // neighbour; the ones between, in a loop without branches.
    const auto face = [&](int i, double east, double west) __attribute__((always_inline)) {
      vr[i] += (east + west + aN[i] * d[i + nx] + aS[i] * d[i - nx]) / aP[i];
    };
    face(0, aE[0] * d[1], 0.0);
#pragma omp simd
    for (int i = 1; i < nx - 1; ++i) face(i, aE[i] * d[i + 1], aW[i] * d[i - 1]);
    face(nx - 1, 0.0, aW[nx - 1] * d[nx - 2]);
  }
}

// Steps c and d: the pressure correction that makes the current
// velocities satisfy continuity, and the correction itself, from the mass
// fluxes of those velocities (mass_fluxes() since they last changed).
// Returns the largest cell imbalance before it (continuity_source).
double GasSolver::pressure_correction(double dt) {
  const double imbalance = continuity_source(dt);
  correct_from_source();
  return imbalance;
}

// Step c's solve and step d, from the source continuity_source() left.
void GasSolver::correct_from_source() {
  Work& w = *work_;
  w.pressure.solve(w.mass_source, w.p_corr);
  correct();
}

GasStepReport GasSolver::step(double dt) {
  Work& w = *work_;
  if (!have_porosity_old_) {
    porosity_old_ = porosity;
    have_porosity_old_ = true;
  }
  if (steps_since_start_ > 0) {  // u_old_ holds the last step's start, u^{n-1}
    std::swap(u_older_, u_old_);
    std::swap(v_older_, v_old_);
  }
  u_old_ = u;
  v_old_ = v;
  weights_ = time_weights(dt);  // before last_dt_ becomes this step's
  face_porosities();
  prepare_momentum(dt);
  // The residual of the fields as the last step left them, to weigh the
  // extrapolated start against (warm_start), every kStartReview steps; the
  // steps between take the last weighing's verdict unweighed.
  const bool may_extrapolate = extrapolates();
  const bool weigh = may_extrapolate && w.steps_to_review == 0;
  if (may_extrapolate) w.steps_to_review = weigh ? kStartReview - 1 : w.steps_to_review - 1;
  double unextrapolated = -1, kept_ru = 0, kept_rv = 0;
  if (weigh) {
    mass_fluxes();
    kept_ru = assemble_u();
    kept_rv = assemble_v();
    unextrapolated = kept_ru + kept_rv;
    std::swap(w.mom_u, w.kept_u);
    std::swap(w.mom_v, w.kept_v);
  }
  const bool extrapolate = may_extrapolate && (weigh || w.extrapolation_won);
  warm_start(dt, extrapolate);
  if (may_extrapolate && !extrapolate) ++w.unextrapolated_starts;
  if (weigh) w.extrapolation_won = true;  // unless the weighing below says otherwise
  last_dt_ = dt;
  const double mass_scale = flux_scale(), mom_scale = momentum_scale();
  const bool pipe = settings_.boundary == GasBoundary::pipe;

  GasStepReport report;
  double last_rm = std::numeric_limits<double>::infinity();  // the last iteration's predicted mass residual
  for (int it = 0; it < settings_.max_iterations; ++it) {
    mass_fluxes();
    // Step 1b, where the start is far from this step's continuity (the
    // start's fluxes are current; the source just computed is the one the
    // correction needs). Taken before the first assembly, which it would
    // only replace, except in a weighing step: there the start's own
    // residual decides between the two starts first (below).
    const bool weighed = it == 0 && unextrapolated >= 0;
    const auto predict = [&] {
      return it == 0 && settings_.pressure_predictor && w.factorised &&
             continuity_source(dt) > kPredictAbove * settings_.tolerance * mass_scale;
    };
    if (!weighed && predict()) {
      correct_from_source();
      mass_fluxes();
      ++w.predicted_starts;
    }
    // The u and v equations are independent: two threads when there are.
    double ru = 0, rv = 0;
    const auto assemble = [&] { parallel_pair(threads_, [&] { ru = assemble_u(); }, [&] { rv = assemble_v(); }); };
    assemble();
    // The iterate already meets both tolerances: its momentum residual,
    // just assembled, and the mass residual of the prediction it was
    // corrected from (the correction left continuity exact). The rest of
    // this iteration (sweep, corrections) would only confirm it; stop
    // here, the iteration counted.
    if (it > 0 && (ru + rv) / mom_scale < settings_.tolerance && last_rm / mass_scale < settings_.tolerance) {
      report.iterations = it + 1;
      report.mass_residual = last_rm / mass_scale;
      report.momentum_residual = (ru + rv) / mom_scale;
      report.converged = std::isfinite(report.momentum_residual);
      report.finite = report.converged;
      break;
    }
    if (weighed && unextrapolated < ru + rv) {
      u = u_old_;  // the last step's fields are the better start
      v = v_old_;
      p = w.p_prev;
      mass_fluxes();
      std::swap(w.mom_u, w.kept_u);  // their equations, assembled above
      std::swap(w.mom_v, w.kept_v);
      ru = kept_ru;
      rv = kept_rv;
      ++w.unextrapolated_starts;
      w.extrapolation_won = false;
    }
    // Step 1b in a weighing step, from the start chosen.
    if (weighed && predict()) {
      correct_from_source();
      mass_fluxes();
      assemble();
      ++w.predicted_starts;
    }
    parallel_pair(
        threads_,
        [&] {
          w.mom_u.sweep_rows(u.data(), pipe);
          if (!pipe) w.mom_u.sweep_columns(u.data());
        },
        [&] {
          w.mom_v.sweep_rows(v.data(), pipe);
          if (!pipe) w.mom_v.sweep_columns(v.data());
        });
    if (refactor_at(it)) refactor_pressure_correction(it == 0);
    mass_fluxes();
    const double rm = pressure_correction(dt);
    if (settings_.algorithm == GasAlgorithm::piso) {
      neighbour_correction();
      mass_fluxes();
      pressure_correction(dt);
    }

    report.iterations = it + 1;
    last_rm = rm;
    report.mass_residual = rm / mass_scale;
    report.momentum_residual = (ru + rv) / mom_scale;
    if (!std::isfinite(report.mass_residual) || !std::isfinite(report.momentum_residual) || !w.pressure.ok()) {
      report.finite = false;
      break;
    }
    if (report.mass_residual < settings_.tolerance && report.momentum_residual < settings_.tolerance) {
      report.converged = true;
      break;
    }
    if (it + 1 == settings_.outer_correctors) {  // the passes asked for, taken
      report.converged = true;
      break;
    }
    // A step this long may be stuck at round-off (GasSettings::tolerance).
    if (it + 1 >= kRoundoffCheckFrom && report.mass_residual < settings_.tolerance &&
        ru + rv <= pressure_roundoff()) {
      report.converged = true;
      report.at_roundoff = true;
      break;
    }
  }

  mass_fluxes();
  last_mass_imbalance_ = continuity_source(dt) * grid_.thickness;
  std::swap(porosity_older_, porosity_old_);
  porosity_old_ = porosity;
  ++steps_since_start_;

  // x * 0 is 0 for every finite x and NaN for an infinite or NaN one, so
  // a sum of them says whether all are finite (in vectorised passes).
  double fastest = 0, nonfinite = 0;
  for (const std::vector<double>* field : {&u, &v}) {
    const double* f = field->data();
    const std::size_t n = field->size();
#pragma omp simd reduction(max : fastest) reduction(+ : nonfinite)
    for (std::size_t k = 0; k < n; ++k) {
      fastest = std::max(fastest, std::abs(f[k]));
      nonfinite += f[k] * 0.0;
    }
  }
  const double* pf = p.data();
  const std::size_t np = p.size();
#pragma omp simd reduction(+ : nonfinite)
  for (std::size_t k = 0; k < np; ++k) nonfinite += pf[k] * 0.0;
  const bool finite = report.finite && nonfinite == 0.0;
  report.finite = finite;
  report.max_cfl = fastest * dt / grid_.h;
  w.last_cfl = report.max_cfl;
  if (!finite) report.converged = false;
  return report;
}

double GasSolver::mass_imbalance() const { return last_mass_imbalance_; }

long GasSolver::factorisations() const { return work_->factorisations; }
long GasSolver::unextrapolated_starts() const { return work_->unextrapolated_starts; }
long GasSolver::predicted_starts() const { return work_->predicted_starts; }

double GasSolver::pressure_drop() const { return pressure_drop(0, grid_.nx - 1); }

double GasSolver::pressure_drop(int from, int to) const {
  double first = 0, last = 0;
  for (int j = 0; j < grid_.ny; ++j) {
    first += p[grid_.cell(from, j)];
    last += p[grid_.cell(to, j)];
  }
  return (first - last) / grid_.ny;
}

double GasSolver::drag_given_x() const {
  const int nx = grid_.nx, su = nx + 1;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  const double vol = grid_.h * grid_.h * grid_.thickness;
  double sum = 0;
  for (int j = 0; j < grid_.ny; ++j) {
    const double *K = drag_coefficient.data() + nx * j, *F = drag_x.data() + nx * j;
    const int last = pipe ? nx : nx - 1;
    for (int i = 1; i <= last; ++i) {
      const int cw = i - 1, ce = i < nx ? i : cw;  // the outlet face's ghost cell mirrors the last
      const int f = i + su * j;
      sum += 0.5 * (F[cw] + F[ce]) + 0.5 * (K[cw] + K[ce]) * (u[f] - u_old_[f]);
    }
  }
  return sum * vol;
}

void GasSolver::cell_change(int cell, double& du, double& dv) const {
  const int i = cell % grid_.nx, j = cell / grid_.nx;
  const int w = grid_.u_face(i, j), s = grid_.v_face(i, j);
  du = 0.5 * ((u[w] - u_old_[w]) + (u[w + 1] - u_old_[w + 1]));
  dv = 0.5 * ((v[s] - v_old_[s]) + (v[s + grid_.nx] - v_old_[s + grid_.nx]));
}

double GasSolver::inflow_rate() const {
  if (settings_.boundary != GasBoundary::pipe) return 0.0;
  double eps_sum = 0;
  for (int j = 0; j < grid_.ny; ++j) eps_sum += porosity[grid_.cell(0, j)];
  return settings_.density * eps_sum * settings_.inlet_velocity * grid_.h * grid_.thickness;
}

// Interpolation: bilinear between the nodes where each component lives
// (u at x = i h, y = (j + 1/2) h; v at x = (i + 1/2) h, y = j h), with the
// boundary values as extra nodes on the boundaries half a cell beyond the
// last row or column: u = 0 (lid_velocity) at the walls, v = 0 at the walls
// and at the inlet, v zero-gradient at the pipe outlet. Bilinear is what a
// first-order scheme warrants, it is continuous (a particle crossing a face
// sees no jump), and it honours no slip at the walls. Points outside the
// domain are clamped onto it.
void GasSolver::velocity_at(double x, double y, double& ux, double& uy) const {
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double sx = x / grid_.h, sy = y / grid_.h;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  const double u_top = pipe ? 0.0 : settings_.lid_velocity;
  ux = bilinear(between_faces(sx, nx), between_centres(sy, ny), [&](int i, int j) {
    if (j < 0) return 0.0;
    if (j >= ny) return u_top;
    return u[i + su * j];
  });
  uy = bilinear(between_centres(sx, nx), between_faces(sy, ny), [&](int i, int j) {
    if (i < 0) return 0.0;
    if (i >= nx) return pipe ? v[(nx - 1) + nx * j] : 0.0;
    return v[i + nx * j];
  });
}

// The gradient as the momentum equations see it, (p_E - p_W)/h at the u
// faces and (p_N - p_S)/h at the v faces, then bilinear as the velocity.
// Faces without an interior difference (the inlet, the cavity walls, the
// walls y = 0, width for dP/dy) take their neighbour's (zero second
// derivative); the pipe outlet's is (p_fixed - p)/(h/2).
void GasSolver::pressure_gradient_at(double x, double y, double& dpdx, double& dpdy) const {
  const int nx = grid_.nx, ny = grid_.ny;
  const double h = grid_.h;
  const double sx = x / h, sy = y / h;
  const bool pipe = settings_.boundary == GasBoundary::pipe;
  const std::vector<double>& po = work_->p_outlet;
  dpdx = bilinear(between_faces(sx, nx), between_centres(sy, ny), [&](int i, int j) {
    j = std::clamp(j, 0, ny - 1);
    if (i == nx && pipe) return (po[j] - p[grid_.cell(nx - 1, j)]) / (0.5 * h);
    i = std::clamp(i, 1, nx - 1);
    return (p[grid_.cell(i, j)] - p[grid_.cell(i - 1, j)]) / h;
  });
  dpdy = bilinear(between_centres(sx, nx), between_faces(sy, ny), [&](int i, int j) {
    i = std::clamp(i, 0, nx - 1);
    j = std::clamp(j, 1, ny - 1);
    return (p[grid_.cell(i, j)] - p[grid_.cell(i, j - 1)]) / h;
  });
}

void GasSolver::cell_velocity(int i, int j, double& ux, double& uy) const {
  ux = 0.5 * (u[grid_.u_face(i, j)] + u[grid_.u_face(i + 1, j)]);
  uy = 0.5 * (v[grid_.v_face(i, j)] + v[grid_.v_face(i, j + 1)]);
}

}  // namespace pneumap
