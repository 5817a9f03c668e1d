#pragma once
// Lift and the fluid torque on a sphere (beyond the paper: `gas.lift`,
// `gas.fluid_torque`), in the plane of the pseudo-3D pipe, where every
// rotation is about z. With w = u - v the slip, omega_f = du_y/dx - du_x/dy
// the gas vorticity at the centre and omega the particle's spin:
//
// Magnus lift, from the particle's spin relative to the gas,
// Omega = omega_f / 2 - omega (Rubinow & Keller 1961; coefficient of
// Oesterle & Bui Dinh 1998, fitted for Re_p < 140):
//   F_M = pi/8 rho d^2 C_LR |w| (Omega/|Omega| x w),
//   C_LR = 0.45 + (Re_r / Re_p - 0.45) exp(-0.05684 Re_r^0.4 Re_p^0.3),
//   Re_p = rho d |w| / mu, Re_r = rho d^2 |Omega| / mu;
// at small Re C_LR -> Re_r / Re_p and F_M -> pi/8 rho d^3 Omega x w.
//
// Saffman lift, from the gas's shear (Saffman 1965, 1968; Mei 1992's
// correction for finite Re_p):
//   F_S = 1.615 d^2 (rho mu)^(1/2) |omega_f|^(-1/2) f (w x omega_f),
//   f = (1 - 0.3314 b^(1/2)) exp(-Re_p / 10) + 0.3314 b^(1/2)   (Re_p <= 40),
//   f = 0.0524 (b Re_p)^(1/2)                                     (Re_p > 40),
//   b = Re_s / (2 Re_p), Re_s = rho d^2 |omega_f| / mu.
//
// The fluid torque, which must come with Magnus lift or nothing ever slows
// a spin (Dennis, Singh & Ingham 1980):
//   T = rho/2 (d/2)^5 C_R |Omega| Omega,
//   C_R = 64 pi / Re_r (Re_r <= 32), 12.9 / Re_r^(1/2) + 128.4 / Re_r (above);
// at small Re_r T -> 8 pi mu (d/2)^3 Omega, Stokes's.
//
// Beyond their fits (the paper's particles slip at Re_p of several hundred
// and spin at Re_r of thousands off a wall) the formulas are extrapolated
// as written. Each is a coefficient taken at the fluid step, like the drag's
// beta (engine/coupling/coupling.hpp), and applied at every DEM step with
// the particle's slip and spin of that step.

#include <cmath>
#include <numbers>

namespace pneumap {

struct LiftModels {
  bool magnus = false;
  bool saffman_mei = false;
  bool fluid_torque = false;
  bool any() const { return magnus || saffman_mei || fluid_torque; }
};

// C_LR of Oesterle & Bui Dinh (1998).
inline double magnus_lift_coefficient(double re_p, double re_r) {
  if (re_p <= 0.0) return 0.0;
  return 0.45 + (re_r / re_p - 0.45) * std::exp(-0.05684 * std::pow(re_r, 0.4) * std::pow(re_p, 0.3));
}

// Mei's (1992) f: the ratio of the lift at Re_p to Saffman's.
inline double saffman_mei_factor(double re_p, double re_s) {
  if (re_p <= 0.0) return 1.0;
  const double b = 0.5 * re_s / re_p;
  if (re_p <= 40.0) {
    const double a = 0.3314 * std::sqrt(b);
    return (1.0 - a) * std::exp(-0.1 * re_p) + a;
  }
  return 0.0524 * std::sqrt(b * re_p);
}

// C_R of Dennis, Singh & Ingham (1980).
inline double rotational_drag_coefficient(double re_r) {
  if (re_r <= 32.0) return 64.0 * std::numbers::pi / re_r;
  return 12.9 / std::sqrt(re_r) + 128.4 / re_r;
}

// The coefficients of one particle at a fluid step: F_M = magnus * sign(Omega)
// (-w_y, w_x) |w|-free (magnus holds pi/8 rho d^2 C_LR, times |w| when
// applied); F_S = saffman * (w_y, -w_x) omega_f-signed (saffman holds
// 1.615 d^2 (rho mu)^(1/2) |omega_f|^(-1/2) f omega_f); T = torque * Omega
// (torque holds rho/2 (d/2)^5 C_R |Omega|, the Stokes limit at Omega = 0).
struct LiftCoefficients {
  double magnus = 0, saffman = 0, torque = 0;
};

inline LiftCoefficients lift_coefficients(const LiftModels& m, double rho, double mu, double d, double slip,
                                          double omega_f, double spin) {
  LiftCoefficients c;
  const double re_p = rho * d * slip / mu;
  const double rel = std::abs(0.5 * omega_f - spin);
  const double re_r = rho * d * d * rel / mu;
  if (m.magnus) c.magnus = std::numbers::pi / 8.0 * rho * d * d * magnus_lift_coefficient(re_p, re_r);
  if (m.saffman_mei && omega_f != 0.0) {
    const double re_s = rho * d * d * std::abs(omega_f) / mu;
    c.saffman = 1.615 * d * d * std::sqrt(rho * mu / std::abs(omega_f)) * saffman_mei_factor(re_p, re_s) * omega_f;
  }
  if (m.fluid_torque) {
    const double R = 0.5 * d;
    // C_R |Omega| at Re_r <= 32 is 64 pi mu / (rho d^2): finite at rest.
    const double cr_rel = re_r <= 32.0 ? 64.0 * std::numbers::pi * mu / (rho * d * d)
                                       : rotational_drag_coefficient(re_r) * rel;
    c.torque = 0.5 * rho * std::pow(R, 5) * cr_rel;
  }
  return c;
}

// The forces and torque of one DEM step from the coefficients, the slip
// (wx, wy), the gas vorticity and the spin of that step.
inline void lift_forces(const LiftCoefficients& c, double wx, double wy, double omega_f, double spin, double& fx,
                        double& fy, double& torque) {
  const double rel = 0.5 * omega_f - spin;
  const double slip = std::sqrt(wx * wx + wy * wy);
  const double s = rel > 0.0 ? 1.0 : rel < 0.0 ? -1.0 : 0.0;
  fx = -c.magnus * slip * s * wy + c.saffman * wy;
  fy = c.magnus * slip * s * wx - c.saffman * wx;
  torque = c.torque * rel;
}

}  // namespace pneumap
