#include "quadfuzz/runtime/sim_node.hpp"

#include <poll.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <stdexcept>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"

namespace quadfuzz::runtime {

SimNodeDriver::SimNodeDriver(lcm_t* bus, LogPublisher& out, const scenario::TaskSpec& task)
    : bus_(bus), out_(out), task_(task) {
  if (bus_) {
    targets_sub_ = lcm_subscribe(bus_, channels::kJointTargets, &SimNodeDriver::on_targets, this);
    behavior_sub_ = lcm_subscribe(bus_, channels::kBehavior, &SimNodeDriver::on_behavior, this);
  }
}

SimNodeDriver::~SimNodeDriver() {
  if (targets_sub_) lcm_unsubscribe(bus_, targets_sub_);
  if (behavior_sub_) lcm_unsubscribe(bus_, behavior_sub_);
}

void SimNodeDriver::on_targets(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* d = static_cast<SimNodeDriver*>(self);
  joint_targets_t m{};
  if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
    ++d->counters_.targets_rejected;
    return;
  }
  ++d->counters_.targets_received;
  for (int j = 0; j < gait::kNumJoints; ++j)
    d->latest_[static_cast<size_t>(j)] = m.position_rad[j];
  d->fresh_ = true;
}

void SimNodeDriver::on_behavior(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  behavior_t m{};
  if (msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m))
    ++static_cast<SimNodeDriver*>(self)->counters_.decisions;
}

void SimNodeDriver::drain() {
  if (!bus_) return;
  pollfd p{lcm_get_fileno(bus_), POLLIN, 0};
  while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN))
    lcm_handle(bus_);
}

void SimNodeDriver::vision(const vision_t& m) {
  out_.publish(channels::kVision, m);
}

TickTargets SimNodeDriver::targets(const joint_state_t& js, gait::JointArray& targets) {
  out_.publish(channels::kJointState, js);
  drain();
  if (!fresh_) return TickTargets::kKeep;
  fresh_ = false;
  targets = latest_;
  return TickTargets::kSet;
}

void SimNodeDriver::truth(const truth_t& m) {
  out_.publish(channels::kTruth, m);
}

bool SimNodeDriver::ended(const RunResult& r) const {
  return task_.kind == scenario::TaskSpec::Kind::kAttack && r.scored;
}

RunResult run_sim_node(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                       const gait::GaitParams& gait, lcm_t* bus, const std::string& log_path,
                       SimNodeCounters& counters) {
  LogPublisher out(log_path, bus);
  SimNodeDriver driver(bus, out, sc.task);
  SimBody body(sc, robot, gait::WalkEngine(gait::RobotModel{}, gait).stance_pose(), gait.tick_s);
  FixedRateLoop loop(static_cast<int64_t>(std::llround(gait.tick_s * 1e9)));
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  loop.run([&](uint64_t) { stop = !body.tick(driver); }, stop);
  counters = driver.counters();
  RunResult res = body.finish(t0);
  res.steps = static_cast<int32_t>(counters.decisions);
  judge(res, sc.task);
  return res;
}

}  // namespace quadfuzz::runtime
