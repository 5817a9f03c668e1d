#pragma once
// What "the same to the bit" means for two runs of one scene (sim
// --threads, checkpoint and restart), and a scene where it is a sharp
// test: a chaotic, frictional block in which a sum added in another order,
// or a value restored one bit off, reaches the printed digits within a few
// hundred steps.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_scenes.hpp"

namespace pneumap::test {

// A periodic horizontal pipe with a touching block under gravity and every
// contact term on: friction, cohesion, rolling friction, eq. (13)'s onset
// and the central dashpot (the default). Its pairs cross the periodic seam.
inline SceneParams dem_block() {
  SceneParams s = bare_scene();
  s.pipe.length = 0.3;
  s.pipe.ends = Ends::periodic;
  s.gravity[1] = -9.81;
  s.contact.damping = 0.35;
  s.contact.friction = 0.3;
  s.contact.cohesion = 1e-5;
  s.contact.rolling_friction = 1e-5;
  s.wall = s.contact;
  s.time.contact_onset = true;
  s.particles.init = InitKind::block;
  s.particles.count = 600;
  s.particles.spacing = 1.0;
  auto start = place_particles(s);
  for (std::size_t i = 0; i < start.size(); ++i) {  // stirred, so that it slides and rearranges
    start[i].vx = 0.3 * std::sin(1.3 * static_cast<double>(i));
    start[i].vy = 0.3 * std::cos(1.7 * static_cast<double>(i));
  }
  s.particles.init = InitKind::list;
  set_particles(s, start);
  return s;
}

struct RunEnd {
  std::vector<ParticleView> particles;
  StabilityWatch watch;
  std::vector<double> u, v, p;
  long rebuilds = 0;
};

inline RunEnd end_of(const Simulation& sim) {
  RunEnd o{sim.snapshot(), sim.watch(), {}, {}, {}, sim.neighbour_rebuilds()};
  if (const GasSolver* g = sim.gas()) {
    o.u = g->u;
    o.v = g->v;
    o.p = g->p;
  }
  return o;
}

inline RunEnd run_to(const SceneParams& s, double t_end, int threads) {
  Simulation sim(s, s.particles.list);
  sim.set_threads(threads);
  EXPECT_TRUE(sim.advance_to(t_end)) << sim.watch().reason;
  return end_of(sim);
}

inline void expect_same_to_the_bit(const RunEnd& a, const RunEnd& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const ParticleView &p = a.particles[i], &q = b.particles[i];
    differing += p.x != q.x || p.y != q.y || p.vx != q.vx || p.vy != q.vy || p.omega != q.omega;
  }
  EXPECT_EQ(differing, 0) << "particles whose state differs";
  EXPECT_EQ(a.watch.max_overlap_ratio, b.watch.max_overlap_ratio);
  EXPECT_EQ(a.watch.sliding_contact_steps, b.watch.sliding_contact_steps);
  EXPECT_EQ(a.watch.wall_impulse[0], b.watch.wall_impulse[0]);
  EXPECT_EQ(a.watch.wall_impulse[1], b.watch.wall_impulse[1]);
  EXPECT_EQ(a.rebuilds, b.rebuilds);
  EXPECT_TRUE(a.u == b.u && a.v == b.v && a.p == b.p) << "gas fields differ";
}

}  // namespace pneumap::test
