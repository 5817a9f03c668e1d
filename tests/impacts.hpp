#pragma once
// Single impacts run through the engine, for the contact-law tests: two
// particles head-on, and one particle onto the wall y = 0.

#include "test_scenes.hpp"

namespace pneumap::test {

struct Impact {
  double restitution;
  double duration;  // s, from first to last step with overlap
};

// Two particles approach along x at +-v/2, centres on y = D/2. The contact
// duration is measured from the first to the last step with an overlap,
// interpolated linearly to where the gap crosses zero.
inline Impact head_on(SceneParams s, double v, double phase = 0.0) {
  const double R = radius(s), yc = 0.5 * s.pipe.diameter, x0 = 0.1;
  // Start just apart, so the approach takes a few steps; `phase` (0..1)
  // shifts the moment of touch within a step.
  const double gap0 = 0.2 * R + phase * v * s.time.dt;
  set_particles(s, {{x0 - R - gap0 / 2, yc, v / 2, 0, 0}, {x0 + R + gap0 / 2, yc, -v / 2, 0, 0}});
  Simulation sim(s, s.particles.list);
  auto gap = [&] {
    const auto ps = sim.snapshot();
    return (ps[1].x - ps[0].x) - 2 * R;
  };
  double t_start = -1, t_end = -1, g_prev = gap(), t_prev = 0;
  for (int k = 0; k < 100000 && t_end < 0; ++k) {
    sim.step();
    const double g = gap(), t = sim.time();
    if (t_start < 0 && g < 0) t_start = t_prev + (t - t_prev) * g_prev / (g_prev - g);
    if (t_start >= 0 && g >= 0) t_end = t_prev + (t - t_prev) * g_prev / (g_prev - g);
    g_prev = g;
    t_prev = t;
  }
  // Let the dashpot-free flight settle the velocity estimate.
  for (int k = 0; k < 5; ++k) sim.step();
  const auto ps = sim.snapshot();
  return {(ps[1].vx - ps[0].vx) / v, t_end - t_start};
}

struct WallImpact {
  double vx, vy, omega;  // after the impact
  double duration;       // s, from touch to release
  long sliding_steps;
};

// One particle falls onto the wall y = 0 at (vt, -vn) without spin.
inline WallImpact wall_impact(SceneParams s, double vt, double vn, double phase = 0.5) {
  const double R = radius(s);
  set_particles(s, {{0.1, R + 0.1 * R + phase * vn * s.time.dt, vt, -vn, 0}});
  Simulation sim(s, s.particles.list);
  double t_touch = -1, t_release = -1;
  for (int k = 0; k < 200000 && t_release < 0; ++k) {
    const double y_before = sim.snapshot()[0].y, t_before = sim.time();
    sim.step();
    const double y = sim.snapshot()[0].y, t = sim.time();
    auto crossing = [&] { return t_before + (t - t_before) * (y_before - R) / (y_before - y); };
    if (t_touch < 0 && y < R) t_touch = crossing();
    if (t_touch >= 0 && y >= R) t_release = crossing();
  }
  for (int k = 0; k < 3; ++k) sim.step();
  const auto p = sim.snapshot()[0];
  return {p.vx, p.vy, p.omega, t_release - t_touch, sim.watch().sliding_contact_steps};
}

}  // namespace pneumap::test
