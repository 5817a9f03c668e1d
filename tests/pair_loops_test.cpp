// The two pair loops (engine/contact/kernels_impl.hpp): the dense one,
// every listed pair in vector registers, and the sparse one, which leaves
// a pair apart at its distance test. pair_contacts picks one by the last
// step's share of pairs in contact; both must give every particle the same
// force, torque and rolling torque to round-off, on one thread and on two.
// The bed: the stirred, touching periodic block of bit_equal.hpp with
// every contact term on (friction, cohesion, rolling, onset, central), some
// of its pairs touching or parting within the step (the dense loop's pairs
// computed alone).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bit_equal.hpp"
#include "engine/contact/kernels.hpp"

namespace pneumap::test {
namespace {

struct Forces {
  std::vector<double> fx, fy, torque, rolling;
  double max_overlap = 0;
  long sliding = 0, touching = 0;
};

// One pass of the scene's pair kernel over `p`, with the dense loop or the
// sparse one (the last step's count of pairs in contact set to make
// pair_contacts pick it).
Forces one_pass(const SceneParams& s, const Particles& p, bool dense, int threads) {
  const double d = s.particles.diameter;
  NeighbourList nl;
  nl.configure(s.pipe.length, s.pipe.diameter, d, 0.1 * d, true);
  nl.set_threads(threads);
  Particles q = p;
  nl.rebuild(q);
  nl.pair_forces.touching = dense ? static_cast<long>(nl.partner.size()) : 0;
  ContactContext ctx;
  ctx.pair = pair_contact_model(s);
  ctx.wall = wall_contact_model(s);
  ctx.radius = 0.5 * d;
  ctx.dt = 5e-6;
  ctx.length = s.pipe.length;
  ctx.width = s.pipe.diameter;
  ctx.threads = threads;
  const ContactTerms terms{true, true, true, true, true};
  for (auto* v : {&q.fx, &q.fy, &q.torque, &q.rolling_torque}) std::fill(v->begin(), v->end(), 0.0);
  ContactWatch watch;
  select_pair_kernel(ctx.pair, terms, true)(q, nl, ctx, watch);
  return {q.fx, q.fy, q.torque, q.rolling_torque, watch.max_overlap, watch.sliding_contacts, nl.pair_forces.touching};
}

double largest(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(PairLoops, DenseAndSparseLoopsGiveTheSameForcesToRoundOff) {
  const SceneParams s = dem_block();
  Simulation sim(s, s.particles.list);
  ASSERT_TRUE(sim.advance_to(0.0002)) << sim.watch().reason;
  const Particles p = sim.particles();
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    const Forces sparse = one_pass(s, p, false, threads), dense = one_pass(s, p, true, threads);
    // The bed touches and slides: otherwise agreement would prove nothing.
    ASSERT_GT(sparse.touching, 300);
    ASSERT_GT(sparse.sliding, 10);
    EXPECT_EQ(dense.touching, sparse.touching);
    EXPECT_EQ(dense.sliding, sparse.sliding);
    EXPECT_EQ(dense.max_overlap, sparse.max_overlap);  // the same overlaps, max is exact
    // Both evaluate the same formulas; they differ in fused multiply-adds
    // and in which zeros they add, a few ulps of a particle's largest term
    // (each particle's force is a sum of at most six contacts): 1e-12 of
    // the bed's largest force is far above that and far below any change
    // of formula (a term or a coefficient wrong by 1e-6).
    const std::vector<double>* a[] = {&sparse.fx, &sparse.fy, &sparse.torque, &sparse.rolling};
    const std::vector<double>* b[] = {&dense.fx, &dense.fy, &dense.torque, &dense.rolling};
    for (int v = 0; v < 4; ++v) {
      const double scale = largest(*a[v]);
      ASSERT_GT(scale, 0.0);
      for (std::size_t i = 0; i < a[v]->size(); ++i)
        ASSERT_NEAR((*a[v])[i], (*b[v])[i], 1e-12 * scale) << "array " << v << ", particle " << i;
    }
  }
}

}  // namespace
}  // namespace pneumap::test
