// localisation_step_loop VARIANT N: N particle-filter frames of 200 particles -- a
// prediction and an update with the readings a walking robot has in one frame (two
// beacons with ranges and a goal's bearing: "update"; one beacon: "one"; those three and
// six points of the halfway line: "lines"), the estimate after each -- or the bare loop
// ("harness"); for callgrind (tools/bench-callgrind loc).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "localisation_frame.hpp"
#include "quadfuzz/localisation/particle_filter.hpp"

namespace {
volatile float g_sink;
}

int main(int argc, char** argv) {
  using namespace quadfuzz::localisation;
  if (argc != 3) {
    std::fprintf(stderr, "usage: localisation_step_loop update|one|lines|harness N\n");
    return 2;
  }
  const long n = std::atol(argv[2]);
  const char* v = argv[1];
  const bool harness = !std::strcmp(v, "harness"), one = !std::strcmp(v, "one"),
             with_lines = !std::strcmp(v, "lines");
  if (!harness && !one && !with_lines && std::strcmp(v, "update")) return 2;
  ParticleFilter f(FieldMap::legged2005(), FilterParams{});
  f.reset_to(-1.0f, 0.5f, 0.3f, 0.2f, 0.1f);
  // The benchmarks' frame (localisation_frame.hpp), with a little of each frame's own variation.
  const Observation* obs = quadfuzz::bench::kFrameLandmarks;
  const auto lines = quadfuzz::bench::frame_line_points();
  float acc = 0;
  for (long k = 0; k < n; ++k) {
    if (harness) {
      asm volatile("" : : "r"(obs) : "memory");
      acc += obs[k % 3].bearing_rad;
      continue;
    }
    f.predict(0.004f, 0, 0.002f * static_cast<float>(k % 3 - 1));
    f.update(obs, one ? 1 : 3, with_lines ? lines.data() : nullptr, with_lines ? 6 : 0);
    acc += f.estimate().x_m;
  }
  g_sink = acc;
  return 0;
}
