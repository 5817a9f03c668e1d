#pragma once
// Time integration of eqs. (1)-(2): the paper's position Verlet (eqs. 14-15)
// and velocity Verlet.
//
// Decision: the dashpots and the tangential spring of a step see the
// velocity of the last drift, v_{n-1/2} = (x_n - x_{n-1}) / dt, which is
// what eq. (14)'s state holds and what LAMMPS and LIGGGHTS use, except the
// normal dashpot under time.dashpot_velocity: central (the default), which
// sees an estimate of v_n built from the last step's acceleration
// (engine/contact/dashpot_velocity.hpp): the integrators then keep a_n.
// A plain prediction, v_{n-1/2} + a_{n-1} dt/2 for every dashpot, was
// refused: it goes unstable on the stiffly damped rotation of a particle
// held by several contacts (spectral radius > 1 at omega dt ~ 0.5 for
// zeta ~ 1), and on a damped chain of contacts at half drift's step limit.
//
// In exact arithmetic the two schemes then produce the same trajectory
// (position Verlet is velocity Verlet written in positions); they differ in
// what they store, x_n - x_{n-1} or v_{n-1/2}, and so in rounding.
//
// The velocity a user sees at t_n (frames, energies) is the second-order
// v_n = v_{n-1/2} + a_{n-1} dt/2, with a_{n-1} the last step's acceleration:
// reported_velocity() below.

#include "params.hpp"
#include "particles.hpp"

namespace pneumap {

struct IntegratorContext {
  double dt = 0;
  double inv_mass = 0;     // 1/kg
  double inv_inertia = 0;  // 1/(kg m^2)
  double gx = 0, gy = 0;   // m/s^2
  int threads = 1;         // OpenMP threads (each particle's update is its own)
};

// start: the first step of a run, where v holds v_0 and there is no history.
using IntegratorKernel = void (*)(Particles&, const IntegratorContext&, bool start);

// keep_acceleration: store each step's a_n in p.ax_last, p.ay_last, and alpha_n in p.alpha_last.
IntegratorKernel select_integrator(Integrator kind, bool gravity, bool keep_acceleration);

// v_n from the drift velocity and the forces of the step that led to t_n.
struct Velocity {
  double vx, vy, omega;
};
inline Velocity reported_velocity(const Particles& p, std::size_t i, const IntegratorContext& c) {
  const double h = 0.5 * c.dt;
  return {p.vx[i] + (p.fx[i] * c.inv_mass + c.gx) * h, p.vy[i] + (p.fy[i] * c.inv_mass + c.gy) * h,
          p.omega[i] + p.torque[i] * c.inv_inertia * h};
}

}  // namespace pneumap
