// The regime classifiers on frames built by construction
// (tests/regime_frames.hpp): each regime over many random draws, the edge
// cases, and the statistics they rest on.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "classifiers/concentration_grid.hpp"
#include "classifiers/dense_regions.hpp"
#include "classifiers/frame_statistics.hpp"
#include "classifiers/regime.hpp"
#include "classifiers/thresholds.hpp"
#include "regime_frames.hpp"

namespace pneumap {
namespace {

using test::FrameBuilder;
using test::paper_pipe;

constexpr int draws = 40;  // random draws per regime

Classification classify(const PipeGeometry& pipe, const std::vector<Frame>& frames) {
  RegimeClassifier c(pipe);
  for (const Frame& f : frames) c.add(f);
  return c.result();
}

// Every draw of a generator gets the expected label; failures print the
// classifier's reason.
template <class Make>
void expect_label(const PipeGeometry& pipe, const std::string& regime, Make make) {
  int right = 0;
  for (unsigned seed = 1; seed <= draws; ++seed) {
    const Classification c = classify(pipe, make(seed));
    if (c.regime == regime) ++right;
    else ADD_FAILURE() << "seed " << seed << ": " << c.regime << " (" << c.reason << ")";
  }
  EXPECT_EQ(right, draws) << regime;
}

TEST(RegimeLabels, UniformSuspensionIsHomogeneousInAHorizontalPipe) {
  const PipeGeometry pipe = paper_pipe(true);
  expect_label(pipe, "homogeneous", [&](unsigned s) { return test::uniform_suspension(pipe, s); });
}

TEST(RegimeLabels, UniformSuspensionIsDispersedInAVerticalPipe) {
  const PipeGeometry pipe = paper_pipe(false);
  expect_label(pipe, "dispersed", [&](unsigned s) { return test::uniform_suspension(pipe, s); });
}

TEST(RegimeLabels, ThinLayerUnderThinningSuspensionIsStratified) {
  const PipeGeometry pipe = paper_pipe(true);
  expect_label(pipe, "stratified", [&](unsigned s) { return test::stratified_layer(pipe, s); });
}

// The paper's stratified flow read from the transverse profile: a
// saltating layer whose particles touch neither each other nor the wall
// (so the contact-chain layer holds none of them) is stratified, not
// homogeneous.
TEST(RegimeLabels, SaltatingLayerUnderThinningSuspensionIsStratified) {
  const PipeGeometry pipe = paper_pipe(true);
  const FrameStatistics s = frame_statistics(test::saltating_layer(pipe, 3, 1)[0], pipe);
  // A few suspended particles land on the wall; the layer itself is not
  // in the contact-chain bed, which alone would not call it a layer.
  EXPECT_LT(s.layer_share, thresholds::layer_min_share) << "the generator's layer must not touch";
  EXPECT_GT(s.suspended_share, 0.8) << "by contacts alone it is all suspension";
  expect_label(pipe, "stratified", [&](unsigned s) { return test::saltating_layer(pipe, s); });
}

// The paper's homogeneous flow at 30 m/s still feels gravity ("minimal
// non-homogeneity"): a suspension thinning smoothly upwards holds twice a
// uniform share near the wall, but no step, and is not a layer.
TEST(RegimeLabels, SuspensionThinningSmoothlyIsHomogeneous) {
  const PipeGeometry pipe = paper_pipe(true);
  const FrameStatistics s = frame_statistics(test::thinning_suspension(pipe, 5, 1)[0], pipe);
  EXPECT_GT(s.wall_band_share, thresholds::wall_band_min_excess * s.wall_band_uniform_share)
      << "the generator must put a gradient's share near the wall";
  expect_label(pipe, "homogeneous", [&](unsigned s) { return test::thinning_suspension(pipe, s); });
}

TEST(RegimeLabels, SeparateHeapsUnderSuspensionAreDunes) {
  const PipeGeometry pipe = paper_pipe(true);
  expect_label(pipe, "dunes", [&](unsigned s) { return test::dunes(pipe, s); });
}

TEST(RegimeLabels, PlugFillingTheCrossSectionIsSlug) {
  const PipeGeometry pipe = paper_pipe(true);
  expect_label(pipe, "slug", [&](unsigned s) { return test::plug(pipe, s, false); });
  expect_label(pipe, "slug", [&](unsigned s) { return test::plug(pipe, 1000 + s, true); });
}

TEST(RegimeLabels, PlugInAVerticalPipeIsPlug) {
  const PipeGeometry pipe = paper_pipe(false);
  expect_label(pipe, "plug", [&](unsigned s) { return test::plug(pipe, s, false); });
  expect_label(pipe, "plug", [&](unsigned s) { return test::plug(pipe, 1000 + s, true); });
}

// The frames agree with their window: full confidence on clean cases.
TEST(RegimeLabels, CleanCasesHaveFullConfidence) {
  const PipeGeometry pipe = paper_pipe(true);
  const Classification c = classify(pipe, test::dunes(pipe, 7, 10));
  EXPECT_EQ(c.regime, "dunes");
  EXPECT_EQ(c.frames, 10);
  EXPECT_DOUBLE_EQ(c.confidence, 1.0);
  EXPECT_GT(c.persistence, 0.9);  // rigid heaps keep their particles
}

// A pipe that is not 40 mm across: the thresholds scale with d and D.
TEST(RegimeLabels, AnotherPipeSize) {
  PipeGeometry pipe = paper_pipe(true);
  pipe.diameter = 0.06;
  pipe.length = 1.5;
  pipe.particle_diameter = 3.0e-3;
  expect_label(pipe, "slug", [&](unsigned s) { return test::plug(pipe, s, false); });
  expect_label(pipe, "dunes", [&](unsigned s) { return test::dunes(pipe, s); });
  expect_label(pipe, "homogeneous", [&](unsigned s) { return test::uniform_suspension(pipe, s); });
}

// --- Edge cases ----------------------------------------------------------

TEST(RegimeEdges, OneFrameIsEnough) {
  const PipeGeometry pipe = paper_pipe(true);
  const Classification c = classify(pipe, test::plug(pipe, 3, true, 1));
  EXPECT_EQ(c.regime, "slug");
  EXPECT_EQ(c.frames, 1);
  EXPECT_TRUE(std::isnan(c.persistence));  // nothing to compare with
}

TEST(RegimeEdges, OneParticleIsUnclassified) {
  const PipeGeometry pipe = paper_pipe(true);
  Frame f;
  f.particles.push_back({0, 0.5, 0.02, 1.0, 0.0});
  const Classification c = classify(pipe, {f, f});
  EXPECT_EQ(c.regime, "unclassified");
  EXPECT_EQ(c.mean.particles, 1);
}

TEST(RegimeEdges, EmptyFrameIsUnclassified) {
  const PipeGeometry pipe = paper_pipe(false);
  const Classification c = classify(pipe, {Frame{}});
  EXPECT_EQ(c.regime, "unclassified");
}

TEST(RegimeEdges, NoFrameIsAnError) {
  RegimeClassifier c(paper_pipe(true));
  EXPECT_THROW(c.result(), std::logic_error);
}

TEST(RegimeEdges, ParticleOutsideThePipeIsAnError) {
  const PipeGeometry pipe = paper_pipe(true);
  Frame f;
  f.particles.push_back({4, 0.5, 0.041, 0, 0});
  RegimeClassifier c(pipe);
  try {
    c.add(f);
    FAIL() << "accepted y = 0.041 in a 0.04 m pipe";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("particle 4"), std::string::npos) << e.what();
  }
  f.particles[0] = {5, 1.2, 0.02, 0, 0};
  EXPECT_THROW(c.add(f), std::invalid_argument);
}

TEST(RegimeEdges, FramesOutOfTimeOrderAreAnError) {
  const PipeGeometry pipe = paper_pipe(true);
  std::vector<Frame> frames = test::uniform_suspension(pipe, 2, 2);
  RegimeClassifier c(pipe);
  c.add(frames[1]);
  EXPECT_THROW(c.add(frames[0]), std::invalid_argument);
}

// --- Statistics -------------------------------------------------------------

TEST(ConcentrationStatistics, ProfilesSumToTheParticleCount) {
  const PipeGeometry pipe = paper_pipe(true);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Frame f = test::dunes(pipe, seed, 1)[0];
    const FrameStatistics s = frame_statistics(f, pipe);
    const double n = static_cast<double>(f.particles.size());
    EXPECT_DOUBLE_EQ(std::accumulate(s.axial_profile.begin(), s.axial_profile.end(), 0.0), n);
    EXPECT_DOUBLE_EQ(std::accumulate(s.transverse_profile.begin(), s.transverse_profile.end(), 0.0), n);
    EXPECT_EQ(s.axial_profile.size(), 25u);       // 1 m in 40 mm bins
    EXPECT_EQ(s.transverse_profile.size(), 14u);  // 40 mm in 2.8 mm bins
    // Suspended means in neither a dense region nor the bed.
    EXPECT_LE(s.suspended_share, 1 - std::max(s.dense_share, s.bed_share) + 1e-12);
    EXPECT_GE(s.suspended_share, 1 - s.dense_share - s.bed_share - 1e-12);
    EXPECT_GT(s.heap_share, 0.0);
  }
}

