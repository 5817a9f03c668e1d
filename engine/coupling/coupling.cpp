#include "engine/coupling/coupling.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace pneumap {

Coupling::Coupling(const GasGrid& grid, const CouplingParams& params)
    : grid_(grid), params_(params),
      solid_volume_(static_cast<std::size_t>(grid.nx) * grid.ny, 0.0),
      porosity_(static_cast<std::size_t>(grid.nx) * grid.ny, 1.0),
      drag_beta_(drag_coefficient_of(params.drag)),
      porosity_cells_(porosity_stencil_of(params.porosity)) {}

// Eq. (19) written so that the solid volume is conserved: the kernel
// gives each particle's cells and weights, the cell takes V_p w / sum w,
// and a cell's porosity is one minus the solid it received over its
// volume. No volume is lost to cells beyond a wall: the cells' solid adds
// up to the particles' (before the floor).
void Coupling::compute_porosity(const Particles& p, bool periodic, std::vector<double>& solid_volume,
                                std::vector<double>& porosity) const {
  porosity_of(p.size(), p.x.data(), p.y.data(), periodic, solid_volume, porosity);
}

void Coupling::porosity_ahead(const Particles& p, bool periodic, double ahead, std::vector<double>& porosity) {
  const std::size_t n = p.size();
  x_ahead_.resize(n);
  y_ahead_.resize(n);
  // The grid spans the pipe (gas_grid_of). The largest position below a
  // bound, so that a centre moved onto it stays in the last cell.
  const double length = grid_.nx * grid_.h, width = grid_.ny * grid_.h;
  const double x_top = std::nextafter(length, 0.0), y_top = std::nextafter(width, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double x = p.x[k] + p.vx[k] * ahead;
    if (periodic) x -= length * std::floor(x / length);
    x_ahead_[k] = std::clamp(x, 0.0, x_top);
    y_ahead_[k] = std::clamp(p.y[k] + p.vy[k] * ahead, 0.0, y_top);
  }
  porosity_of(n, x_ahead_.data(), y_ahead_.data(), periodic, solid_ahead_, porosity);
}

void Coupling::porosity_of(std::size_t count, const double* x, const double* y, bool periodic,
                           std::vector<double>& solid_volume, std::vector<double>& porosity) const {
  solid_volume.assign(static_cast<std::size_t>(grid_.nx) * grid_.ny, 0.0);
  porosity.resize(solid_volume.size());
  CellShares shares;
  for (std::size_t k = 0; k < count; ++k) {
    porosity_cells_(grid_, x[k], y[k], periodic, shares);
    const double per_weight = params_.particle_volume / shares.total;  // one division a particle
    for (int n = 0; n < shares.count; ++n) solid_volume[shares.cell[n]] += per_weight * shares.weight[n];
  }
  const double cell_volume = grid_.cell_volume();
  if (params_.porosity_3d == Porosity3d::hoomans) {
    const double floor = porosity_floor_of(Porosity3d::hoomans);
    for (std::size_t c = 0; c < porosity.size(); ++c)
      porosity[c] = std::clamp(hoomans_porosity(1.0 - solid_volume[c] / cell_volume), floor, 1.0);
    return;
  }
  for (std::size_t c = 0; c < porosity.size(); ++c)
    porosity[c] = std::clamp(1.0 - solid_volume[c] / cell_volume, porosity_floor, 1.0);
}

// The pressure-gradient force is taken the way the gas sees the solid: a
// particle's share V_p w / sum w in each cell the kernel gives it feels
// that cell's gradient, so that the force on the particles is exactly what
// the gas's -eps grad P leaves out, and the mixture's momentum balances.
void Coupling::sample_gas(Particles& p, const GasSolver& gas, bool periodic) {
  const double Vp = params_.particle_volume, h = grid_.h;
  if (params_.pressure_gradient_force) {
    cell_gradient_x_.resize(porosity_.size());
    cell_gradient_y_.resize(porosity_.size());
    for (int j = 0; j < grid_.ny; ++j)
      for (int i = 0; i < grid_.nx; ++i)
        gas.pressure_gradient_at((i + 0.5) * h, (j + 0.5) * h, cell_gradient_x_[grid_.cell(i, j)],
                                 cell_gradient_y_[grid_.cell(i, j)]);
  }
  const LiftModels& lift = params_.lift;
  if (lift.any()) corner_vorticity(gas);
  const double d = 2.0 * params_.radius;
  parallel_blocks(threads_, static_cast<long>(p.size()), [&](long lo, long hi) {
    CellShares shares;  // one a block (a thread's own), refilled for each particle
    for (long k = lo; k < hi; ++k) {
      gas.velocity_at(p.x[k], p.y[k], p.gas_ux[k], p.gas_uy[k]);
      if (lift.any()) {
        const double omega_f = vorticity_from_corners(p.x[k], p.y[k]);
        const double sx = p.gas_ux[k] - p.vx[k], sy = p.gas_uy[k] - p.vy[k];
        const LiftCoefficients c = lift_coefficients(lift, params_.gas_density, params_.gas_viscosity, d,
                                                     std::sqrt(sx * sx + sy * sy), omega_f, p.omega[k]);
        p.gas_vorticity[k] = omega_f;
        p.lift_magnus[k] = c.magnus;
        p.lift_saffman[k] = c.saffman;
        p.lift_torque[k] = c.torque;
      }
      if (params_.pressure_gradient_force) {
        porosity_cells_(grid_, p.x[k], p.y[k], periodic, shares);
        double gx = 0, gy = 0;
        for (int n = 0; n < shares.count; ++n) {
          gx += shares.weight[n] * cell_gradient_x_[shares.cell[n]];
          gy += shares.weight[n] * cell_gradient_y_[shares.cell[n]];
        }
        p.pressure_fx[k] = -Vp * gx / shares.total;
        p.pressure_fy[k] = -Vp * gy / shares.total;
      }
    }
  });
}

