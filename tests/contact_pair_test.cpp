// Head-on collisions of two particles against the linear spring-dashpot
// oscillator: restitution exp(-pi zeta / sqrt(1 - zeta^2)) and contact
// duration pi / omega_d, for both integrators.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "impacts.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

struct Case {
  double zeta;
  Integrator integrator;
  bool onset;
  DashpotVelocity dashpot;
};

class HeadOn : public ::testing::TestWithParam<Case> {};

// With time.dashpot_velocity: drift the dashpot sees v_{n-1/2}, so the
// restitution converges at first order in dt; with central and the onset
// correction, at second order (engine/contact/dashpot_velocity.hpp). The
// test measures the order from dt = tc/100 and tc/200 and checks the
// Richardson extrapolation of the two, for that order, against the
// oscillator: a wrong damping law or a wrong m_eff misses by far more than
// the 0.1 % allowed (the extrapolation's remainder is of the next order,
// (pi/100)^2 ~ 1e-3 for drift); a scheme that does not converge at its
// order fails the order bound.
TEST_P(HeadOn, RestitutionAndDurationMatchTheOscillator) {
  const double z = GetParam().zeta;
  auto run = [&](double fraction) {
    SceneParams s = bare_scene(fraction);
    s.contact.damping = z;
    s.contact.friction = 0;
    s.time.integrator = GetParam().integrator;
    s.time.contact_onset = GetParam().onset;
    s.time.dashpot_velocity = GetParam().dashpot;
    s.wall = s.contact;
    // The step's discreteness puts an error of order dt on each impact that
    // depends on where in a step the touch falls: average over 16 phases.
    Impact mean{0, 0};
    constexpr int phases = 16;
    for (int k = 0; k < phases; ++k) {
      const Impact im = head_on(s, 1.0, (k + 0.5) / phases);
      mean.restitution += im.restitution / phases;
      mean.duration += im.duration / phases;
    }
    return mean;
  };
  const SceneParams s = bare_scene();
  const double m_eff = 0.5 * particle_mass(s.particles);
  const double omega_d = std::sqrt(s.contact.stiffness / m_eff) * std::sqrt(1 - z * z);
  const double e_exact = std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z));
  const double t_exact = std::numbers::pi / omega_d;
  const Impact coarse = run(1.0 / 100), fine = run(1.0 / 200);
  const double e_err_coarse = coarse.restitution - e_exact, e_err_fine = fine.restitution - e_exact;
  const double order = std::log2(std::abs(e_err_coarse / e_err_fine));
  const bool second = GetParam().dashpot == DashpotVelocity::central && GetParam().onset;
  const double p = second ? 4.0 : 2.0;  // 2^order
  const double e_extrapolated = (p * fine.restitution - coarse.restitution) / (p - 1);
  std::printf("zeta %.2f %s onset %d %s: e(tc/100) %.5f e(tc/200) %.5f extrapolated %.5f exact %.5f order %.2f; "
              "duration(tc/200) %.4e s exact %.4e s\n",
              z, GetParam().integrator == Integrator::verlet ? "verlet" : "velocity_verlet", GetParam().onset,
              second ? "central" : "drift", coarse.restitution, fine.restitution, e_extrapolated, e_exact, order,
              fine.duration, t_exact);
  EXPECT_NEAR(e_extrapolated, e_exact, 1e-3 * e_exact);
  EXPECT_GT(order, second ? 1.8 : 0.8);
  // At tc/200 the raw figures are within the first-order error, ~zeta/200,
  // or the second-order one, (pi/200)^2 ~ 2.5e-4.
  EXPECT_NEAR(fine.restitution, e_exact, (second ? 1e-3 : 0.01) * e_exact);
  // The duration's error is set by locating the crossings to a fraction
  // of a step: 1/200 of tc.
  EXPECT_NEAR(fine.duration, t_exact, t_exact / 200);
}
INSTANTIATE_TEST_SUITE_P(Damping, HeadOn,
                         ::testing::Values(Case{0.1, Integrator::verlet, false, DashpotVelocity::drift},
                                           Case{0.35, Integrator::verlet, false, DashpotVelocity::drift},
                                           Case{0.1, Integrator::velocity_verlet, false, DashpotVelocity::drift},
                                           Case{0.35, Integrator::velocity_verlet, false, DashpotVelocity::drift},
                                           Case{0.1, Integrator::verlet, true, DashpotVelocity::drift},
                                           Case{0.35, Integrator::verlet, true, DashpotVelocity::drift},
                                           Case{0.1, Integrator::verlet, true, DashpotVelocity::central},
                                           Case{0.35, Integrator::verlet, true, DashpotVelocity::central},
                                           Case{0.35, Integrator::velocity_verlet, true, DashpotVelocity::central}),
                         [](const auto& info) {
                           const Case& c = info.param;
                           return std::string(c.integrator == Integrator::verlet ? "verlet" : "velocity_verlet") +
                                  "_zeta" + std::to_string(static_cast<int>(std::lround(c.zeta * 100))) +
                                  (c.onset ? "_onset" : "") +
                                  (c.dashpot == DashpotVelocity::central ? "_central" : "");
                         });