// The grid holds the solids' area exactly, through the walls and the
// periodic end: cloud-in-cell weights sum to one per particle.
TEST(ConcentrationStatistics, GridConservesSolidArea) {
  const PipeGeometry pipe = paper_pipe(true);
  const Frame f = test::plug(pipe, 4, true, 1)[0];
  const ConcentrationGrid g = area_fraction_grid(f, pipe);
  EXPECT_EQ(g.ny, 7);  // 40 mm / (2 x 2.8 mm), rounded down
  EXPECT_EQ(g.nx, 175);
  const double area = std::accumulate(g.area_fraction.begin(), g.area_fraction.end(), 0.0) * g.hx * g.hy;
  const double discs = f.particles.size() * std::numbers::pi / 4 * pipe.particle_diameter * pipe.particle_diameter;
  EXPECT_NEAR(area / discs, 1.0, 1e-12);
}

// A single layer on the wall is below the dense threshold everywhere, two
// layers above it everywhere; the row's mean is the layer's disc area over
// the row's area exactly.
TEST(ConcentrationStatistics, PackingFractionsOfKnownLayers) {
  const PipeGeometry pipe = paper_pipe(true);
  for (double top : {0.6, 1.5}) {
    FrameBuilder b(pipe, 1);
    b.packed(0, pipe.length, [&](double) { return top * b.d(); }, 0.0, 0.0);
    Frame f;
    f.particles = b.frames(1, 0.01)[0].particles;
    const ConcentrationGrid g = area_fraction_grid(f, pipe);
    double lo = 1, hi = 0, mean = 0;
    for (int i = 0; i < g.nx; ++i) {
      lo = std::min(lo, g.at(i, 0));
      hi = std::max(hi, g.at(i, 0));
      mean += g.at(i, 0) / g.nx;
    }
    const double disc = std::numbers::pi / 4 * pipe.particle_diameter * pipe.particle_diameter;
    if (top < 1) {
      EXPECT_NEAR(mean, f.particles.size() * disc / (pipe.length * g.hy), 1e-12);  // all of it in row 0
      EXPECT_LT(hi, thresholds::dense_area_fraction);
    } else {
      EXPECT_GT(lo, thresholds::dense_area_fraction);
    }
  }
}

