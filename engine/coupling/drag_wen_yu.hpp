#pragma once
// Wen & Yu (1966) drag in a dilute suspension (gas.drag: wen_yu).
//
//   Re_p = eps rho_f d |u - v| / mu_f
//   C_d  = 24 / Re_p (1 + 0.15 Re_p^0.687)   Re_p < 1000  (Schiller & Naumann)
//        = 0.44                              Re_p >= 1000
//   beta_vol = 3/4 C_d eps (1 - eps) rho_f |u - v| / d  eps^-2.65   (kg/m^3/s)
//
// beta_vol (u - v) is the force per unit volume of the mixture; u the
// interstitial gas velocity, v the particle's, d its diameter, eps the
// porosity. Wen, C.Y. & Yu, Y.H. (1966) Mechanics of fluidization. Chem.
// Eng. Prog. Symp. Ser. 62, 100-111; as written in Gidaspow (1994)
// "Multiphase Flow and Fluidization", eq. 5.82.
//
// Per particle. A unit volume holds (1 - eps) / V_p particles, so each
// takes beta_p = beta_vol V_p / (1 - eps):
//
//   beta_p = 3/4 C_d eps rho_f |u - v| / d  eps^-2.65  V_p
//
// (1 - eps) cancels, so a lone particle (eps = 1) is not a 0/0. Written
// with eps rho_f |u - v| = Re_p mu_f / d, beta_p = 3/4 (C_d Re_p) mu_f / d^2
// eps^-2.65 V_p, finite at zero slip: C_d Re_p -> 24, and a lone particle
// at small Re_p feels Stokes' 3 pi mu_f d.

#include <cmath>
#include <numbers>

namespace pneumap {

inline double wen_yu_reynolds(double rho_f, double mu_f, double diameter, double porosity, double slip) {
  return porosity * rho_f * diameter * slip / mu_f;
}

// C_d Re_p: Schiller & Naumann's C_d times Re_p, so that Re_p = 0 is exact.
inline double wen_yu_drag_coefficient_times_reynolds(double re) {
  if (re < 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687));
  return 0.44 * re;
}

inline double wen_yu_beta(double rho_f, double mu_f, double radius, double porosity, double slip) {
  const double d = 2.0 * radius;
  const double particle_volume = std::numbers::pi * d * d * d / 6.0;
  const double re = wen_yu_reynolds(rho_f, mu_f, d, porosity, slip);
  const double cd_re = wen_yu_drag_coefficient_times_reynolds(re);
  return 0.75 * cd_re * mu_f / (d * d) * std::pow(porosity, -2.65) * particle_volume;
}

}  // namespace pneumap
