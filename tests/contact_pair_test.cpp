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
};

class HeadOn : public ::testing::TestWithParam<Case> {};

// The dashpot sees the drift velocity v_{n-1/2} (integrators.hpp), so the
// restitution converges at first order in dt. The test measures that order
// from dt = tc/100 and tc/200 and checks the Richardson extrapolation of the
// two against the oscillator: a wrong damping law or a wrong m_eff misses by
// far more than the 0.1 % allowed (the extrapolation's remainder is second
// order, (pi/100)^2 ~ 1e-3); a scheme that does not converge at least at
// first order fails the order bound.
TEST_P(HeadOn, RestitutionAndDurationMatchTheOscillator) {
  const double z = GetParam().zeta;
  auto run = [&](double fraction) {
    SceneParams s = bare_scene(fraction);
    s.contact.damping = z;
    s.contact.friction = 0;
    s.time.integrator = GetParam().integrator;
    s.time.contact_onset = GetParam().onset;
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
  const double e_extrapolated = 2 * fine.restitution - coarse.restitution;
  std::printf("zeta %.2f %s onset %d: e(tc/100) %.5f e(tc/200) %.5f extrapolated %.5f exact %.5f order %.2f; "
              "duration(tc/200) %.4e s exact %.4e s\n",
              z, GetParam().integrator == Integrator::verlet ? "verlet" : "velocity_verlet", GetParam().onset,
              coarse.restitution,
              fine.restitution, e_extrapolated, e_exact, order, fine.duration, t_exact);
  EXPECT_NEAR(e_extrapolated, e_exact, 1e-3 * e_exact);
  EXPECT_GT(order, 0.8);
  // At tc/200 the raw figures are within the first-order error, ~zeta/200.
  EXPECT_NEAR(fine.restitution, e_exact, 0.01 * e_exact);
  // The duration's error is set by locating the crossings to a fraction
  // of a step: 1/200 of tc.
  EXPECT_NEAR(fine.duration, t_exact, t_exact / 200);
}
INSTANTIATE_TEST_SUITE_P(Damping, HeadOn,
                         ::testing::Values(Case{0.1, Integrator::verlet, false}, Case{0.35, Integrator::verlet, false},
                                           Case{0.1, Integrator::velocity_verlet, false},
                                           Case{0.35, Integrator::velocity_verlet, false},
                                           Case{0.1, Integrator::verlet, true}, Case{0.35, Integrator::verlet, true}),
                         [](const auto& info) {
                           const Case& c = info.param;
                           return std::string(c.integrator == Integrator::verlet ? "verlet" : "velocity_verlet") +
                                  "_zeta" + std::to_string(static_cast<int>(std::lround(c.zeta * 100))) +
                                  (c.onset ? "_onset" : "");
                         });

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
