// ns per control tick: the walk engine (pattern + four paw loci + IK + clipping) and the
// motion node around it (watchdog, sequence checks). Instruction counts:
// tools/bench-callgrind gait (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/motion_node.hpp"

namespace {

using namespace quadfuzz;

void BM_WalkTick(benchmark::State& state) {
  gait::WalkEngine w(gait::RobotModel{}, gait::GaitParams{});
  gait::WalkInput in;
  in.command = static_cast<gait::StepCommand>(state.range(0));
  for (auto _ : state) {
    const gait::WalkOutput o = w.step(in);
    benchmark::DoNotOptimize(o.joints[0]);
  }
  state.SetLabel(gait::to_string(in.command));
}
BENCHMARK(BM_WalkTick)->Name("walk_tick")->Arg(0)->Arg(3)->Arg(6)->Arg(7);

void BM_MotionNodeTick(benchmark::State& state) {
  runtime::MotionNode node(runtime::MotionConfig{});
  int64_t t = 0;
  int32_t seq = 0;
  for (auto _ : state) {
    runtime::MotionInput in;
    in.utime = t += 8000;
    if (seq % 15 == 0)
      in.command = runtime::StepCommandIn{t, seq, static_cast<gait::StepCommand>(seq % 9)};
    ++seq;
    const runtime::MotionOutput o = node.step(in);
    benchmark::DoNotOptimize(o.walk.joints[0]);
  }
}
BENCHMARK(BM_MotionNodeTick)->Name("motion_node_tick/command_mix");

}  // namespace

BENCHMARK_MAIN();
