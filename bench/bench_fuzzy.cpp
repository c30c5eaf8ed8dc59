// ns per inference of the approach-ball FLC: the engine in double, float and Q16.16 fixed
// point, side by side with fuzzylite 6.0 on the same FLC and the same inputs.
// Instruction counts: tools/bench-callgrind (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include "fuzzy_inputs.hpp"

namespace quadfuzz::bench {
namespace {

constexpr size_t kInputs = 4096;

template <class S>
void BM_Engine(benchmark::State& state) {
  const auto spec = load_spec();
  const auto flc = fuzzy::ApproachFlc<S>::build(spec, nullptr);
  const auto xs = convert<S>(make_inputs(spec, kInputs));
  typename fuzzy::ApproachFlc<S>::Result r;
  size_t k = 0;
  for (auto _ : state) {
    flc->infer(xs[k], r);
    benchmark::DoNotOptimize(r.output);
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Engine<double>)->Name("flc/double");
BENCHMARK(BM_Engine<float>)->Name("flc/float");
BENCHMARK(BM_Engine<fuzzy::Fixed>)->Name("flc/fixed_q16_16");

void BM_Fuzzylite(benchmark::State& state) {
  const auto spec = load_spec();
  auto engine = fuzzylite_engine(spec);
  const auto xs = make_inputs(spec, kInputs);
  fl::InputVariable* in[3] = {engine->getInputVariable(0), engine->getInputVariable(1),
                              engine->getInputVariable(2)};
  fl::OutputVariable* out = engine->getOutputVariable(0);
  size_t k = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < 3; ++i)
      in[i]->setValue(xs[k][i]);
    engine->process();
    benchmark::DoNotOptimize(out->getValue());
    k = (k + 1) % kInputs;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Fuzzylite)->Name("flc/fuzzylite_6.0");

}  // namespace
}  // namespace quadfuzz::bench

BENCHMARK_MAIN();
