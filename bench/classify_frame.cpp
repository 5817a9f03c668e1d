// The classifier's cost per frame: the statistics of one frame (grid,
// dense regions, the lower-wall bed, profiles) for frames of each regime
// built by tests/regime_frames.hpp, at the paper's pipe.
//
// Sample run:
//   cmake --build build --target classify_frame
//   taskset -c 1 build/bench/classify_frame

#include <benchmark/benchmark.h>

#include "classifiers/frame_statistics.hpp"
#include "regime_frames.hpp"

namespace {

using namespace pneumap;

template <class Make>
void run(benchmark::State& state, Make make) {
  const PipeGeometry pipe = test::paper_pipe(true);
  const Frame frame = make(pipe);
  for (auto _ : state) benchmark::DoNotOptimize(frame_statistics(frame, pipe));
  state.counters["particles"] = static_cast<double>(frame.particles.size());
  state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(frame.particles.size()),
                                                         benchmark::Counter::kIsIterationInvariantRate |
                                                             benchmark::Counter::kInvert);
}

void BM_Suspension(benchmark::State& s) { run(s, [](auto& p) { return test::uniform_suspension(p, 1, 1)[0]; }); }
void BM_Dunes(benchmark::State& s) { run(s, [](auto& p) { return test::dunes(p, 1, 1)[0]; }); }
void BM_Slug(benchmark::State& s) { run(s, [](auto& p) { return test::plug(p, 1, true, 1)[0]; }); }

BENCHMARK(BM_Suspension);
BENCHMARK(BM_Dunes);
BENCHMARK(BM_Slug);

}  // namespace

BENCHMARK_MAIN();
