// The observed order in dt of the contact's tangential terms (eqs. 4 and
// 6 with Coulomb slip, and the rolling resistance of eq. 12): an oblique
// wall impact in sticking and in sliding, and a particle rolling down a
// slope. Each is run at 50 (the default), 100, 200 and 400 steps per
// collision against the same run at 6400 (its own error 1/256 of the
// finest's at second order), with the contact onset and the central
// dashpot on, the defaults; the error is that of the rebound's tangential
// velocity and spin (impacts, averaged over where in a step the touch
// falls) or of the velocity after a fixed time (rolling). The order is the
// slope of log(error) against log(dt) fitted over the four: the pairwise
// ones scatter by a few tenths where a step's events (the touch, the
// release, the cap's ramp) fall differently.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "impacts.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

constexpr int kSteps[] = {50, 100, 200, 400};
constexpr int kReference = 6400;

SceneParams wall_scene(int steps_per_collision, double friction, double cohesion = 0.0) {
  SceneParams s = bare_scene();
  s.contact.friction = friction;
  s.contact.cohesion = cohesion;
  s.contact.damping = 0.35;
  s.time.contact_onset = true;
  s.time.dashpot_velocity = DashpotVelocity::central;
  s.wall = s.contact;
  s.time.dt = stability_figures(s).wall.collision_time / steps_per_collision;
  return s;
}

struct Rebound {
  double vx, omega;
};

// Where in a step the touch falls moves each impact by an error of its own:
// the rebound is averaged over 16 phases, as the head-on restitution tests do.
Rebound oblique(int steps, double friction, double vt, double vn, double cohesion = 0.0) {
  constexpr int phases = 16;
  Rebound mean{0, 0};
  for (int k = 0; k < phases; ++k) {
    const WallImpact w = wall_impact(wall_scene(steps, friction, cohesion), vt, vn, (k + 0.5) / phases);
    mean.vx += w.vx / phases;
    mean.omega += w.omega / phases;
  }
  return mean;
}

// The least-squares slope of log2(error) against log2(dt) (dt halving
// from one entry to the next).
double fitted_order(const std::vector<double>& errors) {
  const double n = static_cast<double>(errors.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double x = -static_cast<double>(k), y = std::log2(errors[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double report(const char* what, const std::vector<double>& e) {
  const double p = fitted_order(e);
  std::printf("%s: errors %.3e %.3e %.3e %.3e at 50..400 steps per collision; pairwise orders %.2f %.2f %.2f; fitted %.2f\n",
              what, e[0], e[1], e[2], e[3], std::log2(e[0] / e[1]), std::log2(e[1] / e[2]), std::log2(e[2] / e[3]), p);
  return p;
}

void expect_second_order(const char* what, double friction, double vt, double vn, double cohesion = 0.0) {
  const Rebound ref = oblique(kReference, friction, vt, vn, cohesion);
  std::vector<double> ev, ew;
  for (int n : kSteps) {
    const Rebound r = oblique(n, friction, vt, vn, cohesion);
    ev.push_back(std::abs(r.vx - ref.vx));
    ew.push_back(std::abs(r.omega - ref.omega) * radius(wall_scene(n, friction)));
  }
  const std::string name(what);
  EXPECT_GE(report((name + ", tangential velocity").c_str(), ev), 1.8);
  EXPECT_GE(report((name + ", spin (R omega)").c_str(), ew), 1.8);
  // And small at the default step: a tenth of a per cent of the impact's
  // tangential speed (the drift dashpot's sticking error here was 0.5 %).
  EXPECT_LT(ev[0], 1e-3 * vt);
}

// A sticking impact: friction 1 at a tangential speed of a tenth of the
// normal one, so the spring and dashpot stay below the Coulomb cap but for
// the touch (where the cap is 0 and the dashpot's force is not) and the
// cap's ramp to zero just before the release.
TEST(TangentialOrder, StickingObliqueImpact) { expect_second_order("sticking", 1.0, 0.1, 1.0); }

// The same held by a cohesion above the dashpot's force: no slip at all, and
// the tangential force drops from its full value to zero at the release.
TEST(TangentialOrder, CohesiveStickingObliqueImpact) { expect_second_order("cohesive sticking", 1.0, 0.1, 1.0, 2e-3); }

// A sliding impact: friction 0.1 at a tangential speed equal to the normal
// one: the contact slides throughout.
TEST(TangentialOrder, SlidingObliqueImpact) { expect_second_order("sliding", 0.1, 1.0, 1.0); }

// A particle on a 20 degree slope under gravity, from rest on the wall,
// friction 0.5 (rolling without slip: tan 20 deg = 0.36 < 3.5 mu), for 40
// collision times; its velocity at the end.
double roll(int steps, double rolling_friction) {
  SceneParams s = wall_scene(steps, 0.5);
  s.contact.rolling_friction = s.wall.rolling_friction = rolling_friction;
  const double g = 9.81, a = 20.0 * std::acos(-1.0) / 180.0;
  s.gravity[0] = g * std::sin(a);
  s.gravity[1] = -g * std::cos(a);
  const double R = radius(s), m = particle_mass(s.particles);
  set_particles(s, {{0.02, R - m * g * std::cos(a) / s.wall.stiffness, 0, 0, 0}});
  Simulation sim(s, s.particles.list);
  const double end = 40 * stability_figures(s).wall.collision_time;
  while (sim.time() < end - 0.5 * s.time.dt) sim.step();
  return sim.snapshot()[0].vx;
}

// Rolling with a rolling friction of 1e-4 m, a fifth of the tan(20 deg) R
// = 5.1e-4 m it would take to hold the particle.
TEST(TangentialOrder, RollingDownASlope) {
  const double ref = roll(kReference, 1e-4);
  std::vector<double> ev;
  for (int n : kSteps) ev.push_back(std::abs(roll(n, 1e-4) - ref));
  EXPECT_GE(report("rolling down a slope, velocity", ev), 1.8);
}

// With a rolling friction of 1e-3 m, twice what it takes, eq. (12) holds
// the particle: it must not creep. (Read at the spin a step starts with,
// the resistance met a particle at rest with nothing, so gravity spun it
// up a little each step, and the next step's resistance, capped at
// stopping that spin, let it roll on: 2.9e-5 m/s here after 40 collision
// times at 50 steps per collision, 5.7e-5 at 25, a creep first order in
// dt.)
TEST(TangentialOrder, RollingResistanceHoldsAParticleOnASlope) {
  for (int n : {25, 50, 200}) EXPECT_LT(std::abs(roll(n, 1e-3)), 1e-12) << n << " steps per collision";
}

}  // namespace
}  // namespace pneumap::test
