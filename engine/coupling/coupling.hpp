#pragma once
// The CFD-DEM coupling: porosity around each particle (eq. 19, a porosity
// kernel: engine/coupling/porosity_kernel.hpp), the drag coefficient of
// each particle (a drag law: engine/coupling/drag_law.hpp; the paper's is
// Di Felice's, eqs. 7-11), the drag source of each gas cell (eq. 18) and
// the pressure-gradient force -V_p grad P.
//
// Porosity (pseudo-3D volumes with depth = the pipe thickness). The kernel
// shares each particle's volume among the cells around it; a cell's
// porosity is one minus the solid it received over its volume, and a
// particle sees the porosity of its cell. The shares sum to one, walls and
// closed ends included: the cells' solid adds up to the particles'. With
// periodic particle ends the kernel wraps across x = length, where the
// particles' images are. The gas solver gets the same field.
//
// The exchange (gas.drag_exchange, porosity_kernel.hpp): eq. (18) as
// written sums each particle's drag into the cell holding its centre, and
// the particle sees that cell's porosity; kernel shares both out over the
// porosity kernel's cells with its weights.
//
// Timing. At each fluid step (every fluid_dt) the coupling takes, for each
// particle, its porosity and the drag coefficient beta = |f_f| / |u - v|
// at the present slip; the gas advances with the drag of that moment
// taken implicitly in its own velocity (engine/gas/gas_solver.hpp:
// drag_coefficient); then each particle samples the new gas velocity at
// its centre. In the DEM sub-steps up to the next fluid step the drag is
// beta (u - v) with the particle's current v: the particles see that gas
// field, and feel what the gas gave up.

#include <string_view>
#include <vector>

#include "engine/coupling/drag_law.hpp"
#include "engine/coupling/drag_reaction.hpp"
#include "engine/coupling/lift.hpp"
#include "engine/coupling/porosity_3d.hpp"
#include "engine/coupling/porosity_kernel.hpp"
#include "engine/gas/gas_solver.hpp"
#include "engine/particles.hpp"

namespace pneumap {

// Lower bound on the slab's porosity (porosity_3d.hpp). A close-packed
// plane of spheres in the pseudo-3D volume has eps = 1 - 0.9069 * 2/3 =
// 0.40; the floor sits below that and only keeps eps^-chi finite when a
// cell's count fluctuates past any real packing (overlaps, a kernel
// truncated at a wall).
inline constexpr double porosity_floor = porosity_floor_of(Porosity3d::slab);

struct CouplingParams {
  double gas_density = 0;    // kg/m^3
  double gas_viscosity = 0;  // Pa s
  double radius = 0;         // m
  double particle_volume = 0;  // m^3, a sphere's
  bool pressure_gradient_force = false;
  DragLaw drag = DragLaw::di_felice;
  PorosityKernel porosity = PorosityKernel::paper_3x3;
  DragExchange drag_exchange = DragExchange::cell;
  PorosityTime porosity_time = PorosityTime::start;
  DragReaction drag_reaction = DragReaction::start;
  LiftModels lift;  // engine/coupling/lift.hpp; none: no such work at all
  Porosity3d porosity_3d = Porosity3d::slab;
};

struct AxialDrag {
  double total = 0;          // N s
  double over_porosity = 0;  // N s
};

class Coupling {
 public:
  Coupling(const GasGrid& grid, const CouplingParams& params);