// The accuracy goal of the error-against-run-time work: the paper's pair
// (zeta 0.35, e = 0.309) within 1 % at a 20th of the collision time,
// wherever in a step the touch falls (32 phases), head-on between two
// particles and against a wall (the same ratio, so the same promise). The
// central dashpot meets it (its worst phase is +0.85 % for the pair); the
// drift reading, first order, misses it by far (-3 to -4 %), which shows
// that the test measures the dashpot's reading and not a lenient bound.
TEST(CentralDashpot, RestitutionWithinOnePercentAtATwentiethOfTheCollision) {
  const double z = 0.35, e_exact = std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z));
  for (const DashpotVelocity reading : {DashpotVelocity::central, DashpotVelocity::drift}) {
    SceneParams s = bare_scene(1.0 / 20);
    s.contact.damping = z;
    s.contact.friction = 0;
    s.time.contact_onset = true;
    s.time.dashpot_velocity = reading;
    s.wall = s.contact;
    SceneParams w = s;
    w.time.dt = stability_figures(w).wall.collision_time / 20;
    double pair_worst = 0, wall_worst = 0;
    constexpr int phases = 32;
    for (int k = 0; k < phases; ++k) {
      const double phase = (k + 0.5) / phases;
      pair_worst = std::max(pair_worst, std::abs(head_on(s, 1.0, phase).restitution / e_exact - 1));
      wall_worst = std::max(wall_worst, std::abs(wall_impact(w, 0.0, 1.0, phase).vy / e_exact - 1));
    }
    std::printf("%s at tc/20: worst restitution error %.3f %% (pair), %.3f %% (wall)\n",
                reading == DashpotVelocity::central ? "central" : "drift", 100 * pair_worst, 100 * wall_worst);
    if (reading == DashpotVelocity::central) {
      EXPECT_LT(pair_worst, 0.01);
      EXPECT_LT(wall_worst, 0.01);
    } else {
      EXPECT_GT(pair_worst, 0.02);
      EXPECT_GT(wall_worst, 0.02);
    }
  }
}

// The central estimate of v_n extrapolates the last step's acceleration,
// which is zero for a particle at rest: the contact then carries exactly
// its spring force. A particle resting on the wall under gravity settles
// at the overlap m g / kappa (a per-contact estimate from the contact's
// own force alone would soften the static spring by 1 + eta dt / (2 m),
// 3 % here). Tolerance: the settled bed's residual motion, ~1e-9 relative.
TEST(CentralDashpot, ARestingContactCarriesItsSpringForce) {
  SceneParams s = bare_scene(1.0 / 20);
  s.gravity[1] = -9.81;
  s.contact.friction = 0;
  s.time.contact_onset = true;
  s.time.dashpot_velocity = DashpotVelocity::central;
  s.wall = s.contact;
  const double R = radius(s), m = particle_mass(s.particles);
  set_particles(s, {{0.1, R, 0, 0, 0}});
  Simulation sim(s, s.particles.list);
  const double settle = 40 * stability_figures(s).wall.collision_time;
  while (sim.time() < settle) sim.step();
  const double overlap = R - sim.snapshot()[0].y;
  const double expected = m * 9.81 / s.wall.stiffness;
  std::printf("resting overlap %.6e m, m g / kappa %.6e m\n", overlap, expected);
  EXPECT_NEAR(overlap, expected, 1e-6 * expected);
}

// What the contact-onset correction (eq. 13, engine/contact/onset.hpp) buys: at a
// coarse dt = tc/20 the restitution of a single impact depends on where in
// a step the touch and the release fall, an error of first order in dt.
// The correction matches the impulse of the partial steps, leaving a
// residue of second order (the spring's curvature within the step): over
// 32 phases the scatter (RMS of the relative error) must fall at least
// fourfold, and the mean must stay unbiased.
TEST(ContactOnset, CutsThePhaseScatterOfCoarseSteps) {
  for (double z : {0.0, 0.1}) {
    auto stats = [&](bool onset) {
      SceneParams s = bare_scene(1.0 / 20);
      s.contact.damping = z;
      s.contact.friction = 0;
      s.time.contact_onset = onset;
      s.wall = s.contact;
      const double e_exact = std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z));
      constexpr int phases = 32;
      double mean = 0, square = 0;
      for (int k = 0; k < phases; ++k) {
        const double err = head_on(s, 1.0, (k + 0.5) / phases).restitution / e_exact - 1;
        mean += err / phases;
        square += err * err / phases;
      }
      return std::make_pair(mean, std::sqrt(square));
    };
    const auto [mean_off, rms_off] = stats(false);
    const auto [mean_on, rms_on] = stats(true);
    std::printf("onset at tc/20, zeta %.1f: restitution error mean %+.4f rms %.4f without, mean %+.4f rms %.4f with\n",
                z, mean_off, rms_off, mean_on, rms_on);
    EXPECT_LT(rms_on, 0.25 * rms_off);
    EXPECT_LT(std::abs(mean_on), 5e-3);
  }
}

}  // namespace
}  // namespace pneumap::test
