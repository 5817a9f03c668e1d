// sim --threads N: every sum of a step is added in the one-thread order,
// so a run on N threads is the same to the bit as on one. Both scenes are
// chaotic (a touching, frictional block under gravity): a sum added in
// another order differs in its last bit, and within a few hundred steps
// that difference reaches the printed digits, so exact equality is what a
// wrong order fails.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bit_equal.hpp"

namespace pneumap::test {
namespace {

TEST(Threads, DemBlockIsTheSameToTheBitOnOneTwoAndThreeThreads) {
  const SceneParams s = dem_block();
  const RunEnd one = run_to(s, 0.02, 1);
  // The block did move and touch: otherwise equality would prove nothing.
  ASSERT_GT(one.watch.sliding_contact_steps, 1000);
  ASSERT_GT(one.rebuilds, 10);
  for (const int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    expect_same_to_the_bit(one, run_to(s, 0.02, threads));
  }
}

// The same with rough pipe walls: the virtual wall's draws are keyed by
// particle, wall and step, not taken from a shared generator in the
// candidates' order.
TEST(Threads, RoughWallsAreTheSameToTheBitOnOneAndTwoThreads) {
  SceneParams s = dem_block();
  s.wall_roughness = 4.0;
  const RunEnd one = run_to(s, 0.02, 1);
  ASSERT_GT(one.watch.sliding_contact_steps, 1000);
  const RunEnd smooth = run_to(dem_block(), 0.02, 1);
  ASSERT_NE(one.watch.wall_impulse[1], smooth.watch.wall_impulse[1]) << "the roughness changed nothing";
  expect_same_to_the_bit(one, run_to(s, 0.02, 2));
}

TEST(Threads, CoupledBedIsTheSameToTheBitOnOneAndTwoThreads) {
  // A bed lifted by the gas: drag, porosity, the gas solve and the
  // contacts all take part.
  SceneParams s = vertical_bed_scene(0.1, 3.0, 300, 1.05);
  s.pipe.ends = Ends::periodic;
  const RunEnd one = run_to(s, 0.01, 1);
  ASSERT_FALSE(one.u.empty());
  ASSERT_GT(one.watch.sliding_contact_steps, 100);
  expect_same_to_the_bit(one, run_to(s, 0.01, 2));
}

}  // namespace
}  // namespace pneumap::test