void Coupling::corner_vorticity(const GasSolver& gas) {
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double h = grid_.h;
  corner_vorticity_.resize(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      // dv/dx between the v faces at x = (i -+ 1/2) h on the row y = j h
      double dvdx = 0;
      if (i == 0) dvdx = gas.v[grid_.v_face(0, j)] / (0.5 * h);  // v = 0 on x = 0
      else if (i < nx) dvdx = (gas.v[grid_.v_face(i, j)] - gas.v[grid_.v_face(i - 1, j)]) / h;
      // (i == nx: the outlet's zero gradient)
      // du/dy between the u faces at y = (j -+ 1/2) h on the column x = i h
      double dudy;
      if (j == 0) dudy = gas.u[i] / (0.5 * h);  // no slip on y = 0
      else if (j == ny) dudy = -gas.u[i + su * (ny - 1)] / (0.5 * h);
      else dudy = (gas.u[i + su * j] - gas.u[i + su * (j - 1)]) / h;
      corner_vorticity_[i + su * j] = dvdx - dudy;
    }
}

double Coupling::vorticity_at(const GasSolver& gas, double x, double y) {
  corner_vorticity(gas);
  return vorticity_from_corners(x, y);
}

double Coupling::vorticity_from_corners(double x, double y) const {
  const int nx = grid_.nx, ny = grid_.ny, su = nx + 1;
  const double fx = std::clamp(x / grid_.h, 0.0, static_cast<double>(nx));
  const double fy = std::clamp(y / grid_.h, 0.0, static_cast<double>(ny));
  const int i = std::min(static_cast<int>(fx), nx - 1), j = std::min(static_cast<int>(fy), ny - 1);
  const double a = fx - i, b = fy - j;
  const double* w = corner_vorticity_.data();
  return (1 - a) * (1 - b) * w[i + su * j] + a * (1 - b) * w[i + 1 + su * j] + (1 - a) * b * w[i + su * (j + 1)] +
         a * b * w[i + 1 + su * (j + 1)];
}

void Coupling::prepare_drag(Particles& p, const GasSolver& gas) {
  parallel_blocks(threads_, static_cast<long>(p.size()), [&](long lo, long hi) {
    CellShares shares;
    for (long k = lo; k < hi; ++k) {
      double ux, uy;
      gas.velocity_at(p.x[k], p.y[k], ux, uy);
      exchange_cells(p, k, shares);
      double eps = 0;  // the porosity seen: the exchange cells' weighted mean
      for (int n = 0; n < shares.count; ++n) eps += shares.weight[n] * porosity_[shares.cell[n]];
      eps /= shares.total;
      // |u - v| as the root of the sum of squares: slips are far from
      // overflow (1e154 m/s), and std::hypot's care for it took 2.3 % of
      // the paper's horizontal 30 m/s / 0.24 case (perf), 23 ns a call.
      const double sx = ux - p.vx[k], sy = uy - p.vy[k];
      const double slip = std::sqrt(sx * sx + sy * sy);
      p.gas_ux[k] = ux;
      p.gas_uy[k] = uy;
      p.gas_porosity[k] = eps;
      p.gas_beta[k] = drag_beta_(params_.gas_density, params_.gas_viscosity, params_.radius, eps, slip);
    }
  });
}

void Coupling::apply_drag(Particles& p, bool first_substep) {
  const long n = static_cast<long>(p.size());
  const bool pressure = params_.pressure_gradient_force, lift = params_.lift.any();
  parallel_blocks(threads_, n, [&](long lo, long hi) {
    for (long k = lo; k < hi; ++k) {
      const double fx = p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]);  // eq. (7) with the sampled beta
      const double fy = p.gas_beta[k] * (p.gas_uy[k] - p.vy[k]);
      p.fx[k] += fx;
      p.fy[k] += fy;
    }
    if (first_substep) {
      for (long k = lo; k < hi; ++k) {
        p.drag_x_sum[k] = p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]);
        p.drag_y_sum[k] = p.gas_beta[k] * (p.gas_uy[k] - p.vy[k]);
      }
    } else {
      for (long k = lo; k < hi; ++k) {
        p.drag_x_sum[k] += p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]);
        p.drag_y_sum[k] += p.gas_beta[k] * (p.gas_uy[k] - p.vy[k]);
      }
    }
    if (pressure) {
      for (long k = lo; k < hi; ++k) {
        p.fx[k] += p.pressure_fx[k];
        p.fy[k] += p.pressure_fy[k];
      }
    }
    if (lift) {
      for (long k = lo; k < hi; ++k) {
        double fx, fy, torque;
        lift_of(p, k, fx, fy, torque);
        p.fx[k] += fx;
        p.fy[k] += fy;
        p.torque[k] += torque;
      }
    }
  });
}

