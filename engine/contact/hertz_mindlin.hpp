#pragma once
// Hertz-Mindlin contact with no-slip tangential stiffness (the default
// Hertzian law of EDEM, LIGGGHTS and LAMMPS' granular hertz/material with
// mindlin): the normal force of two elastic spheres and the tangential
// stiffness of Mindlin's no-slip solution,
//
//   F_n = K delta^(3/2),        K   = 4/3 E* sqrt(R* )
//   k_t = kt0 delta^(1/2),      kt0 = 8 G* sqrt(R*)
//   1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,
//   1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2,
//   R* = R/2 for two equal spheres, R on a flat wall.
//
// The normal spring's local stiffness is dF/d delta = 3/2 K delta^(1/2).
// The tangential force is k_t(delta) xi with xi the displacement
// accumulated over the contact (LAMMPS' `mindlin`, not `mindlin_rescale`),
// capped by Coulomb's limit as for the linear law.
// An undamped impact at speed v lasts 2.87 (m*^2 / (R* E*^2 v))^(1/5) and
// reaches delta = (5 m* v^2 / (4 K))^(2/5): the collision time, and so the
// stable step, depend on the speed, which the scene names
// (contact.reference_speed).
//
// Damping (engine/contact/damping.hpp): ratio, restitution and tsuji give a
// dashpot proportional to the local critical damping, c delta^(1/4), whose
// restitution is the same at every speed (LocalDamping = true);
// coefficient gives a constant eta, whose restitution rises with speed (the
// spring stiffens with overlap; a constant eta is less of its critical damping).
// Contact onset (eq. 13): the spring grows as s^(3/2) with the time s in
// contact, the dashpot as s^(1/4) or s^0 (engine/contact/onset.hpp).

#include <algorithm>
#include <cmath>
#include <string_view>

#include "engine/contact/contact_state.hpp"
#include "engine/contact/damping.hpp"
#include "engine/contact/impact.hpp"
#include "engine/contact/partners.hpp"

namespace pneumap {

template <bool LocalDamping>
struct HertzMindlin {
  static constexpr NormalModel model = NormalModel::hertz;
  static constexpr int spring_onset_quarters = 6;                     // F ~ s^(3/2)
  static constexpr int dashpot_onset_quarters = LocalDamping ? 1 : 0;  // eta ~ s^(1/4) or constant
  static constexpr std::string_view stiffness_key = "youngs_modulus";   // E, Pa
  static constexpr bool constant_dashpot = !LocalDamping;              // eta_n ~ delta^(1/4) with local damping

  double K = 0;          // N/m^(3/2)
  double kt0 = 0;        // N/m^(3/2)
  double cn = 0, ct = 0;  // N s/m^(5/4) (LocalDamping: eta = c delta^(1/4)), else N s/m
  double e_star = 0, r_star = 0;  // Pa, m: for the figures
  SurfaceCoefficients surface;

  // Whether this type is the law a scene's block asks for.
  static bool describes(const ContactLaw& law) {
    return law.model == NormalModel::hertz && (law.damping_is != DampingIs::coefficient) == LocalDamping;
  }

  static HertzMindlin resolve(const ContactLaw& law, const ContactPartners& p) {
    const auto compliance = [](const ContactLaw& m) { return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus; };
    const auto shear_compliance = [](const ContactLaw& m) {
      return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
    };
    HertzMindlin c;
    c.e_star = 1.0 / (compliance(*p.particle) + compliance(*p.other));
    const double g_star = 1.0 / (shear_compliance(*p.particle) + shear_compliance(*p.other));
    c.r_star = p.r_eff;
    c.K = 4.0 / 3.0 * c.e_star * std::sqrt(p.r_eff);
    c.kt0 = 8.0 * g_star * std::sqrt(p.r_eff);
    if constexpr (LocalDamping) {
      if (law.damping_is == DampingIs::tsuji) {
        // Tsuji: eta = alpha sqrt(m K) delta^(1/4), and kt0 in place of K.
        c.cn = law.damping * std::sqrt(p.particle_mass * c.K);
        c.ct = law.damping * std::sqrt(p.particle_mass * c.kt0);
      } else {
        // eta = zeta 2 sqrt(m_eff dF/d delta) = zeta 2 sqrt(3/2 m_eff K) delta^(1/4),
        // and with kt in place of dF/d delta for the tangential dashpot.
        const double zeta =
            law.damping_is == DampingIs::restitution ? hertz_damping_ratio(law.damping) : law.damping;
        c.cn = 2.0 * zeta * std::sqrt(1.5 * p.m_eff * c.K);
        c.ct = 2.0 * zeta * std::sqrt(p.m_eff * c.kt0);
      }
    } else {
      c.cn = c.ct = law.damping;  // damping_is: coefficient
    }
    c.surface = {law.friction, law.cohesion, law.rolling_friction, p.m_eff, p.m_t};
    return c;
  }

  [[gnu::always_inline]] ContactState at(double delta) const {
    const double root = std::sqrt(delta);
    ContactState s{K * delta * root, kt0 * root, cn, ct};
    if constexpr (LocalDamping) {
      const double quarter = std::sqrt(root);
      s.eta_n *= quarter;
      s.eta_t *= quarter;
    }
    return s;
  }
  double normal_stiffness(double delta) const { return 1.5 * K * std::sqrt(delta); }
  // The normal spring's 2/5 K delta^(5/2) and the tangential 1/2 k_t(delta) xi^2.
  double elastic_energy(double delta, double xi) const {
    return 0.4 * K * delta * delta * std::sqrt(delta) + 0.5 * kt0 * std::sqrt(delta) * xi * xi;
  }
  double peak_overlap(double speed) const { return std::pow(1.25 * surface.m_eff * speed * speed / K, 0.4); }
  // The approach speed whose (damped) impact reaches this overlap: the
  // undamped inverse, corrected by the damped impact's share of the
  // undamped peak (integrate_impact; a constant share at a given damping
  // ratio, so the corrections settle at once).
  double speed_for_peak(double peak) const {
    const auto undamped_speed = [&](double x) { return std::sqrt(K * x * x * std::sqrt(x) / (1.25 * surface.m_eff)); };
    double v = undamped_speed(peak);
    for (int k = 0; k < 3 && v > 0 && std::isfinite(v); ++k) {
      const double share = impact(v).peak_overlap / peak_overlap(v);
      if (!(share > 0)) break;
      v = undamped_speed(peak / share);
    }
    return v;
  }
  // K (so E*, so both Young's moduli) would have to grow by this for an
  // impact that reached `peak` to go no deeper than `held`: the peak goes
  // as K^(-2/5).
  double stiffening_to_hold(double peak, double held) const { return std::pow(peak / held, 2.5); }
  static double stiffness_of(const ContactLaw& law) { return law.youngs_modulus; }
  static constexpr std::string_view stiffness_unit = "Pa";
  // The undamped duration 2.87 (m*^2 / (R* E*^2 v))^(1/5).
  double undamped_duration(double speed) const {
    const double m = surface.m_eff;
    return 2.87 * std::pow(m * m / (r_star * e_star * e_star * speed), 0.2);
  }
  ImpactFigures impact(double speed) const {
    return integrate_impact(*this, surface.m_eff, speed, undamped_duration(speed));
  }
};

}  // namespace pneumap
