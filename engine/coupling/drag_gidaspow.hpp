#pragma once
// Gidaspow (1994) drag (gas.drag: gidaspow): Ergun (1952) in a dense bed,
// Wen & Yu (1966, engine/coupling/drag_wen_yu.hpp) in a dilute one.
// Gidaspow, D. (1994) "Multiphase Flow and Fluidization", Academic Press,
// eqs. 5.78-5.82; Ergun, S. (1952) Fluid flow through packed columns.
// Chem. Eng. Prog. 48, 89-94.
//
//   eps < 0.8 (solid fraction above 0.2), Ergun:
//     beta_vol = 150 (1 - eps)^2 mu_f / (eps d^2) + 1.75 (1 - eps) rho_f |u - v| / d
//   eps >= 0.8: Wen & Yu.
//
// beta_vol (u - v) is the force per unit volume, u the interstitial gas
// velocity. In a fixed bed, eps dP/dx = -beta_vol u gives Ergun's
// -dP/dx = 150 mu U_s (1-eps)^2 / (eps^3 d^2) + 1.75 rho U_s^2 (1-eps) / (eps^3 d)
// with U_s = eps u the superficial velocity. Per particle, as for Wen & Yu,
// beta_p = beta_vol V_p / (1 - eps):
//
//   beta_p = (150 (1 - eps) mu_f / (eps d^2) + 1.75 rho_f |u - v| / d) V_p
//
// finite at zero slip. The switch is Gidaspow's: beta jumps there (Ergun
// is 15 % above Wen & Yu at small Re_p, 3.7 times at large), which is the
// law as published, not smoothed here.

#include <numbers>

#include "engine/coupling/drag_wen_yu.hpp"

namespace pneumap {

// Porosity below which the bed is dense and Ergun applies.
inline constexpr double gidaspow_dense_porosity = 0.8;

inline double ergun_beta(double rho_f, double mu_f, double radius, double porosity, double slip) {
  const double d = 2.0 * radius;
  const double particle_volume = std::numbers::pi * d * d * d / 6.0;
  const double viscous = 150.0 * (1.0 - porosity) * mu_f / (porosity * d * d);
  const double inertial = 1.75 * rho_f * slip / d;
  return (viscous + inertial) * particle_volume;
}

inline double gidaspow_beta(double rho_f, double mu_f, double radius, double porosity, double slip) {
  if (porosity < gidaspow_dense_porosity) return ergun_beta(rho_f, mu_f, radius, porosity, slip);
  return wen_yu_beta(rho_f, mu_f, radius, porosity, slip);
}

}  // namespace pneumap