void Coupling::record_gas_take(Particles& p, const GasSolver& gas) const {
  CellShares shares;
  for (std::size_t k = 0; k < p.size(); ++k) {
    exchange_cells(p, static_cast<long>(k), shares);
    double du = 0, dv = 0;
    for (int n = 0; n < shares.count; ++n) {
      double dun, dvn;
      gas.cell_change(shares.cell[n], dun, dvn);
      du += shares.weight[n] * dun;
      dv += shares.weight[n] * dvn;
    }
    // gas_ux, gas_uy: still the sample before the step (prepare_drag)
    p.drag_x_start[k] = p.gas_beta[k] * (p.gas_ux[k] - p.vx[k] + du / shares.total);
    p.drag_y_start[k] = p.gas_beta[k] * (p.gas_uy[k] - p.vy[k] + dv / shares.total);
  }
}

AxialDrag Coupling::settle_drag(Particles& p, long substeps, double dt, double fluid_dt) const {
  AxialDrag sum;
  if (substeps == 0) return sum;  // the gas's first step: nothing felt, nothing sampled yet
  for (std::size_t k = 0; k < p.size(); ++k) {
    sum.total += p.drag_x_sum[k] * dt;
    sum.over_porosity += p.drag_x_sum[k] * dt / p.gas_porosity[k];
  }
  if (params_.drag_reaction == DragReaction::conserved) {
    const double n = static_cast<double>(substeps), per_step = dt / fluid_dt;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.drag_x_sum[k] = (p.drag_x_sum[k] - n * p.drag_x_start[k]) * per_step;
      p.drag_y_sum[k] = (p.drag_y_sum[k] - n * p.drag_y_start[k]) * per_step;
    }
  }
  return sum;
}

void Coupling::feed_gas(const Particles& p, GasSolver& gas, double ahead) {
  std::fill(gas.drag_x.begin(), gas.drag_x.end(), 0.0);
  std::fill(gas.drag_y.begin(), gas.drag_y.end(), 0.0);
  std::fill(gas.drag_coefficient.begin(), gas.drag_coefficient.end(), 0.0);
  // Eq. (18) at this moment, F = sum beta (u - v) / dV with the gas
  // velocity before the step, and its derivative K = sum beta / dV: the
  // gas takes -(F + K (u_new - u)) = -sum beta (u_new - v) / dV
  // (engine/gas/gas_solver.hpp), implicit, which a packed bed needs
  // (K fluid_dt / (rho eps) ~ 2 at Table 1's values). The particles then
  // feel beta (u_new - v) over the next sub-steps, with the same beta:
  // the momentum the two exchange balances.
  // Each particle's share goes to its exchange cells (gas.drag_exchange).
  const double inv_volume = 1.0 / grid_.cell_volume();
  CellShares shares;
  const auto exchange = [&](std::size_t k, double fx, double fy, double beta) {
    exchange_cells(p, static_cast<long>(k), shares);
    const double per_weight = inv_volume / shares.total;
    for (int m = 0; m < shares.count; ++m) {
      const int c = shares.cell[m];
      const double w = shares.weight[m] * per_weight;
      gas.drag_x[c] += fx * w;
      gas.drag_y[c] += fy * w;
      gas.drag_coefficient[c] += beta * w;
    }
  };
  const bool owed = params_.drag_reaction == DragReaction::conserved;
  for (std::size_t k = 0; k < p.size(); ++k) {
    double fx = p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]), fy = p.gas_beta[k] * (p.gas_uy[k] - p.vy[k]);
    if (owed) {  // what the last step's sub-steps gave beyond what the gas took
      fx += p.drag_x_sum[k];
      fy += p.drag_y_sum[k];
    }
    exchange(k, fx, fy, p.gas_beta[k]);
  }
  // The lift forces' reaction, explicit (the fluid torque's is left out:
  // the gas carries no angular momentum of its own here), after all the
  // drag: the same sums in the same order as before the exchange choice.
  if (params_.lift.magnus || params_.lift.saffman_mei)
    for (std::size_t k = 0; k < p.size(); ++k) {
      double fx, fy, torque;
      lift_of(p, static_cast<long>(k), fx, fy, torque);
      exchange(k, fx, fy, 0.0);
    }
  if (params_.porosity_time == PorosityTime::end)
    porosity_ahead(p, periodic_, ahead, gas.porosity);
  else
    gas.porosity = porosity_;
}

}  // namespace pneumap
