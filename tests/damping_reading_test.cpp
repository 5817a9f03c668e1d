// Damping in the user's terms (engine/contact/damping.hpp): each reading of
// `damping_is` must give, in an impact run through the engine, the
// restitution it promises, for both normal laws, at a pair and at a wall.
//
// Tolerance: 1 % of e. At dt = tc/200 even the first-order drift dashpot
// (engine/contact/dashpot_velocity.hpp) is off by only about zeta/200 of e; a reading that used the
// wrong mass (m for m_eff) or the wrong spring misses by 10 % or more.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "engine/contact/damping.hpp"
#include "engine/contact/impact.hpp"
#include "impacts.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

SceneParams scene(NormalModel model, DampingIs reading, double damping, double speed) {
  SceneParams s = bare_scene();
  s.contact.model = model;
  s.contact.damping = damping;
  s.contact.damping_is = reading;
  s.contact.friction = 0;
  s.contact.reference_speed = speed;
  s.wall = s.contact;
  s.time.contact_onset = true;
  s.time.dt = stability_figures(s).collision_time / 200;
  return s;
}

double pair_restitution(const SceneParams& s, double v) {
  double e = 0;
  for (int k = 0; k < 4; ++k) e += head_on(s, v, (k + 0.5) / 4).restitution / 4;
  return e;
}
double wall_restitution(const SceneParams& s, double v) { return wall_impact(s, 0.0, v).vy / v; }

void expect_restitution(const char* what, double got, double expected) {
  std::printf("%-44s e %.5f expected %.5f (%+.2f %%)\n", what, got, expected, 100 * (got / expected - 1));
  EXPECT_NEAR(got, expected, 0.01 * expected) << what;
}

// The linear oscillator's e = exp(-pi zeta / sqrt(1 - zeta^2)), written out.
std::string fmt_speed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " at %g m/s", v);
  return buf;
}

double oscillator_e(double zeta) { return std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)); }

TEST(DampingReading, LinearRestitutionIsTheRestitution) {
  for (double e : {0.2, 0.5, 0.9}) {
    const SceneParams s = scene(NormalModel::linear, DampingIs::restitution, e, 1.0);
    expect_restitution("linear, restitution, pair", pair_restitution(s, 1.0), e);
    expect_restitution("linear, restitution, wall", wall_restitution(s, 1.0), e);
  }
}

TEST(DampingReading, LinearRatioIsAFractionOfCritical) {
  const SceneParams s = scene(NormalModel::linear, DampingIs::ratio, 0.35, 1.0);
  expect_restitution("linear, ratio 0.35, pair", pair_restitution(s, 1.0), oscillator_e(0.35));
  expect_restitution("linear, ratio 0.35, wall", wall_restitution(s, 1.0), oscillator_e(0.35));
  EXPECT_NEAR(oscillator_e(0.35), 0.309, 5e-4);  // Table 1's reading today
}

// eta = alpha sqrt(m kappa), m the particle's mass: zeta = alpha sqrt(m) /
// (2 sqrt(m_eff)), alpha / sqrt(2) for a pair and alpha / 2 at a wall.
// Table 1's 0.35 so read gives 0.448 and 0.572 (issue 13's figures).
TEST(DampingReading, LinearTsujiAlpha) {
  const SceneParams s = scene(NormalModel::linear, DampingIs::tsuji, 0.35, 1.0);
  const double pair = oscillator_e(0.35 / std::sqrt(2.0)), wall = oscillator_e(0.35 / 2);
  EXPECT_NEAR(pair, 0.448, 5e-4);
  EXPECT_NEAR(wall, 0.572, 5e-4);
  expect_restitution("linear, tsuji 0.35, pair", pair_restitution(s, 1.0), pair);
  expect_restitution("linear, tsuji 0.35, wall", wall_restitution(s, 1.0), wall);
}

