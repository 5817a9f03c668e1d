#include "stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace pneumap {

// Largest stable step of an explicit second-order scheme on a damped
// oscillator x'' + 2 zeta omega x' + omega^2 x = 0: omega dt < 2 (sqrt(1 + zeta^2) - zeta),
// written 2 / (sqrt(1 + zeta^2) + zeta) so that a large zeta does not
// cancel it to 0 (nor zeta^2 overflow: hypot).
static double oscillator_dt_limit(double omega, double zeta) {
  return 2.0 / (omega * (std::hypot(1.0, zeta) + zeta));
}

ContactTimes contact_times(const ContactModel& model, double speed, double inertia_per_mass_r2) {
  return std::visit(
      [&](const auto& law) {
        ContactTimes t;
        const double m_eff = law.surface.m_eff;
        const ImpactFigures impact = law.impact(speed);
        const double peak = law.peak_overlap(speed);
        const ContactState s = law.at(peak);
        const double kn = law.normal_stiffness(peak);
        t.impact_speed = speed;
        t.omega_0 = std::sqrt(kn / m_eff);
        t.damping_ratio = s.eta_n / (2.0 * std::sqrt(m_eff * kn));
        t.collision_time = impact.duration;
        t.restitution = impact.restitution;
        double limit = oscillator_dt_limit(t.omega_0, t.damping_ratio);
        // Tangential mode: the contact point of a sphere moves with an effective
        // mass m_eff / (1 + m R^2 / I) = m_eff * I/(I + m R^2), so it rings faster.
        if (s.kt > 0 && law.surface.has_tangential()) {
          const double m_t = m_eff * inertia_per_mass_r2 / (1.0 + inertia_per_mass_r2);
          const double omega_t = std::sqrt(s.kt / m_t);
          const double zeta_t = s.eta_t / (2.0 * std::sqrt(m_t * s.kt));
          limit = std::min(limit, oscillator_dt_limit(omega_t, zeta_t));
        }
        t.critical_dt = limit;
        return t;
      },
      model);
}

// A particle in a close-packed plane spinning against its six contacts:
// I w'' = -6 R^2 (kt w + eta_t w'). Its frequency is sqrt(6 kt R^2 / I),
// about 1.5 times the pair's tangential one, and its damping ratio near 1
// at Table 1's values, which makes it the strictest limit of a dense bed.
// (kt and eta_t of the pair law at its stiffest state.)
static double packed_rotation_limit(const ContactModel& pair, double speed, double m, double i_over_mr2) {
  return std::visit(
      [&](const auto& law) {
        const ContactState s = law.at(law.peak_overlap(speed));
        if (!law.surface.has_tangential() || s.kt <= 0) return std::numeric_limits<double>::infinity();
        constexpr double contacts = 6.0;
        const double inertia_over_r2 = i_over_mr2 * m;  // I / R^2
        const double omega = std::sqrt(contacts * s.kt / inertia_over_r2);
        const double zeta = contacts * s.eta_t / inertia_over_r2 / (2.0 * omega);
        return oscillator_dt_limit(omega, zeta);
      },
      pair);
}

StabilityFigures stability_figures(const SceneParams& s) {
  StabilityFigures f;
  const double m = particle_mass(s.particles);
  const double r = 0.5 * s.particles.diameter;
  const double i_over_mr2 = particle_inertia(s.particles) / (m * r * r);
  const ContactModel pair = pair_contact_model(s);
  f.pair = contact_times(pair, s.contact.reference_speed, i_over_mr2);
  f.wall = contact_times(wall_contact_model(s), s.wall.reference_speed, i_over_mr2);
  f.collision_time = std::min(f.pair.collision_time, f.wall.collision_time);
  f.packed_normal_dt = f.pair.critical_dt / close_packing_frequency_factor;
  f.packed_rotation_dt = packed_rotation_limit(pair, s.contact.reference_speed, m, i_over_mr2);
  struct Limit {
    double dt;
    const char* mode;
    double tc;
  };
  const Limit limits[] = {
      {f.packed_normal_dt, "particle-particle contact in a close-packed bed", f.pair.collision_time},
      {f.packed_rotation_dt, "particle spin against six particle-particle contacts", f.pair.collision_time},
      {f.wall.critical_dt, "particle-wall contact", f.wall.collision_time},
  };
  const Limit* lowest = &limits[0];
  for (const Limit& l : limits)
    if (l.dt < lowest->dt) lowest = &l;
  f.critical_dt = lowest->dt;
  f.limiting_mode = lowest->mode;
  f.limiting_collision_time = lowest->tc;
  f.recommended_dt = std::min(f.collision_time / s.time.steps_per_collision, f.critical_dt);
  f.dt = s.time.dt;
  f.dt_over_collision_time = f.dt / f.collision_time;
  return f;
}

}  // namespace pneumap
