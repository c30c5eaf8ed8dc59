// The distributed attacker as the process tests run it: `quadfuzz-robot` (behaviours +
// gait) and `quadfuzz sim --lcm-url` (the body) as two processes on one udpm URL, the test
// process listening to behavior_t beside them (and doing what it likes to the bus while
// they run). Both programs' JSON summaries come back parsed.
#pragma once

#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <string>
#include <vector>

#include "spawn.hpp"

namespace quadfuzz::test {

/// behavior_t as a third party on the bus sees it (validated like any receiver).
struct BehaviorSeen {
  int received = 0, approaching = 0;
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    auto* b = static_cast<BehaviorSeen*>(self);
    behavior_t m{};
    if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) return;
    ++b->received;
    if (m.state == behavior_t::APPROACH_BALL) ++b->approaching;
  }
};

struct PairRun {
  bool ran = false;  // false: no multicast route (the caller skips)
  int sim_exit = -1, robot_exit = -1;
  std::string sim_out, robot_out;
  nlohmann::json sim, robot;  // the summaries (null if a program failed)
  BehaviorSeen seen;
};

/// Runs the pair for `sim_seconds` of simulation (the robot a few seconds longer) with
/// `sim_args` added to `quadfuzz sim`, calling `during(bus)` every ~50 ms for `watch_s` of
/// wall time while they run.
inline PairRun run_robot_pair(const std::string& url, std::vector<std::string> sim_args,
                              double sim_seconds, double watch_s,
                              const std::function<void(lcm_t*)>& during = {}) {
  PairRun run;
  lcm_t* bus = lcm_create(url.c_str());
  if (bus == nullptr) return run;
  run.ran = true;
  lcm_subscribe(bus, channels::kBehavior, &BehaviorSeen::on, &run.seen);
  Child robot = spawn({QF_ROBOT_BIN, "--lcm-url", url, "--seconds",
                       std::to_string(static_cast<int>(sim_seconds + 4))});
  std::vector<std::string> args = {
      QF_QUADFUZZ_BIN, "sim", "--lcm-url", url, "--seconds", std::to_string(sim_seconds), "--json"};
  args.insert(args.end(), sim_args.begin(), sim_args.end());
  Child sim = spawn(args);
  EXPECT_GT(robot.pid, 0);
  EXPECT_GT(sim.pid, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(watch_s);
  while (std::chrono::steady_clock::now() < until) {
    lcm_handle_timeout(bus, 50);
    if (during) during(bus);
  }
  run.sim_out = finish(sim, &run.sim_exit);
  run.robot_out = finish(robot, &run.robot_exit);
  lcm_destroy(bus);
  if (run.sim_exit == 0) run.sim = nlohmann::json::parse(run.sim_out);
  if (run.robot_exit == 0) run.robot = nlohmann::json::parse(run.robot_out);
  return run;
}

}  // namespace quadfuzz::test
