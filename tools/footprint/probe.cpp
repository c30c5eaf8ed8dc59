// Footprint probe, built for each target by tools/footprint (QF_CORE_ONLY builds): prints
// one JSON object with the static RAM of the core's objects (sizeof: all their storage is
// inline, nothing on the heap after construction) and the stack a controller tick uses,
// measured by painting a thread's stack, running ticks on it and finding the high-water
// mark (less the same thread's use without ticks).
//   probe FLL
#include <pthread.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"

using namespace quadfuzz;

namespace {

constexpr size_t kStack = 256 * 1024;
constexpr unsigned char kPaint = 0xa5;

struct Job {
  runtime::RobotController* ctl = nullptr;
  int ticks = 0;
};

void* run_ticks(void* arg) {
  auto* job = static_cast<Job*>(arg);
  for (int k = 0; k < job->ticks; ++k) {
    behaviors::VisionFrame v;
    v.utime = k * 8000;
    v.frame = k;
    v.ball_seen = true;
    v.ball_px = 20 + (k % 30);
    v.ball = {0.1 * ((k % 7) - 3), -0.2};  // bearing, elevation in the camera frame
    v.goal_seen = k % 3 == 0;
    v.goal_bearing_rad = 0.3;
    v.goal_width_px = 40;
    job->ctl->step({k * 8000, v});
  }
  return nullptr;
}

// Bytes of the painted stack that `job` touched.
size_t stack_used(Job job) {
  std::vector<unsigned char> stack(kStack, kPaint);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack.data(), stack.size());
  pthread_t t;
  if (pthread_create(&t, &attr, &run_ticks, &job) != 0) return 0;
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
  size_t untouched = 0;  // the stack grows down on every target here
  while (untouched < stack.size() && stack[untouched] == kPaint)
    ++untouched;
  return stack.size() - untouched;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: probe FLL\n");
    return 2;
  }
  const fuzzy::FllResult r = fuzzy::read_fll_file(argv[1]);
  if (!r.spec) {
    std::fprintf(stderr, "probe: %s\n", r.errors.empty() ? argv[1] : r.errors[0].c_str());
    return 2;
  }
  auto flc = behaviors::ApproachBall::build(*r.spec, nullptr);
  if (!flc) {
    std::fprintf(stderr, "probe: %s does not fit the approach behaviour\n", argv[1]);
    return 2;
  }
  runtime::RobotController ctl(runtime::RobotConfig{}, *flc);
  const size_t idle = stack_used({&ctl, 0});
  const size_t busy = stack_used({&ctl, 2000});  // 16 s of ticks: every behaviour decides
  std::printf(
      "{\"flc_fixed_bytes\": %zu, \"flc_double_bytes\": %zu, \"approach_ball_bytes\": %zu, "
      "\"robot_controller_bytes\": %zu, \"tick_stack_bytes\": %zu}\n",
      sizeof(fuzzy::ApproachFlc<fuzzy::Fixed>), sizeof(fuzzy::ApproachFlc<double>),
      sizeof(behaviors::ApproachBall), sizeof(runtime::RobotController),
      busy > idle ? busy - idle : 0);
  return 0;
}