// eta in N s/m: zeta = eta / (2 sqrt(m_eff k)).
TEST(DampingReading, LinearCoefficientInNewtonSecondsPerMetre) {
  const SceneParams s = scene(NormalModel::linear, DampingIs::coefficient, 0.05, 1.0);
  const double m = particle_mass(s.particles), k = s.contact.stiffness;
  expect_restitution("linear, coefficient 0.05 N s/m, pair", pair_restitution(s, 1.0),
                     oscillator_e(0.05 / (2 * std::sqrt(0.5 * m * k))));
  expect_restitution("linear, coefficient 0.05 N s/m, wall", wall_restitution(s, 1.0),
                     oscillator_e(0.05 / (2 * std::sqrt(m * k))));
}

// Hertz with a dashpot proportional to its local critical damping: the
// restitution is the same at every speed, so `restitution` holds over two
// decades of impact speed.
TEST(DampingReading, HertzRestitutionIsTheRestitutionAtEverySpeed) {
  for (double e : {0.3, 0.6, 0.9})
    for (double v : {0.1, 1.0, 10.0}) {
      const SceneParams s = scene(NormalModel::hertz, DampingIs::restitution, e, v);
      const std::string at = fmt_speed(v);
      expect_restitution(("hertz, restitution, pair" + at).c_str(), pair_restitution(s, v), e);
      expect_restitution(("hertz, restitution, wall" + at).c_str(), wall_restitution(s, v), e);
    }
}

// The Hertz law's restitution of a damping ratio, from its dimensionless
// impact (damping.cpp), is what the engine's impacts give; Tsuji's alpha is
// the ratio alpha sqrt(m K) / (2 sqrt(3/2 m_eff K)): alpha / sqrt(3) for a
// pair, alpha / sqrt(6) at a wall.
TEST(DampingReading, HertzRatioAndTsuji) {
  const double v = 2.0;
  const SceneParams ratio = scene(NormalModel::hertz, DampingIs::ratio, 0.2, v);
  expect_restitution("hertz, ratio 0.2, pair", pair_restitution(ratio, v), hertz_restitution(0.2));
  expect_restitution("hertz, ratio 0.2, wall", wall_restitution(ratio, v), hertz_restitution(0.2));
  const SceneParams tsuji = scene(NormalModel::hertz, DampingIs::tsuji, 0.35, v);
  expect_restitution("hertz, tsuji 0.35, pair", pair_restitution(tsuji, v), hertz_restitution(0.35 / std::sqrt(3.0)));
  expect_restitution("hertz, tsuji 0.35, wall", wall_restitution(tsuji, v), hertz_restitution(0.35 / std::sqrt(6.0)));
  // The relation itself: no damping, no loss; more damping, less rebound.
  EXPECT_NEAR(hertz_restitution(0.0), 1.0, 1e-6);
  EXPECT_GT(hertz_restitution(0.1), hertz_restitution(0.2));
  EXPECT_NEAR(hertz_restitution(hertz_damping_ratio(0.45)), 0.45, 1e-9);
}

// A constant dashpot on a Hertz spring: the restitution rises with speed
// (the spring stiffens with overlap, so a constant eta is a smaller
// fraction of its critical damping); the reference is the same impact
// integrated finely, written here with its own force law.
struct HertzConstantDashpot {
  double K, eta;
  ContactState at(double x) const { return {K * x * std::sqrt(x), 0.0, eta, 0.0}; }
};

TEST(DampingReading, HertzCoefficientRisesWithSpeed) {
  double previous = 0.0;
  for (double v : {0.1, 1.0, 10.0}) {
    const SceneParams s = scene(NormalModel::hertz, DampingIs::coefficient, 0.002, v);
    const double m = particle_mass(s.particles), R = radius(s);
    const double e_star = 1.0e9 / (2 * (1 - 0.09));
    const HertzConstantDashpot pair{4.0 / 3.0 * e_star * std::sqrt(0.5 * R), 0.002};
    const double tc = 2.87 * std::pow(0.25 * m * m / (0.5 * R * e_star * e_star * v), 0.2);
    const double expected = integrate_impact(pair, 0.5 * m, v, tc).restitution;
    const double got = pair_restitution(s, v);
    expect_restitution(("hertz, coefficient 0.002 N s/m, pair" + fmt_speed(v)).c_str(), got, expected);
    EXPECT_GT(expected, previous);
    previous = expected;
  }
}

}  // namespace
}  // namespace pneumap::test
