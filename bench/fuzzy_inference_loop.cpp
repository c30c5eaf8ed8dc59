// fuzzy_inference_loop ENGINE N: runs N inferences of the approach-ball FLC with ENGINE in
// {double, float, fixed, fuzzylite, harness} over the benchmark's input table. Run under callgrind
// twice (two N) and divide the difference by the difference of N: instructions per
// inference, free of set-up cost (tools/bench-callgrind).
#include <cstring>

#include "fuzzy_inputs.hpp"

namespace {

volatile double g_sink;
constexpr size_t kTable = 4096;  // a power of two: the index is a mask, not a division

template <class S>
void run(const quadfuzz::fuzzy::FlcSpec& spec, long n) {
  const auto flc = quadfuzz::fuzzy::ApproachFlc<S>::build(spec, nullptr);
  const auto xs = quadfuzz::bench::convert<S>(quadfuzz::bench::make_inputs(spec, kTable));
  typename quadfuzz::fuzzy::ApproachFlc<S>::Result r;
  double acc = 0;
  for (long k = 0; k < n; ++k) {
    flc->infer(xs[static_cast<size_t>(k) & (kTable - 1)], r);
    acc += quadfuzz::fuzzy::ScalarOps<S>::to_double(r.output);
  }
  g_sink = acc;
}

// The loop alone (same table walk and accumulation, no inference): the harness's own cost,
// subtracted by tools/bench-callgrind.
void run_harness(const quadfuzz::fuzzy::FlcSpec& spec, long n) {
  const auto xs = quadfuzz::bench::make_inputs(spec, kTable);
  double acc = 0;
  for (long k = 0; k < n; ++k) {
    const auto& x = xs[static_cast<size_t>(k) & (kTable - 1)];
    asm volatile("" : : "r"(&x) : "memory");  // as opaque as a call that reads x
    acc += x[0];
  }
  g_sink = acc;
}

void run_fuzzylite(const quadfuzz::fuzzy::FlcSpec& spec, long n) {
  auto engine = quadfuzz::bench::fuzzylite_engine(spec);
  const auto xs = quadfuzz::bench::make_inputs(spec, kTable);
  double acc = 0;
  for (long k = 0; k < n; ++k) {
    for (size_t i = 0; i < 3; ++i)
      engine->getInputVariable(i)->setValue(xs[static_cast<size_t>(k) & (kTable - 1)][i]);
    engine->process();
    acc += engine->getOutputVariable(0)->getValue();
  }
  g_sink = acc;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzzy_inference_loop double|float|fixed|fuzzylite|harness N\n");
    return 2;
  }
  const auto spec = quadfuzz::bench::load_spec();
  const long n = std::atol(argv[2]);
  if (!std::strcmp(argv[1], "double"))
    run<double>(spec, n);
  else if (!std::strcmp(argv[1], "float"))
    run<float>(spec, n);
  else if (!std::strcmp(argv[1], "fixed"))
    run<quadfuzz::fuzzy::Fixed>(spec, n);
  else if (!std::strcmp(argv[1], "fuzzylite"))
    run_fuzzylite(spec, n);
  else if (!std::strcmp(argv[1], "harness"))
    run_harness(spec, n);
  else
    return 2;
  return 0;
}
