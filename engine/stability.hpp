#pragma once
// Time-step figures of a scene's contact laws, before a run.
//
// collision_time is the duration of a binary impact (linear law: pi/omega_d
// with omega_d = omega_0 sqrt(1 - zeta^2), omega_0 = sqrt(kappa_n / m_eff),
// m_eff = m/2 for a pair, m against a wall; a Hertz law's depends on the
// impact speed and is taken at the law's reference_speed). It is the time
// scale every dt is measured against. critical_dt is the largest dt the
// explicit integrators can take without the contact oscillation growing,
// taken at the stiffest state of the impact (for Hertz, its deepest overlap
// at the reference speed).

#include <string>

#include "engine/contact/contact_model.hpp"
#include "params.hpp"

namespace pneumap {

struct ContactTimes {
  double impact_speed = 0;    // m/s, the speed the figures are for
  double omega_0 = 0;         // rad/s, undamped normal frequency (at the deepest overlap)
  double damping_ratio = 0;   // zeta of the normal mode (likewise)
  double collision_time = 0;  // s, duration of a head-on impact at impact_speed
  double restitution = 0;     // of that impact; 0 if overdamped
  double critical_dt = 0;     // s, stability limit of this contact, normal and tangential
};

ContactTimes contact_times(const ContactModel& law, double impact_speed, double inertia_per_mass_r2);

// Why a run went unstable: beyond half a diameter of overlap the contact
// normal, taken from the centres, no longer describes the contact, and
// particles pass through one another.
inline constexpr double unstable_overlap_ratio = 0.5;

// The most steps a run may take: its step counter and its time, that count
// times dt, are exact in a double up to 2^53.
inline constexpr double most_steps = 9007199254740992.0;

struct StabilityFigures {
  ContactTimes pair;
  ContactTimes wall;
  double collision_time = 0;  // s, the shorter of pair and wall
  double critical_dt = 0;     // s, the smallest of the limits below
  // Limits of a particle held in a close-packed plane (six contacts):
  double packed_normal_dt = 0;    // s, the pair's normal limit / close_packing_frequency_factor
  double packed_rotation_dt = 0;  // s, its spin against six tangential springs and dashpots
  std::string limiting_mode;      // which of the limits sets critical_dt, in words
  double limiting_collision_time = 0;  // s, collision time of the law that limits
  double recommended_dt = 0;  // s, what dt: auto gives
  double dt = 0;              // s, the chosen one
  double dt_over_collision_time = 0;
};

// Close-packed plane: each particle has six neighbours. The highest normal-mode frequency of a hexagonal
// packing is sqrt(3) times that of an isolated pair (dynamical matrix bound,
// sum over 3 lattice directions of 4 n n^T = 6 I against 2 I for a pair), so
// a dense bed needs dt smaller by that factor than one contact alone.
inline constexpr double close_packing_frequency_factor = 1.7320508075688772;

// dt: auto = collision_time / time.steps_per_collision (TimeParams), or
// the critical dt if that is smaller.

// Figures for a scene; uses s.time.dt as the chosen dt (0 if not yet known).
StabilityFigures stability_figures(const SceneParams& s);

}  // namespace pneumap
