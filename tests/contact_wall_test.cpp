// Particle-wall impacts (the Chung & Ooi 2011 kind of benchmark): normal
// restitution and duration against the oscillator with m_eff = m, and
// oblique impacts in full sliding and below the sliding limit.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "impacts.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

SceneParams wall_scene(double zeta, double friction) {
  SceneParams s = bare_scene(1.0 / 200.0);
  s.contact.damping = zeta;
  s.contact.friction = friction;
  s.wall = s.contact;
  return s;
}

TEST(WallImpact, NormalRestitutionAndDurationAreTheOscillators) {
  for (double zeta : {0.1, 0.35}) {
    SceneParams s = wall_scene(zeta, 0.0);
    const double m = particle_mass(s.particles);
    const double omega_d = std::sqrt(s.wall.stiffness / m) * std::sqrt(1 - zeta * zeta);
    const double e = std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
    const WallImpact im = wall_impact(s, 0.0, 1.0);
    std::printf("wall zeta %.2f: e %.5f exact %.5f; duration %.4e s exact %.4e s\n", zeta, im.vy, e, im.duration,
                std::numbers::pi / omega_d);
    // dt = tc/200: the error is at most the drift dashpot's first-order
    // zeta/200 of e (dashpot_velocity.hpp), well inside 1 %.
    EXPECT_NEAR(im.vy, e, 0.01 * e);
    EXPECT_NEAR(im.duration, std::numbers::pi / omega_d, std::numbers::pi / omega_d / 200);
    EXPECT_EQ(im.vx, 0.0);
  }
}

// Full sliding: the Coulomb force tan(phi) |f_cn| acts all through the
// impact, and the normal spring's impulse is m (1 + e) vn (the dashpot's
// integrates to zero, engine/contact/tangential.hpp), so the tangential velocity drops by
// tan(phi) (1 + e) vn and the spin grows to 5/2 of that over R (I = 2/5 m R^2).
TEST(WallImpact, FullSlidingLosesCoulombImpulse) {
  const double mu = 0.3, vn = 0.5, vt = 1.0;
  SceneParams s = wall_scene(0.35, mu);
  const double R = radius(s);
  const WallImpact im = wall_impact(s, vt, vn);
  const double e = im.vy / vn;
  const double dv_expected = mu * (1 + e) * vn;
  std::printf("sliding: dvt %.5f expected %.5f; omega R %.5f expected %.5f; e %.4f\n", vt - im.vx, dv_expected,
              -im.omega * R, 2.5 * dv_expected, e);
  // Sliding needs vt > 7/2 tan(phi) (1 + e) vn; here vt is 5 times that.
  // 0.5 %: the partial first and last steps of a 200-step contact.
  EXPECT_NEAR(vt - im.vx, dv_expected, 5e-3 * dv_expected);
  EXPECT_NEAR(-im.omega * R, 2.5 * dv_expected, 5e-3 * 2.5 * dv_expected);
  EXPECT_GT(im.sliding_steps, 150);  // slid for (nearly) the whole contact
}

// Below the sliding limit the tangential spring holds, and then the slip
// velocity u = vx + omega R of the contact point is a damped oscillator of
// its own: du/dt = F_t (1/m + R^2/I) = F_t / m_t with m_t = 2/7 m and
// F_t = -(kt xi + eta_t u), xi' = u. Its value at release follows from the
// contact duration; a contact that slid would end elsewhere (Coulomb
// friction only slows a slip). The model itself slides briefly at touch:
// |f_cn| starts at zero while the tangential dashpot already pulls, until
// t_s = eta_t vt / (tan(phi) kn vn), about 1 % of this contact; the slip
// velocity lost then is why the comparison allows 10 % of vt, and why a
// few sliding steps (under 2 % of the contact) are allowed.
TEST(WallImpact, BelowTheSlidingLimitTheContactSticks) {
  for (double zeta : {0.1, 0.35}) {
    const double mu = 0.3, vn = 0.5, vt = 0.02;
    SceneParams s = wall_scene(zeta, mu);
    const double R = radius(s), m = particle_mass(s.particles);
    const WallImpact im = wall_impact(s, vt, vn);
    const double e = im.vy / vn;
    const double slip_after = im.vx + im.omega * R;
    const double m_t = m * 2.0 / 7.0;
    const double eta_t = 2 * zeta * std::sqrt(m * s.wall.tangential_stiffness);
    const double w = std::sqrt(s.wall.tangential_stiffness / m_t), z = eta_t / (2 * std::sqrt(m_t * s.wall.tangential_stiffness));
    const double wd = w * std::sqrt(1 - z * z), T = im.duration;
    const double slip_expected = vt * std::exp(-z * w * T) * (std::cos(wd * T) - z * w / wd * std::sin(wd * T));
    std::printf("sticking zeta %.2f: slip before %.5f after %.6f, no-slip oscillator %.6f; dvt %.5f < Coulomb %.5f; "
                "sliding steps %ld\n",
                zeta, vt, slip_after, slip_expected, vt - im.vx, mu * (1 + e) * vn, im.sliding_steps);
    EXPECT_NEAR(slip_after, slip_expected, 0.1 * vt);
    EXPECT_LT(std::abs(vt - im.vx), mu * (1 + e) * vn);
    EXPECT_LT(im.sliding_steps, 0.02 * im.duration / s.time.dt);
  }
}

}  // namespace
}  // namespace pneumap::test
