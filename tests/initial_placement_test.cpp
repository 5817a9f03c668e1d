// particles.init: poured. The particles rained in over the loose length
// from x = 0, none overlapping, spread through it, seeded.

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include "engine/initial.hpp"
#include "scene_file_fixture.hpp"

namespace pneumap::test {
namespace {

constexpr const char* paper_pipe =
    "pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}\n"
    "particles: {loading: 0.16, diameter: 2.8e-3, init: poured, seed: 4}\n"
    "gas: {velocity: 10}\n";

TEST_F(SceneFile, PouredRainsTheParticlesOverTheLooseLengthFromTheClosedEnd) {
  const SceneParams s = load(paper_pipe);
  ASSERT_EQ(s.particles.init, InitKind::poured);
  const double d = s.particles.diameter;
  // The length that holds them at an area fraction of 0.35 across the diameter.
  const double length = s.particles.count * std::numbers::pi / 4 * d * d / (0.35 * s.pipe.diameter);
  EXPECT_NEAR(poured_length(s), length, 1e-12);
  const std::vector<ParticleInit> ps = place_particles(s);
  ASSERT_EQ(static_cast<int>(ps.size()), s.particles.count);
  EXPECT_TRUE(check_placement(s, ps).empty());  // inside the pipe, none overlapping
  int first_half = 0;
  double x_max = 0;
  for (const ParticleInit& p : ps) {
    x_max = std::max(x_max, p.x);
    first_half += p.x < 0.5 * length;
  }
  EXPECT_LE(x_max, length - 0.5 * d);
  EXPECT_GT(x_max, length - 3 * d);  // filled to its end, not bunched at x = 0
  // Uniform over the length: each half holds n/2 within 6 binomial SDs (sqrt(n)/2 = 16).
  EXPECT_NEAR(first_half, s.particles.count / 2, 6 * 16);
  // Not the block: its lattice packs the same particles into 0.64 of this length.
  SceneParams block = s;
  block.particles.init = InitKind::block;
  double block_max = 0;
  for (const ParticleInit& p : place_particles(block)) block_max = std::max(block_max, p.x);
  EXPECT_LT(block_max, 0.7 * length);
  // Seeded: the same seed the same places, another seed others.
  EXPECT_EQ(place_particles(s)[10].x, ps[10].x);
  SceneParams other = s;
  other.particles.seed = 5;
  EXPECT_NE(place_particles(other)[10].x, ps[10].x);
}

TEST_F(SceneFile, PouredIntoTooShortAPipeSaysSoAtTheInitKey) {
  // 2000 particles need 0.88 m at 0.35; 0.3 m would have to hold more
  // than its own area of them.
  const InputError e = error_on(
      "pipe: {orientation: horizontal, length: 0.3, diameter: 0.04}\nparticles:\n  count: 2000\n  init: poured\n",
      "particles.init");
  EXPECT_EQ(e.line, 4);
  EXPECT_NE(e.message.find("too full"), std::string::npos) << e.message;
}

}  // namespace
}  // namespace pneumap::test
