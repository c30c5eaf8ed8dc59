// The particle filter's frame (prediction, update, estimate) in wall time, by particles
// (Google Benchmark); the repeatable figure is the instruction count (tools/bench-callgrind
// loc). docs/localisation.md.
#include <benchmark/benchmark.h>

#include "localisation_frame.hpp"
#include "quadfuzz/localisation/particle_filter.hpp"

namespace {

using namespace quadfuzz::localisation;

// A frame of the benchmarks' robot (localisation_frame.hpp): its three landmarks, and with
// `lines` six points of the halfway line as well.
void filter_frames(benchmark::State& state, bool lines) {
  FilterParams p;
  p.particles = static_cast<int>(state.range(0));
  ParticleFilter f(FieldMap::legged2005(), p);
  f.reset_to(-1.0f, 0.5f, 0.3f, 0.2f, 0.1f);
  const auto points = quadfuzz::bench::frame_line_points();
  for (auto _ : state) {
    f.predict(0.004f, 0, 0.001f);
    f.update(quadfuzz::bench::kFrameLandmarks, 3, lines ? points.data() : nullptr, lines ? 6 : 0);
    benchmark::DoNotOptimize(f.estimate());
  }
}

void BM_FilterFrame(benchmark::State& state) {
  filter_frames(state, false);
}
BENCHMARK(BM_FilterFrame)->Arg(50)->Arg(100)->Arg(200)->Arg(256);

void BM_FilterFrameWithLines(benchmark::State& state) {
  filter_frames(state, true);
}
BENCHMARK(BM_FilterFrameWithLines)->Arg(200);

}  // namespace

BENCHMARK_MAIN();
