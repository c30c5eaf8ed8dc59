// Footprint probe, built for each target by tools/footprint (QF_CORE_ONLY builds): prints
// one JSON object with the static RAM of the core's objects (sizeof: all their storage is
// inline, nothing on the heap after construction) and the stack a controller tick uses,
// measured by painting a thread's stack, running ticks on it and finding the high-water
// mark (less the same thread's use without ticks); a scripted camera takes the FSM through
// all four states (states_reached says how many it reached). The camera shows the ball and
// the goal, no landmarks, so the attack that aims by the pose (the default) has no pose to aim
// by and never kicks: the ticks run once with the default and once aiming at the goal the
// map remembers (the paper's aim); the figures are the larger stack and the states of both.
//   probe FLL
#include <pthread.h>

#include <algorithm>
#include <array>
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
  unsigned states = 0;  // bit per attacker state the ticks reached
};

// A scripted camera: nothing for 2.4 s (LookForBall), then, every 4 s, the ball straight
// ahead growing from 12 to 72 px (far to under 0.3 m: ApproachBall, then the near-ball
// states) with the goal seen off to one side in odd rounds (AlignToGoal) and ahead in even
// ones (Kick).
behaviors::VisionFrame scripted_frame(int k) {
  behaviors::VisionFrame v;
  v.utime = int64_t{k} * 8000;
  v.frame = k;
  if (k < 300) return v;
  const int round = (k - 300) / 500, phase = (k - 300) % 500;
  v.ball_seen = true;
  v.ball_px = 12 + 60.0 * phase / 500;
  v.ball = {0.02 * ((k % 5) - 2), -0.3};  // bearing, elevation in the camera frame
  v.goal_seen = phase > 250;
  v.goal_bearing_rad = round % 2 ? 0.8 : 0.05;
  v.goal_width_px = 60;
  return v;
}

void* run_ticks(void* arg) {
  auto* job = static_cast<Job*>(arg);
  for (int k = 0; k < job->ticks; ++k) {
    // Level on the accelerometer: the tilt guard runs (and never trips).
    job->ctl->step({int64_t{k} * 8000, scripted_frame(k), std::array<double, 3>{0, 0, 9.81}});
    job->states |= 1u << static_cast<unsigned>(job->ctl->attacker().state());
  }
  return nullptr;
}

// Bytes of the painted stack that `job` touched.
size_t stack_used(Job& job) {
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
  runtime::RobotConfig by_map_cfg;
  by_map_cfg.behavior.shoot_by_pose = false;
  runtime::RobotController by_map(by_map_cfg, *flc);
  // 24 s of ticks each, a decision every cycle
  Job idle_job{&ctl, 0}, busy_job{&ctl, 3000}, by_map_job{&by_map, 3000};
  const size_t idle = stack_used(idle_job);
  const size_t busy = std::max(stack_used(busy_job), stack_used(by_map_job));
  int states = 0;
  for (unsigned b = busy_job.states | by_map_job.states; b; b >>= 1)
    states += b & 1;
  std::printf(
      "{\"flc_fixed_bytes\": %zu, \"flc_double_bytes\": %zu, \"approach_ball_bytes\": %zu, "
      "\"robot_controller_bytes\": %zu, \"tick_stack_bytes\": %zu, \"states_reached\": %d}\n",
      sizeof(fuzzy::ApproachFlc<fuzzy::Fixed>), sizeof(fuzzy::ApproachFlc<double>),
      sizeof(behaviors::ApproachBall), sizeof(runtime::RobotController),
      busy > idle ? busy - idle : 0, states);
  return 0;
}
