// gait_tick_loop VARIANT N: N walk-engine ticks under one command (MF, LT, STOP, SIDE_LEFT)
// or a command mix ("mix"), or the bare loop ("harness"); for callgrind
// (tools/bench-callgrind gait).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "quadfuzz/gait/walk_engine.hpp"

namespace {
volatile double g_sink;
}

int main(int argc, char** argv) {
  using namespace quadfuzz::gait;
  if (argc != 3) {
    std::fprintf(stderr, "usage: gait_tick_loop MF|LT|STOP|SIDE_LEFT|mix|harness N\n");
    return 2;
  }
  const long n = std::atol(argv[2]);
  const char* v = argv[1];
  WalkEngine w(RobotModel{}, GaitParams{});
  WalkInput in;
  double acc = 0;
  const bool mix = !std::strcmp(v, "mix"), harness = !std::strcmp(v, "harness");
  if (!mix && !harness) {
    int c = 0;
    while (c < kNumStepCommands && std::strcmp(to_string(static_cast<StepCommand>(c)), v))
      ++c;
    if (c == kNumStepCommands) return 2;
    in.command = static_cast<StepCommand>(c);
  }
  for (long k = 0; k < n; ++k) {
    if (mix) in.command = static_cast<StepCommand>((k / 37) % kNumStepCommands);
    if (harness) {
      asm volatile("" : : "r"(&in) : "memory");
      acc += static_cast<double>(in.command);
      continue;
    }
    acc += w.step(in).joints[0];
  }
  g_sink = acc;
  return 0;
}
