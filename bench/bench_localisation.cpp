// The particle filter's frame (prediction, update, estimate) in wall time, by particles
// (Google Benchmark); the repeatable figure is the instruction count (tools/bench-callgrind
// loc). docs/localisation.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "quadfuzz/localisation/particle_filter.hpp"

namespace {

using namespace quadfuzz::localisation;

void BM_FilterFrame(benchmark::State& state) {
  FilterParams p;
  p.particles = static_cast<int>(state.range(0));
  ParticleFilter f(FieldMap::legged2005(), p);
  f.reset_to(-1.0f, 0.5f, 0.3f, 0.2f, 0.1f);
  const Observation obs[3] = {{2, 0.28f, 2.7f}, {0, -1.05f, 3.5f}, {4, -0.45f, 0}};
  for (auto _ : state) {
    f.predict(0.004f, 0, 0.001f);
    f.update(obs, 3);
    benchmark::DoNotOptimize(f.estimate());
  }
}
BENCHMARK(BM_FilterFrame)->Arg(50)->Arg(100)->Arg(200)->Arg(256);

// The same frame with six points of the halfway line as well.
void BM_FilterFrameWithLines(benchmark::State& state) {
  FilterParams p;
  p.particles = static_cast<int>(state.range(0));
  ParticleFilter f(FieldMap::legged2005(), p);
  f.reset_to(-1.0f, 0.5f, 0.3f, 0.2f, 0.1f);
  const Observation obs[3] = {{2, 0.28f, 2.7f}, {0, -1.05f, 3.5f}, {4, -0.45f, 0}};
  LinePoint lines[6];
  for (int i = 0; i < 6; ++i) {
    const float dx = 1.0f, dy = 0.4f + 0.1f * static_cast<float>(i) - 0.5f;
    lines[i] = {std::cos(0.3f) * dx + std::sin(0.3f) * dy,
                -std::sin(0.3f) * dx + std::cos(0.3f) * dy};
  }
  for (auto _ : state) {
    f.predict(0.004f, 0, 0.001f);
    f.update(obs, 3, lines, 6);
    benchmark::DoNotOptimize(f.estimate());
  }
}
BENCHMARK(BM_FilterFrameWithLines)->Arg(200);

}  // namespace

BENCHMARK_MAIN();
