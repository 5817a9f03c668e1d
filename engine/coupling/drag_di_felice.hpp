#pragma once
// Di Felice (1994) drag on a sphere in a crowd, eqs. (7)-(11):
//
//   f_f  = f_f0 eps^-chi                                         (7)
//   f_f0 = 0.5 c_d0 rho_f pi R^2 |u - v| (u - v)                 (8)
//   chi  = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2)             (9)
//   c_d0 = (0.63 + 4.8 / sqrt(Re_p))^2                           (10)
//   Re_p = 2 rho_f R |u - v| / mu_f                              (11)
//
// Di Felice, R. (1994) The voidage function for fluid-particle interaction
// systems. Int. J. Multiphase Flow 20, 153-159. Re_p is the paper's (11):
// the slip |u - v| of the interstitial gas, without a porosity factor.
// The default law (gas.drag: di_felice).

#include <algorithm>
#include <cmath>

namespace pneumap {

inline double particle_reynolds(double rho_f, double mu_f, double radius, double slip) {
  return 2.0 * rho_f * radius * slip / mu_f;  // (11)
}

inline double di_felice_exponent(double re) {
  const double l = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * l * l);  // (9)
}

inline double single_sphere_drag_coefficient(double re) {
  const double a = 0.63 + 4.8 / std::sqrt(re);
  return a * a;  // (10)
}

// The drag per unit slip velocity, beta = |f_f| / |u - v| (kg/s), so that
// f_f = beta (u - v). Written with |u - v| = Re mu / (2 rho R), so that
// zero slip stays finite: c_d0 Re -> 4.8^2 as Re -> 0, and beta tends to
// 0.5 4.8^2 pi R mu / 2 eps^-chi.
inline double di_felice_beta(double rho_f, double mu_f, double radius, double porosity, double slip) {
  constexpr double tiny_reynolds = 1e-8;
  const double re = std::max(particle_reynolds(rho_f, mu_f, radius, slip), tiny_reynolds);
  const double cd0 = single_sphere_drag_coefficient(re);
  const double chi = di_felice_exponent(re);
  const double area = M_PI * radius * radius;
  // 0.5 cd0 rho pi R^2 |u - v|, written with Re so that slip -> 0 stays finite.
  const double beta0 = 0.5 * cd0 * area * re * mu_f / (2.0 * radius);
  return beta0 * std::pow(porosity, -chi);
}

}  // namespace pneumap
