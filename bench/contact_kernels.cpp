// What each contact term costs per listed pair: the pair kernel alone, on
// one settled bed, for each set of terms a scene may carry and each normal
// law. "Leave out what a scene does not need" in figures: a frictionless,
// cohesionless, rolling-free scene runs the cheaper instantiation, and a
// law or term not selected is not in the loop at all.
//
// Sample run:
//   cmake --build build --target contact_kernels
//   taskset -c 0 build/bench/contact_kernels --benchmark_repetitions=3
//
// The bed: bench/settle-2000.yaml's 2000 particles (Table 1, closed
// vertical pipe) settled for 0.3 s, its neighbour list built once. Each
// benchmark clears the forces and runs one pass of the kernel over the
// same particles; the overlaps stay those of the settled bed (the state is
// not advanced), so every variant does the same contacts. Counter:
// ns per listed pair.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/contact/kernels.hpp"
#include "engine/initial.hpp"
#include "engine/simulation.hpp"
#include "study/input/scene_file.hpp"

namespace {

using namespace pneumap;

struct Bed {
  SceneParams scene;
  Particles particles;
  NeighbourList neighbours;
};

const Bed& settled_bed() {
  static const Bed bed = [] {
    Bed b;
    b.scene = load_scene(PNEUMAP_SOURCE_DIR "/bench/settle-2000.yaml");
    Simulation sim(b.scene, place_particles(b.scene));
    sim.advance_to(0.3);
    b.particles = sim.particles();
    const double d = b.scene.particles.diameter;
    b.neighbours.configure(b.scene.pipe.length, b.scene.pipe.diameter, d, 0.1 * d, false);
    b.neighbours.rebuild(b.particles);
    return b;
  }();
  return bed;
}

// The same bed under another law or other terms: the contact model from
// the scene with its contact block changed.
void BM_PairKernel(benchmark::State& state, ContactLaw law, ContactTerms terms) {
  const Bed& bed = settled_bed();
  SceneParams s = bed.scene;
  s.contact = law;
  s.contact.tangential_stiffness = law.model == NormalModel::linear ? law.stiffness : law.tangential_stiffness;
  s.wall = s.contact;
  ContactContext ctx;
  ctx.pair = pair_contact_model(s);
  ctx.wall = wall_contact_model(s);
  ctx.radius = 0.5 * s.particles.diameter;
  ctx.dt = 5e-6;
  ctx.length = s.pipe.length;
  ctx.width = s.pipe.diameter;
  Particles p = bed.particles;
  NeighbourList nl = bed.neighbours;
  const PairKernel kernel = select_pair_kernel(ctx.pair, terms, false);
  for (auto _ : state) {
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.torque.begin(), p.torque.end(), 0.0);
    std::fill(p.rolling_torque.begin(), p.rolling_torque.end(), 0.0);
    ContactWatch watch;
    kernel(p, nl, ctx, watch);
    benchmark::DoNotOptimize(p.fx.data());
  }
  const double pairs = static_cast<double>(nl.pair_count());
  state.counters["ns_per_pair"] =
      benchmark::Counter(pairs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate |
                                                                             benchmark::Counter::kInvert);
  state.counters["pairs"] = pairs;
}

ContactLaw linear(double friction, double cohesion, double rolling) {
  ContactLaw l;
  l.friction = friction;
  l.cohesion = cohesion;
  l.rolling_friction = rolling;
  return l;
}
ContactLaw hertz() {
  ContactLaw l;
  l.model = NormalModel::hertz;
  return l;
}

// Terms: tangential, cohesion, rolling, onset, central dashpot.
BENCHMARK_CAPTURE(BM_PairKernel, linear_normal_only, linear(0, 0, 0), ContactTerms{false, false, false, false});
BENCHMARK_CAPTURE(BM_PairKernel, linear_friction, linear(0.3, 0, 0), ContactTerms{true, false, false, false});
BENCHMARK_CAPTURE(BM_PairKernel, linear_friction_cohesion, linear(0.3, 1e-5, 0), ContactTerms{true, true, false, false});
BENCHMARK_CAPTURE(BM_PairKernel, linear_full_law, linear(0.3, 1e-5, 1e-5), ContactTerms{true, true, true, false});
BENCHMARK_CAPTURE(BM_PairKernel, linear_full_law_onset, linear(0.3, 1e-5, 1e-5), ContactTerms{true, true, true, true});
BENCHMARK_CAPTURE(BM_PairKernel, linear_friction_onset, linear(0.3, 0, 0), ContactTerms{true, false, false, true});
BENCHMARK_CAPTURE(BM_PairKernel, hertz_friction_onset, hertz(), ContactTerms{true, false, false, true});
BENCHMARK_CAPTURE(BM_PairKernel, linear_friction_onset_central, linear(0.3, 0, 0),
                  ContactTerms{true, false, false, true, true});
BENCHMARK_CAPTURE(BM_PairKernel, linear_full_law_onset_central, linear(0.3, 1e-5, 1e-5),
                  ContactTerms{true, true, true, true, true});
BENCHMARK_CAPTURE(BM_PairKernel, hertz_friction_onset_central, hertz(), ContactTerms{true, false, false, true, true});

}  // namespace

BENCHMARK_MAIN();
