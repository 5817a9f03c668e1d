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
// The tangential dashpot keeps the drift velocity.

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
};

// What every contact of a kernel call shares.
struct CentralConstants {
  double half_dt = 0;         // s
  double inv_m = 0;           // 1/kg, 1 / m_eff
  double half_dt_over_m = 0;  // s/kg
  double steady_inverse = 0;  // 1 / (1 + eta_n dt / (2 m_eff)) of a constant-eta law; 0 for others
  template <class Law>
  static CentralConstants of(const Law& law, double dt) {
    CentralConstants k;
    k.half_dt = 0.5 * dt;
    k.inv_m = 1.0 / law.surface.m_eff;
    k.half_dt_over_m = k.half_dt * k.inv_m;
    if constexpr (Law::constant_dashpot) k.steady_inverse = 1.0 / (1.0 + law.at(0.0).eta_n * k.half_dt_over_m);
    return k;
  }
};

// vn: the drift velocity of approach; arel: the overlap's acceleration over
// the last step (m/s^2); f_last: this contact's normal force then (N, 0 for
// a new contact); full_step: the contact's dashpot weight is 1 (no onset
// or release within the step).
inline CentralDashpot central_dashpot(double vn, double arel, double f_last, const CentralConstants& k,
                                      bool full_step) {
  return {vn + k.half_dt * (arel + f_last * k.inv_m), k.half_dt_over_m, full_step ? k.steady_inverse : 0.0};
}

}  // namespace pneumap
