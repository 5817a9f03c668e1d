// The Hertz-Mindlin law (engine/contact/hertz_mindlin.hpp) against Hertz's
// impact: contact duration 2.87 (m*^2 / (R* E*^2 v))^(1/5) over two decades
// of impact speed, elastic rebound, the energy held through an impact,
// Mindlin's tangential stiffness, and a wall of another material.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/contact/contact_model.hpp"
#include "impacts.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

// Polypropylene-like particles of Table 1's size: E = 1 GPa, nu = 0.3.
SceneParams hertz_scene(double speed, double fraction_of_collision = 1.0 / 200) {
  SceneParams s = bare_scene();
  s.contact.model = NormalModel::hertz;
  s.contact.youngs_modulus = 1.0e9;
  s.contact.poisson_ratio = 0.3;
  s.contact.damping = 0;
  s.contact.friction = 0;
  s.contact.reference_speed = speed;
  s.wall = s.contact;
  s.time.contact_onset = true;
  s.time.dt = stability_figures(s).collision_time * fraction_of_collision;
  return s;
}

// Hertz's duration of an elastic impact, written out.
double hertz_duration(double m_star, double r_star, double e_star, double v) {
  return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
}

double pair_e_star(const ContactLaw& c) { return c.youngs_modulus / (2 * (1 - c.poisson_ratio * c.poisson_ratio)); }

// dt = tc/200: the crossings are located to a fraction of a step, 0.5 % of
// tc; 2.87 is the rounded 2.868 (0.06 %). A law with the wrong exponent,
// E* or R* misses by the 1/5 power of its error: a factor 2 in E* is 24 %.
TEST(HertzContact, DurationIsHertzsOverTwoDecadesOfSpeed) {
  for (double v : {0.1, 0.3, 1.0, 3.0, 10.0}) {
    const SceneParams s = hertz_scene(v);
    const double m = particle_mass(s.particles), R = radius(s);
    const double expected = hertz_duration(0.5 * m, 0.5 * R, pair_e_star(s.contact), v);
    double duration = 0, restitution = 0;
    constexpr int phases = 4;
    for (int k = 0; k < phases; ++k) {
      const Impact im = head_on(s, v, (k + 0.5) / phases);
      duration += im.duration / phases;
      restitution += im.restitution / phases;
    }
    std::printf("hertz pair at %5.2f m/s: duration %.5e s, 2.87(...)^(1/5) %.5e s (%+.3f %%), restitution %.5f\n", v,
                duration, expected, 100 * (duration / expected - 1), restitution);
    EXPECT_NEAR(duration, expected, 0.01 * expected) << v << " m/s";
    // Undamped: the rebound returns the approach speed (onset keeps the
    // partial steps' impulse exact to second order).
    EXPECT_NEAR(restitution, 1.0, 0.01) << v << " m/s";
  }
}

// A steel wall under a polymer particle: 1/E* = (1 - nu_p^2)/E_p + (1 - nu_w^2)/E_w,
// R* = R, m* = m.
TEST(HertzContact, WallOfItsOwnMaterial) {
  for (double v : {0.1, 1.0, 10.0}) {
    SceneParams s = hertz_scene(v);
    s.wall.youngs_modulus = 2.0e11;
    s.wall.poisson_ratio = 0.29;
    s.time.dt = stability_figures(s).collision_time / 200;
    const double m = particle_mass(s.particles), R = radius(s);
    const double e_star = 1.0 / ((1 - 0.09) / 1.0e9 + (1 - 0.29 * 0.29) / 2.0e11);
    const double expected = hertz_duration(m, R, e_star, v);
    const WallImpact im = wall_impact(s, 0.0, v);
    std::printf("hertz on steel at %5.2f m/s: duration %.5e s, formula %.5e s (%+.3f %%), restitution %.5f\n", v,
                im.duration, expected, 100 * (im.duration / expected - 1), im.vy / v);
    EXPECT_NEAR(im.duration, expected, 0.01 * expected) << v << " m/s";
    EXPECT_NEAR(im.vy / v, 1.0, 0.01) << v << " m/s";
  }
}

// The law's own figure (a fine Runge-Kutta impact, engine/contact/impact.hpp)
// is what dt: auto and pneumap check quote: it must be Hertz's to the
// rounding of 2.87 (0.06 %) plus the integration's error.
TEST(HertzContact, QuotedCollisionTimeIsHertzs) {
  for (double v : {0.1, 1.0, 10.0}) {
    const SceneParams s = hertz_scene(v);
    const double m = particle_mass(s.particles), R = radius(s);
    const double expected = hertz_duration(0.5 * m, 0.5 * R, pair_e_star(s.contact), v);
    const StabilityFigures f = stability_figures(s);
    EXPECT_NEAR(f.pair.collision_time, expected, 2e-3 * expected) << v;
    EXPECT_NEAR(f.pair.restitution, 1.0, 1e-6) << v;
    EXPECT_DOUBLE_EQ(f.pair.impact_speed, v);
  }
}

// F = 4/3 E* sqrt(R*) delta^(3/2) and Mindlin's k_t = 8 G* sqrt(R* delta),
// 1/G* = 2 * 2 (2 - nu)(1 + nu) / E for two spheres of one material.
TEST(HertzContact, NormalForceAndMindlinStiffness) {
  const SceneParams s = hertz_scene(1.0);
  const auto law = std::get<HertzMindlin<true>>(pair_contact_model(s));
  const double E = 1.0e9, nu = 0.3, r_star = 0.5 * radius(s);
  const double e_star = E / (2 * (1 - nu * nu));
  const double g_star = E / (4 * (2 - nu) * (1 + nu));
  for (double delta : {1e-7, 1e-6, 1e-5}) {
    const ContactState st = law.at(delta);
    EXPECT_NEAR(st.fn_spring, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5), 1e-12 * st.fn_spring);
    EXPECT_NEAR(st.kt, 8 * g_star * std::sqrt(r_star * delta), 1e-12 * st.kt);
  }
}

// Kinetic plus elastic energy, 2/5 K delta^(5/2), through one elastic
// impact at dt = tc/200: Verlet holds it to O(dt^2), ~1e-4; a wrong
// elastic energy (1/2 instead of 2/5, say) is off by 25 % at peak overlap.
TEST(HertzContact, EnergyHeldThroughAnImpact) {
  SceneParams s = hertz_scene(1.0);
  const double R = radius(s), yc = 0.5 * s.pipe.diameter;
  set_particles(s, {{0.1 - R - 0.05 * R, yc, 0.5, 0, 0}, {0.1 + R + 0.05 * R, yc, -0.5, 0, 0}});
  Simulation sim(s, s.particles.list);
  const double e0 = sim.total_energy();
  double worst = 0, deepest = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(sim.total_energy() / e0 - 1));
    deepest = std::max(deepest, sim.watch().max_overlap_ratio);
  }
  std::printf("hertz impact: worst relative energy error %.3e, deepest overlap %.3e d\n", worst, deepest);
  EXPECT_GT(deepest, 1e-3);  // the impact happened
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace pneumap::test
