#pragma once
// The paper's contact law, eqs. (3)-(6): linear normal and tangential
// springs with constant dashpots (Cundall & Strack 1979).
//
//   f_cn = -kappa_n delta_n n          (3)     f_ct = -kappa_t delta_t t   (4)
//   f_dn = -eta_n (v_r . n) n          (5)     f_dt = -eta_t v_t          (6)
//
// A head-on impact is a damped linear oscillator: it lasts pi/omega_d,
// omega_d = omega_0 sqrt(1 - zeta^2), omega_0 = sqrt(kappa_n / m_eff), and
// returns e = exp(-pi zeta / sqrt(1 - zeta^2)), whatever the speed.
// Contact onset (eq. 13): the spring grows as s^1 with the time s in
// contact, the dashpot as s^0 (engine/contact/onset.hpp).

#include <cmath>
#include <numbers>
#include <string_view>

#include "engine/contact/contact_state.hpp"
#include "engine/contact/damping.hpp"
#include "engine/contact/impact.hpp"
#include "engine/contact/partners.hpp"

namespace pneumap {

struct LinearSpringDashpot {
  static constexpr NormalModel model = NormalModel::linear;
  static constexpr int spring_onset_quarters = 4;   // F ~ s^1
  static constexpr int dashpot_onset_quarters = 0;  // eta constant
  static constexpr std::string_view stiffness_key = "stiffness";  // kappa_n, N/m
  static constexpr bool constant_dashpot = true;                  // eta_n whatever the overlap

  double kn = 0, kt = 0;        // N/m
  double eta_n = 0, eta_t = 0;  // N s/m
  SurfaceCoefficients surface;

  // Whether this type is the law a scene's block asks for.
  static bool describes(const ContactLaw& law) { return law.model == NormalModel::linear; }

  static LinearSpringDashpot resolve(const ContactLaw& law, const ContactPartners& p) {
    LinearSpringDashpot c;
    c.kn = law.stiffness;
    c.kt = law.tangential_stiffness;
    const auto eta = [&](double kappa) {
      switch (law.damping_is) {
        case DampingIs::coefficient: return law.damping;
        case DampingIs::restitution: return linear_damping_ratio(law.damping) * 2.0 * std::sqrt(p.m_eff * kappa);
        case DampingIs::tsuji: return law.damping * std::sqrt(p.particle_mass * kappa);
        case DampingIs::ratio: break;
      }
      return law.damping * 2.0 * std::sqrt(p.m_eff * kappa);
    };
    c.eta_n = eta(c.kn);
    c.eta_t = eta(c.kt);
    c.surface = {law.friction, law.cohesion, law.rolling_friction, p.m_eff, p.m_t};
    return c;
  }

  [[gnu::always_inline]] ContactState at(double delta) const { return {kn * delta, kt, eta_n, eta_t}; }
  double normal_stiffness(double) const { return kn; }
  double elastic_energy(double delta, double xi) const { return 0.5 * kn * delta * delta + 0.5 * kt * xi * xi; }
  // The deepest overlap of an undamped impact at this approach speed.
  double peak_overlap(double speed) const { return speed * std::sqrt(surface.m_eff / kn); }
  // The deepest overlap of the damped impact, per unit of approach speed,
  // and the speed whose impact reaches a given overlap. The overlap x = v/omega_d e^(-zeta omega_0 t) sin(omega_d t) peaks where
  // tan(omega_d t) = sqrt(1 - zeta^2) / zeta, at v/omega_0 times
  // exp(-zeta / sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2) / zeta)) (0.636 at
  // zeta 0.35); overdamped, atanh for atan (1/e at zeta 1).
  double damped_peak_per_speed() const {
    const double zeta = eta_n / (2.0 * std::sqrt(surface.m_eff * kn));
    const double q = std::sqrt(std::abs(1.0 - zeta * zeta));
    const double damped = zeta < 1.0   ? std::exp(-zeta / q * std::atan2(q, zeta))
                          : zeta > 1.0 ? std::exp(-zeta / q * std::atanh(q / zeta))
                                       : std::exp(-1.0);
    return damped * std::sqrt(surface.m_eff / kn);
  }
  double speed_for_peak(double peak) const { return peak / damped_peak_per_speed(); }
  // By what factor kappa_n would have to grow for an impact that reached
  // `peak` to go no deeper than `held`: the peak goes as 1/sqrt(kappa_n)
  // at a given damping ratio.
  double stiffening_to_hold(double peak, double held) const { return (peak / held) * (peak / held); }
  static double stiffness_of(const ContactLaw& law) { return law.stiffness; }
  static constexpr std::string_view stiffness_unit = "N/m";

  ImpactFigures impact(double speed) const {
    const double omega_0 = std::sqrt(kn / surface.m_eff);
    const double zeta = eta_n / (2.0 * std::sqrt(surface.m_eff * kn));
    ImpactFigures f;
    f.restitution = linear_restitution(zeta);
    f.duration = zeta < 1.0 ? std::numbers::pi / (omega_0 * std::sqrt(1.0 - zeta * zeta))
                            : std::numbers::pi / omega_0;  // overdamped: no rebound
    f.peak_overlap = speed * damped_peak_per_speed();
    return f;
  }
};

}  // namespace pneumap