  // Solid volume per cell and the cell porosity field (eq. 19).
  void update_porosity(const Particles& p, bool periodic) {
    periodic_ = periodic;
    compute_porosity(p, periodic, solid_volume_, porosity_);
  }
  void compute_porosity(const Particles& p, bool periodic, std::vector<double>& solid,
                        std::vector<double>& porosity) const;
  // The porosity of the particles moved on by `ahead` seconds along their
  // present velocities (x + v ahead; across a periodic end, wrapped; kept
  // inside the pipe, which the grid spans, otherwise): what
  // gas.porosity_time: end gives the gas. The particles do not move.
  void porosity_ahead(const Particles& p, bool periodic, double ahead, std::vector<double>& porosity);
  // Before a gas step: each particle's porosity, the gas velocity at its
  // centre and beta from the present slip (Particles::gas_*).
  void prepare_drag(Particles& p, const GasSolver& gas);
  // Eq. (18) into gas.drag_x / drag_y / drag_coefficient, and the porosity
  // into gas.porosity: the last update_porosity's, or with
  // gas.porosity_time: end that of the particles `ahead` seconds on (the
  // fluid step about to be taken).
  void feed_gas(const Particles& p, GasSolver& gas, double ahead = 0.0);
  // After the gas step: the new gas velocity at each particle (beta kept),
  // the pressure-gradient force, and with lift the gas vorticity and the
  // lift coefficients.
  void sample_gas(Particles& p, const GasSolver& gas, bool periodic);
  // After the gas step, before sample_gas: what the gas took for each
  // particle over the step, per unit time, into drag_x_start and
  // drag_y_start: beta (u_sampled - v) + beta du, du the change of the
  // gas its exchange cells' sources met (GasSolver::cell_change), the
  // cells' mean. (The end columns' and the wall rows' outer half cells
  // give no face their share: gas.drag_imbalance_window.)
  void record_gas_take(Particles& p, const GasSolver& gas) const;
  // The drag stage of a DEM step: adds beta (u - v) (and -V_p grad P, the
  // lift forces and the fluid torque) to the particle forces. Each
  // particle's drag also goes into its drag sums (the first sub-step
  // after a fluid step starts them).
  void apply_drag(Particles& p, bool first_substep = false);
  // At a fluid step, before the new sampling: the sums over the particles
  // of the axial drag of the sub-steps since the last one (N s), and of
  // each over the porosity its drag law saw, in the particles' order (the
  // same figures for any number of threads). With gas.drag_reaction:
  // conserved each particle's sums then become the force the gas still
  // owes it over the next step of length fluid_dt, sum (f - f_0) dt /
  // fluid_dt, which feed_gas adds (engine/coupling/drag_reaction.hpp).
  AxialDrag settle_drag(Particles& p, long substeps, double dt, double fluid_dt) const;

  // The per-particle loops (prepare_drag, sample_gas, apply_drag) on n
  // OpenMP threads; the scatters into cells stay on one, in order.
  void set_threads(int n) { threads_ = n; }

  // The porosity, pressure-gradient and vorticity fields of the last fluid
  // step, for a checkpoint.
  void checkpoint(StateArchive& a) {
    a.section("coupling");
    a.io(solid_volume_), a.io(porosity_), a.io(cell_gradient_x_), a.io(cell_gradient_y_), a.io(corner_vorticity_);
  }

  int cell_of(double x, double y) const { return cell_holding(grid_, x, y); }
  std::string_view drag_law_name() const { return pneumap::drag_law_name(params_.drag); }
  std::string_view porosity_kernel_name() const { return pneumap::porosity_kernel_name(params_.porosity); }
  const std::vector<double>& solid_volume() const { return solid_volume_; }
  const std::vector<double>& porosity() const { return porosity_; }
  // The gas vorticity du_y/dx - du_x/dy (1/s) at a point: bilinear between
  // the cell corners, where the staggered faces give it by differences
  // (no slip at the walls, v = 0 at the inlet, zero gradient at the outlet).
  double vorticity_at(const GasSolver& gas, double x, double y);

 private:
  GasGrid grid_;
  CouplingParams params_;
  std::vector<double> solid_volume_, porosity_;
  std::vector<double> solid_ahead_;  // porosity_ahead's scratch
  std::vector<double> x_ahead_, y_ahead_;
  DragCoefficient drag_beta_;       // chosen once from params_.drag
  PorosityStencil porosity_cells_;  // chosen once from params_.porosity
  std::vector<double> cell_gradient_x_, cell_gradient_y_;  // Pa/m, at cell centres
  std::vector<double> corner_vorticity_;                  // 1/s, (nx + 1) x (ny + 1)
  void corner_vorticity(const GasSolver& gas);
  // Eq. (19) over the `count` centres (x[k], y[k]).
  void porosity_of(std::size_t count, const double* x, const double* y, bool periodic, std::vector<double>& solid,
                   std::vector<double>& porosity) const;
  double vorticity_from_corners(double x, double y) const;
  // The lift forces and fluid torque of particle k at its present slip and spin.
  void lift_of(const Particles& p, long k, double& fx, double& fy, double& torque) const {
    lift_forces({p.lift_magnus[k], p.lift_saffman[k], p.lift_torque[k]}, p.gas_ux[k] - p.vx[k],
                p.gas_uy[k] - p.vy[k], p.gas_vorticity[k], p.omega[k], fx, fy, torque);
  }
  // The cells particle k exchanges drag with, and their weights
  // (gas.drag_exchange): the kernel's, or the cell holding its centre.
  void exchange_cells(const Particles& p, long k, CellShares& shares) const {
    if (params_.drag_exchange == DragExchange::kernel) {
      porosity_cells_(grid_, p.x[k], p.y[k], periodic_, shares);
      return;
    }
    shares.clear();
    shares.add(cell_of(p.x[k], p.y[k]), 1.0);
  }
  bool periodic_ = false;  // as update_porosity last had it
  int threads_ = 1;
};

}  // namespace pneumap
