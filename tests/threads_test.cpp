// sim --threads N: every sum of a step is added in the one-thread order,
// so a run on N threads is the same to the bit as on one. Both scenes are
// chaotic (a touching, frictional block under gravity): a sum added in
// another order differs in its last bit, and within a few hundred steps
// that difference reaches the printed digits, so exact equality is what a
// wrong order fails.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

// A periodic horizontal pipe with a touching block under gravity and every
// contact term on: friction, cohesion, rolling friction, eq. (13)'s onset
// and the central dashpot (the default). Its pairs cross the periodic seam.
SceneParams dem_block() {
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

struct Outcome {
  std::vector<ParticleView> particles;
  StabilityWatch watch;
  std::vector<double> u, v, p;
  long rebuilds = 0;
};

Outcome run(const SceneParams& s, double t_end, int threads) {
  Simulation sim(s, s.particles.list);
  sim.set_threads(threads);
  EXPECT_TRUE(sim.advance_to(t_end)) << sim.watch().reason;
  Outcome o{sim.snapshot(), sim.watch(), {}, {}, {}, sim.neighbour_rebuilds()};
  if (const GasSolver* g = sim.gas()) {
    o.u = g->u;
    o.v = g->v;
    o.p = g->p;
  }
  return o;
}

void expect_same_to_the_bit(const Outcome& a, const Outcome& b) {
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

TEST(Threads, DemBlockIsTheSameToTheBitOnOneTwoAndThreeThreads) {
  const SceneParams s = dem_block();
  const Outcome one = run(s, 0.02, 1);
  // The block did move and touch: otherwise equality would prove nothing.
  ASSERT_GT(one.watch.sliding_contact_steps, 1000);
  ASSERT_GT(one.rebuilds, 10);
  for (const int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    expect_same_to_the_bit(one, run(s, 0.02, threads));
  }
}

// The same with rough pipe walls: the virtual wall's draws are keyed by
// particle, wall and step, not taken from a shared generator in the
// candidates' order.
TEST(Threads, RoughWallsAreTheSameToTheBitOnOneAndTwoThreads) {
  SceneParams s = dem_block();
  s.wall_roughness = 4.0;
  const Outcome one = run(s, 0.02, 1);
  ASSERT_GT(one.watch.sliding_contact_steps, 1000);
  const Outcome smooth = run(dem_block(), 0.02, 1);
  ASSERT_NE(one.watch.wall_impulse[1], smooth.watch.wall_impulse[1]) << "the roughness changed nothing";
  expect_same_to_the_bit(one, run(s, 0.02, 2));
}

TEST(Threads, CoupledBedIsTheSameToTheBitOnOneAndTwoThreads) {
  // A bed lifted by the gas: drag, porosity, the gas solve and the
  // contacts all take part.
  SceneParams s = vertical_bed_scene(0.1, 3.0, 300, 1.05);
  s.pipe.ends = Ends::periodic;
  const Outcome one = run(s, 0.01, 1);
  ASSERT_FALSE(one.u.empty());
  ASSERT_GT(one.watch.sliding_contact_steps, 100);
  expect_same_to_the_bit(one, run(s, 0.01, 2));
}

}  // namespace
}  // namespace pneumap::test
