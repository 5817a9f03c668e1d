// Rough pipe walls, Sommerfeld's virtual wall (engine/contact/wall_roughness.hpp):
// the inclinations drawn against the shadowed distribution written out,
// and the engine's impacts on such a wall.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/contact/wall_roughness.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The mean of f_eff(gamma; alpha) ~ exp(-gamma^2 / 2 sigma^2) sin(alpha + gamma)
// over alpha + gamma > 0, |gamma| <= 4 sigma, by the trapezoid rule on a
// fine grid (1e5 intervals over 8 sigma: its error is far below the
// sampling error below).
double shadowed_mean(double sigma, double alpha) {
  const int n = 100000;
  const double lo = std::max(-alpha, -kInclinationCut * sigma), hi = kInclinationCut * sigma;
  double w_sum = 0, wg_sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double g = lo + (hi - lo) * k / n;
    const double w = std::exp(-0.5 * g * g / (sigma * sigma)) * std::sin(alpha + g) * (k == 0 || k == n ? 0.5 : 1.0);
    w_sum += w;
    wg_sum += w * g;
  }
  return wg_sum / w_sum;
}

TEST(VirtualWall, InclinationsFollowTheShadowedDistribution) {
  const double sigma = 5 * kDeg;
  for (double alpha_deg : {90.0, 20.0, 5.0, 1.0}) {
    const double alpha = alpha_deg * kDeg;
    const int n = 20000;
    double sum = 0, sum2 = 0, lowest = 1e9;
    for (int k = 0; k < n; ++k) {
      const double g = virtual_wall_inclination(sigma, alpha, impact_key(7, k, 0, 123));
      sum += g;
      sum2 += g * g;
      lowest = std::min(lowest, alpha + g);
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    const double expected = shadowed_mean(sigma, alpha);
    std::printf("alpha %4.0f deg: mean gamma %+.3f deg (f_eff %+.3f), sd %.3f deg\n", alpha_deg, mean / kDeg,
                expected / kDeg, sd / kDeg);
    // 4 standard errors: a false alarm once in 16,000 runs. Without the
    // shadow weighting the mean at 1 degree would be +3.1 degrees (the
    // normal cut at -alpha) instead of +4.9, at 5 degrees 1.1 against 2.0.
    EXPECT_NEAR(mean, expected, 4 * sd / std::sqrt(n)) << "alpha " << alpha_deg;
    EXPECT_GT(lowest, 0.0) << "an element facing away was met at alpha " << alpha_deg;
    // Head-on there is no shadow: the spread is sigma's, narrowed by the
    // sin(pi/2 + gamma) = cos(gamma) weighting (0.1 % at 5 degrees); 3 %
    // covers the sampling error of an sd from 20,000 draws (0.5 %) with room.
    if (alpha_deg == 90.0) {
      EXPECT_NEAR(sd, sigma, 0.03 * sigma);
    }
  }
}

TEST(VirtualWall, DrawsDependOnTheirKeyOnly) {
  const double a = virtual_wall_inclination(3 * kDeg, 0.3, impact_key(1, 42, 0, 1000));
  const double b = virtual_wall_inclination(3 * kDeg, 0.3, impact_key(1, 42, 0, 1000));
  EXPECT_EQ(a, b);
  int differ = 0;
  for (int k = 0; k < 100; ++k)
    differ += virtual_wall_inclination(3 * kDeg, 0.3, impact_key(1, 42, 0, 1001 + k)) != a;
  EXPECT_EQ(differ, 100);
}

// Particles far apart from each other (40 mm), each falling onto the wall
// y = 0 at (vt, -vn); what each one leaves with.
struct Rebound {
  std::vector<double> vx, vy, kinetic_after, lowest_y;
  double kinetic_before = 0;
};

Rebound rebound_off_the_bottom(double roughness_deg, double zeta, double vt, double vn, int count) {
  SceneParams s = bare_scene(1.0 / 100.0);
  s.contact.damping = zeta;
  s.contact.friction = 0.0;
  s.wall = s.contact;
  s.wall_roughness = roughness_deg;
  s.pipe.length = 0.04 * count;
  const double R = radius(s);
  std::vector<ParticleInit> ps;
  for (int k = 0; k < count; ++k) ps.push_back({0.02 + 0.04 * k, 1.5 * R, vt, -vn, 0});
  set_particles(s, ps);
  Simulation sim(s, s.particles.list);
  const double m = particle_mass(s.particles);
  Rebound r;
  r.kinetic_before = 0.5 * m * (vt * vt + vn * vn);
  r.lowest_y.assign(count, 1.0);
  // Long enough for the approach (0.5 R at vn), the contact and a few
  // steps of flight after it.
  const double t_end = 0.5 * R / vn + 10 * stability_figures(s).wall.collision_time;
  while (sim.time() < t_end) {
    sim.step();
    for (const auto& p : sim.snapshot()) {
      const int k = static_cast<int>(std::lround((p.x - 0.02) / 0.04));
      if (k >= 0 && k < count) r.lowest_y[k] = std::min(r.lowest_y[k], p.y);
    }
  }
  for (const auto& p : sim.snapshot()) {
    r.vx.push_back(p.vx);
    r.vy.push_back(p.vy);
    r.kinetic_after.push_back(0.5 * m * (p.vx * p.vx + p.vy * p.vy) +
                              0.5 * particle_inertia(s.particles) * p.omega * p.omega);
  }
  return r;
}

// Without a dashpot the virtual wall's spring is the law's own along the
// element's normal: each impact gives back the energy it took, whatever
// the element. (Pushing along a turned normal while measuring the overlap
// to the flat wall would gain 2 tan^2(gamma) of the head-on energy:
// 1.5 % at 5 degrees, and more on the steeper elements drawn.)
TEST(RoughWall, AnElasticImpactKeepsItsEnergy) {
  const Rebound r = rebound_off_the_bottom(5.0, 0.0, 0.3, 1.0, 200);
  double worst = 0, spread = 0;
  for (std::size_t k = 0; k < r.vx.size(); ++k) {
    worst = std::max(worst, std::abs(r.kinetic_after[k] / r.kinetic_before - 1));
    spread = std::max(spread, std::abs(r.vx[k] - 0.3));
  }
  std::printf("elastic: worst energy change %.2e, largest change of vx %.3f m/s\n", worst, spread);
  // Position Verlet at 100 steps a collision: the rebound speed is exact
  // to about 1e-4 (tests/contact_wall_test.cpp's oscillator), 1e-3 of the
  // energy allows for the steps in which contact starts and ends.
  EXPECT_LT(worst, 1e-3);
  // ...and the elements did turn the rebounds (a smooth wall keeps vx).
  EXPECT_GT(spread, 0.05);
}

// The mean over f_eff(g; alpha) of what an impact at (vt, -vn) leaves
// with when it rebounds once, frictionless, off an element g at
// restitution e: v - (1 + e)(v . n') n', n' = (sin g, -cos g) (the bottom
// wall, travel +x). By quadrature; returns the mean and the sd of vy.
std::pair<double, double> single_rebound_vy(double sigma, double vt, double vn, double e) {
  const double alpha = std::atan2(vn, vt);
  const auto vy_off = [&](double g) {
    const double vdotn = vt * std::sin(g) + vn * std::cos(g);
    return -vn + (1 + e) * vdotn * std::cos(g);
  };
  const int n = 20000;
  const double lo = std::max(-alpha, -kInclinationCut * sigma), hi = kInclinationCut * sigma;
  double w_sum = 0, m1 = 0, m2 = 0;
  for (int k = 0; k <= n; ++k) {
    const double g = lo + (hi - lo) * k / n;
    const double w = std::exp(-0.5 * g * g / (sigma * sigma)) * std::sin(alpha + g);
    w_sum += w;
    m1 += w * vy_off(g);
    m2 += w * vy_off(g) * vy_off(g);
  }
  m1 /= w_sum;
  return {m1, std::sqrt(m2 / w_sum - m1 * m1)};
}

struct Moments {
  double mean, sd;
};
Moments moments(const std::vector<double>& v) {
  double sum = 0, sum2 = 0;
  for (double x : v) {
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / v.size();
  return {mean, std::sqrt(sum2 / v.size() - mean * mean)};
}

// At 30 degrees, e = 0.9 and sigma = 3 degrees every element drawn (down
// to -12 degrees, the 4-sigma cut) sends the particle off the wall in one
// rebound, so the engine's rebounds must have the mean and spread that
// f_eff and the rebound law give.
TEST(RoughWall, ReboundsFollowTheShadowedInclinations) {
  const double e = 0.9, zeta = -std::log(e) / std::hypot(std::numbers::pi, std::log(e));
  const double vt = 2.0 * std::cos(30 * kDeg), vn = 2.0 * std::sin(30 * kDeg);
  const int count = 400;
  const Rebound smooth = rebound_off_the_bottom(0.0, zeta, vt, vn, count);
  const Rebound rough = rebound_off_the_bottom(3.0, zeta, vt, vn, count);
  const double e_measured = smooth.vy[0] / vn;  // the law's own at this dt
  const auto [expected, expected_sd] = single_rebound_vy(3 * kDeg, vt, vn, e_measured);
  const Moments got = moments(rough.vy);
  std::printf("30 deg: smooth vy %.4f (e %.4f); rough mean %.4f sd %.4f, expected %.4f sd %.4f\n", smooth.vy[0],
              e_measured, got.mean, got.sd, expected, expected_sd);
  for (int k = 1; k < count; ++k) ASSERT_EQ(smooth.vy[k], smooth.vy[0]);
  // 4 standard errors of a mean of 400, and of an sd (sd / sqrt(2 n)).
  EXPECT_NEAR(got.mean, expected, 4 * expected_sd / std::sqrt(count));
  EXPECT_NEAR(got.sd, expected_sd, 4 * expected_sd / std::sqrt(2.0 * count));
}

// At a grazing 10 degrees and e = 0.31 the shadow effect is strong: the
// elements met face the particle, and one that faces away can send it on
// into the next (a second impact, as in Sommerfeld's model), so the mean
// rebound lies above the single-rebound mean of f_eff, which lies above
// the smooth wall's. A turn of the wrong sign, or no shadowing, would put
// it below. No particle sinks more than the contact law's overlap.
TEST(RoughWall, GrazingImpactsLeaveSteeperThanOffASmoothWall) {
  const double vt = 2.0, vn = 2.0 * std::tan(10 * kDeg);
  const int count = 400;
  const Rebound smooth = rebound_off_the_bottom(0.0, 0.35, vt, vn, count);
  const Rebound rough = rebound_off_the_bottom(5.0, 0.35, vt, vn, count);
  const double e = smooth.vy[0] / vn;
  const double single = single_rebound_vy(5 * kDeg, vt, vn, e).first;
  const Moments got = moments(rough.vy);
  double lowest = 1.0;
  for (double y : rough.lowest_y) lowest = std::min(lowest, y);
  const double R = radius(bare_scene());
  std::printf("10 deg: smooth vy %.4f, one rebound off f_eff %.4f, rough mean %.4f (sd %.4f); lowest y %.3f R\n",
              smooth.vy[0], single, got.mean, got.sd, lowest / R);
  EXPECT_GT(got.mean - 4 * got.sd / std::sqrt(count), single);
  EXPECT_GT(single, smooth.vy[0]);
  // The smooth wall's deepest overlap at this approach is 0.04 R; 0.1 R
  // allows twice that and more.
  EXPECT_GT(lowest, 0.9 * R);
}

// Particles pressed onto a rough wall (2000 m/s^2, frictionless) roll
// and slide over its elements, up and back down, for 0.2 s: the elements
// form a profile about the wall, so no centre comes nearer the wall than
// one element's steepest rise (element_rise: 2R tan(4 sigma), 0.36 d at 5
// degrees) below R, the spring's static overlap aside. Anchoring each
// element where the particle stood without the return to the wall, or
// keeping an element behind the point it was met at, let them sink
// through the wall (centres below y = 0 within 0.08 s).
TEST(RoughWall, ParticlesPressedOnItStayWithinOneElementOfTheWall) {
  SceneParams s = bare_scene();
  s.pipe.orientation = Orientation::horizontal;
  s.pipe.ends = Ends::periodic;
  s.pipe.length = 0.4;
  s.gravity[0] = 0;
  s.gravity[1] = -2000;
  s.contact.friction = 0.0;
  s.contact.damping = 0.35;
  s.wall = s.contact;
  s.wall_roughness = 5.0;
  const double R = radius(s);
  std::vector<ParticleInit> ps;
  for (int k = 0; k < 10; ++k) ps.push_back({0.02 + 0.04 * k, R - 1e-5, k % 2 ? 1.0 : -1.0, 0, 0});
  set_particles(s, ps);
  Simulation sim(s, s.particles.list);
  const double static_overlap = particle_mass(s.particles) * 2000 / s.contact.stiffness;
  double lowest = 1.0, travelled = 0;
  std::vector<double> x0(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) x0[k] = ps[k].x;
  for (int n = 0; n < 200; ++n) {
    ASSERT_TRUE(sim.advance_to(1e-3 * (n + 1))) << sim.watch().reason;
    const Particles& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
      lowest = std::min(lowest, p.y[k]);
      travelled = std::max(travelled, std::abs(p.x[k] - x0[k]));
    }
  }
  const double floor = R - element_rise(5.0 * kDeg, 2 * R) - 3 * static_overlap;
  std::printf("pressed: lowest centre %.3f R (floor %.3f R), farthest travel %.1f d\n", lowest / R, floor / R,
              travelled / (2 * R));
  EXPECT_GT(lowest, floor);
  EXPECT_GT(travelled, 4 * R);  // past one element at least: the next ones were met
}

TEST(RoughWall, TheStageIsNamedOnlyWhenTheWallIsRough) {
  SceneParams s = bare_scene();
  set_particles(s, {{0.1, 0.02, 0, 0, 0}});
  const auto named = [&](double roughness) {
    s.wall_roughness = roughness;
    Simulation sim(s, s.particles.list);
    sim.step();
    const auto st = sim.stages();
    return std::find(st.begin(), st.end(), "wall_roughness") != st.end();
  };
  EXPECT_FALSE(named(0.0));
  EXPECT_TRUE(named(2.0));
}

}  // namespace
}  // namespace pneumap::test
