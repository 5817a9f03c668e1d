#pragma once
// The velocity a contact's normal dashpot sees (time.dashpot_velocity).
//
// The forces of step n are computed at x_n, where position Verlet knows
// only the drift velocity v_{n-1/2} = (x_n - x_{n-1}) / dt.
//
//   drift    f_dn = eta v_{n-1/2}: what LAMMPS and LIGGGHTS do. The lag of
//            half a step acts as an extra spring eta dt/2 (f/m_eff) on an
//            impact, so the restitution is first order in dt (-4 % at a
//            20th of the collision time for the paper's zeta 0.35).
//   central  f_dn = eta v_n, with v_n = v_{n-1/2} + (dt/2) a_n and a_n the
//            contact's relative normal acceleration (the overlap's second
//            derivative). a_n is what the last step applied, a_{n-1} (which
//            holds gravity, drag and the other contacts), plus the change
//            of this contact's own force since then, (f_{n-1} - f_n)/m_eff,
//            taken implicitly in f_n:
//
//              f_n = f_spring + eta (v_{n-1/2} + dt/2 (a_{n-1} + (f_{n-1} - f_n)/m_eff))
//              f_n = (f_spring + eta v_c) / (1 + eta dt / (2 m_eff)),
//              v_c = v_{n-1/2} + dt/2 (a_{n-1} + f_{n-1}/m_eff).
//
//            A lone impact (a_{n-1} = -f_{n-1}/m_eff) then integrates as the
//            central-difference oscillator, second order in dt; a contact
//            at rest in a loaded bed (a_{n-1} = 0, f_{n-1} = f_n) sees
//            v_n = 0 and carries its spring force exactly. The terms of
//            the other contacts enter lagged by one step, as in the drift
//            reading, and the implicit own term only weakens the dashpot,
//            so the scheme is as stable as drift's (a chain of contacts at
//            zeta 0.35-1 has the same step limit).
//
// The tangential dashpot (eq. 6) reads the contact points' relative
// tangential velocity the same way: v_t,n = v_t,n-1/2 + (dt/2) a_t,n, a_t
// the relative tangential acceleration of the contact points, the last
// step's (translation along t and R times the spins' angular
// accelerations) plus the change of this contact's own tangential force,
// taken implicitly with the tangential mass m_t (1/m_t = sum of 1/m +
// R^2/I over the bodies):
//
//   f_t = -(k_t xi + eta_t v_tc) / (1 + eta_t dt / (2 m_t)),
//   v_tc = v_t,n-1/2 + dt/2 (a_t,n-1 - f_t,n-1 / m_t),
//
// and the Coulomb cap is held against that central force (a sliding
// contact's spring is set so that spring and dashpot at v_t,n equal the
// cap). The spring's displacement xi_n = xi_n-1 + v_t,n-1/2 dt is already
// central (the leapfrog of the positions), so the whole contact force is
// second order in dt.

namespace pneumap {

// What the central reading needs besides the contact's state: v_c above
// and dt / (2 m_eff). contact_force (tangential.hpp) forms f_n from them.
struct CentralDashpot {
  double base_velocity = 0;   // m/s, v_c
  double half_dt_over_m = 0;  // s/kg
  // 1 / (1 + eta dt / (2 m_eff)) where it is the same for every contact (a
  // law of constant eta, over a full step), so that the kernel need not
  // divide; 0: contact_force divides.
  double steady_inverse = 0;
  double tangential_base = 0;   // m/s, v_tc
  double half_dt_over_mt = 0;   // s/kg, dt / (2 m_t)
  double half_over_mt = 0;      // 1/kg, 1 / (2 m_t)
  double steady_t_inverse = 0;  // 1 / (1 + eta_t dt / (2 m_t)) as steady_inverse; 0: divide
};

// What every contact of a kernel call shares.
struct CentralConstants {
  double half_dt = 0;         // s
  double inv_m = 0;           // 1/kg, 1 / m_eff
  double half_dt_over_m = 0;  // s/kg
  double steady_inverse = 0;  // 1 / (1 + eta_n dt / (2 m_eff)) of a constant-eta law; 0 for others
  // The tangential reading's: 1 / m_t, dt / (2 m_t), 1 / (2 m_t), and
  // 1 / (1 + eta_t dt / (2 m_t)) of a constant-eta law (0 for others).
  double inv_mt = 0, half_dt_over_mt = 0, half_over_mt = 0, steady_t_inverse = 0;
  template <class Law>
  static CentralConstants of(const Law& law, double dt) {
    CentralConstants k;
    k.half_dt = 0.5 * dt;
    k.inv_m = 1.0 / law.surface.m_eff;
    k.half_dt_over_m = k.half_dt * k.inv_m;
    if constexpr (Law::constant_dashpot) k.steady_inverse = 1.0 / (1.0 + law.at(0.0).eta_n * k.half_dt_over_m);
    if (law.surface.m_t > 0) {
      k.inv_mt = 1.0 / law.surface.m_t;
      k.half_dt_over_mt = k.half_dt * k.inv_mt;
      k.half_over_mt = 0.5 * k.inv_mt;
      if constexpr (Law::constant_dashpot) k.steady_t_inverse = 1.0 / (1.0 + law.at(0.0).eta_t * k.half_dt_over_mt);
    }
    return k;
  }
};

// vn: the drift velocity of approach; arel: the overlap's acceleration over
// the last step (m/s^2); f_last: this contact's normal force then (N, 0 for
// a new contact); full_step: the contact's dashpot weight is 1 (no onset
// or release within the step).
[[gnu::always_inline]] inline CentralDashpot central_dashpot(double vn, double arel, double f_last, const CentralConstants& k,
                                      bool full_step) {
  return {vn + k.half_dt * (arel + f_last * k.inv_m), k.half_dt_over_m, full_step ? k.steady_inverse : 0.0};
}

// The tangential part: vt, the drift velocity of the contact points along
// t; at_rel, their relative tangential acceleration over the last step;
// ft_last, this contact's tangential force then (N, along t on the first
// body; 0 for a new contact).
[[gnu::always_inline]] inline void central_tangential(CentralDashpot& c, double vt, double at_rel, double ft_last, const CentralConstants& k,
                               bool full_step) {
  c.tangential_base = vt + k.half_dt * (at_rel - ft_last * k.inv_mt);
  c.half_dt_over_mt = k.half_dt_over_mt;
  c.half_over_mt = k.half_over_mt;
  c.steady_t_inverse = full_step ? k.steady_t_inverse : 0.0;
}

}  // namespace pneumap