// A plug across the periodic end is one region; in a pipe with end walls
// the same particles are two.
TEST(ConcentrationStatistics, RegionAcrossThePeriodicEndCountsOnce) {
  PipeGeometry pipe = paper_pipe(true);
  FrameBuilder b(pipe, 3);
  b.packed(0.9, 0.2, [&](double) { return pipe.diameter; }, 0.0, 0.0);
  Frame f;
  f.particles = b.frames(1, 0.01)[0].particles;
  const ConcentrationGrid g = area_fraction_grid(f, pipe);
  std::vector<DenseRegion> r = dense_regions(f, pipe, g);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].spans());
  // All but the block's end columns, where the cells are partly empty.
  EXPECT_GE(r[0].members.size(), 0.95 * f.particles.size());
  EXPECT_NEAR(r[0].length, 0.2, 2 * pipe.particle_diameter);
  EXPECT_EQ(frame_statistics(f, pipe).regions, 1);

  pipe.periodic = false;
  r = dense_regions(f, pipe, area_fraction_grid(f, pipe));
  EXPECT_EQ(r.size(), 2u);
}

TEST(ConcentrationStatistics, AxialExtentAroundTheEnd) {
  const double d = 0.01;
  EXPECT_NEAR(axial_extent({0.95, 0.99, 0.02, 0.05}, d, 1.0, true), 0.10 + d, 1e-12);
  EXPECT_NEAR(axial_extent({0.95, 0.99, 0.02, 0.05}, d, 1.0, false), 0.97 + d, 1e-12);
  EXPECT_NEAR(axial_extent({0.5}, d, 1.0, true), d, 1e-12);
}

// Poisson scatter is taken out of the axial variation: a uniform
// suspension has an excess near 0, a suspension crowded into a third of
// the pipe one near sqrt(2) (counts 3x the mean in a third, 0 elsewhere).
TEST(ConcentrationStatistics, AxialVariationBeyondRandom) {
  const PipeGeometry pipe = paper_pipe(false);
  double uniform = 0;
  for (unsigned seed = 1; seed <= 10; ++seed)
    uniform += frame_statistics(test::uniform_suspension(pipe, seed, 1)[0], pipe).axial_cv_excess / 10;
  EXPECT_LT(uniform, 0.15);

  FrameBuilder b(pipe, 9);
  for (int k = 0; k < 600; ++k) b.place(b.uniform(0.0, 1.0 / 3), b.uniform(0.0, pipe.diameter), 10, false);
  const FrameStatistics s = frame_statistics(b.frames(1, 0.01)[0], pipe);
  EXPECT_NEAR(s.axial_cv_excess, std::sqrt(2.0), 0.15);
  EXPECT_EQ(decide_regime(s, NAN, pipe).regime, "unclassified");  // suspended, but not spread
}

// Persistence: rigidly moving heaps keep their particles (only suspended
// particles crossing their edge cells come and go, a few per cent);
// dense regions whose particles are all replaced between frames do not persist.
TEST(ConcentrationStatistics, PersistenceSeesLastingAndPassingClusters) {
  const PipeGeometry pipe = paper_pipe(true);
  EXPECT_GT(classify(pipe, test::dunes(pipe, 5, 5)).persistence, 0.8);

  std::vector<Frame> passing = test::plug(pipe, 5, false, 2);
  for (ParticleRecord& p : passing[1].particles) p.id += 100000;  // other particles in the same places
  const Classification c = classify(pipe, passing);
  EXPECT_DOUBLE_EQ(c.persistence, 0.0);
  EXPECT_NE(c.regime, "slug");
}

}  // namespace
}  // namespace pneumap
