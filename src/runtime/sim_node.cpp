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
#include <thread>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"

namespace quadfuzz::runtime {

SimNodeDriver::SimNodeDriver(lcm_t* bus, LogPublisher& log, const scenario::Scenario& sc)
    : bus_(bus),
      log_(log),
      task_(sc.task),
      kidnap_at_s_(sc.faults.kidnap_at_s),
      out_faults_(sc.faults, sc.world.seed, 1),
      in_faults_(sc.faults, sc.world.seed, 2) {
  if (bus_) {
    targets_sub_ = lcm_subscribe(bus_, channels::kJointTargets, &SimNodeDriver::on_message, this);
    behavior_sub_ = lcm_subscribe(bus_, channels::kBehavior, &SimNodeDriver::on_message, this);
  }
}

SimNodeDriver::~SimNodeDriver() {
  if (targets_sub_) lcm_unsubscribe(bus_, targets_sub_);
  if (behavior_sub_) lcm_unsubscribe(bus_, behavior_sub_);
}

// Where the bus faults deliver: received messages to receive(), sent ones onto the bus.
auto SimNodeDriver::to_receiver() {
  return [this](const std::string& c, const void* data, int size) { receive(c, data, size); };
}

auto SimNodeDriver::to_bus() {
  return [this](const std::string& c, const void* data, int size) {
    lcm_publish(bus_, c.c_str(), data, static_cast<unsigned>(size));
  };
}

void SimNodeDriver::on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* self) {
  auto* d = static_cast<SimNodeDriver*>(self);
  d->in_faults_.pass(channel, rbuf->data, static_cast<int>(rbuf->data_size), d->now_us_,
                     d->to_receiver());
}

void SimNodeDriver::receive(const std::string& channel, const void* data, int size) {
  if (channel == channels::kBehavior) {
    behavior_t m{};
    if (!msg::decode(data, size, m)) {
      ++counters_.behaviors_rejected;
      return;
    }
    ++counters_.decisions;
    // The estimate against the truth last published (about 100 Hz: within 10 ms of it).
    if (m.pose_valid && have_truth_) {
      const double now_s = static_cast<double>(now_us_) * 1e-6;
      pose_judge_.judge(m.x_m, m.y_m, m.heading_rad, truth_,
                        kidnap_at_s_ >= 0 && now_s >= kidnap_at_s_ ? kidnap_at_s_ : -1.0, now_us_);
    }
    counters_.controller_bad_messages = m.bad_messages;
    counters_.controller_stale_frames = m.stale_frames;
    counters_.controller_stale_vision = m.stale_vision;
    return;
  }
  joint_targets_t m{};
  if (!msg::decode(data, size, m)) {
    ++counters_.targets_rejected;
    return;
  }
  ++counters_.targets_received;
  if (!gate_.take(m.seq, now_us_)) return;  // late or repeated: the servos keep the newer
  for (int j = 0; j < gait::kNumJoints; ++j)
    latest_[static_cast<size_t>(j)] = m.position_rad[j];
  fresh_ = true;
}

void SimNodeDriver::drain() {
  if (!bus_) return;
  in_faults_.release(now_us_, to_receiver());
  out_faults_.release(now_us_, to_bus());
  pollfd p{lcm_get_fileno(bus_), POLLIN, 0};
  while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN))
    lcm_handle(bus_);
}

SimNodeCounters SimNodeDriver::counters() const {
  SimNodeCounters c = counters_;
  c.targets = gate_.counts();
  c.bus_out = out_faults_.counters();
  c.bus_in = in_faults_.counters();
  return c;
}

template <class Msg>
void SimNodeDriver::send(const char* channel, const Msg& m) {
  log_.publish(channel, m);
  if (!bus_) return;
  const int n = msg::encode(m, buf_);
  if (n <= 0) return;
  out_faults_.pass(channel, buf_.data(), n, now_us_, to_bus());
}

void SimNodeDriver::vision(const vision_t& m) {
  send(channels::kVision, m);
}

TickTargets SimNodeDriver::targets(const joint_state_t& js, gait::JointArray& targets) {
  now_us_ = js.utime;
  send(channels::kJointState, js);
  drain();
  if (!fresh_) return TickTargets::kKeep;
  fresh_ = false;
  targets = latest_;
  return TickTargets::kSet;
}

void SimNodeDriver::truth(const truth_t& m) {
  truth_ = {m.robot_x_m, m.robot_y_m, m.robot_heading_rad};
  have_truth_ = true;
  send(channels::kTruth, m);
}

bool SimNodeDriver::ended(const RunResult& r) const {
  // A goal (a fall does not stop the node, nor a ball out of play: it has no referee either,
  // and a distributed run plays on).
  return task_over(task_, r.scored, false, false, false);
}

RunResult run_sim_node(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                       const gait::GaitParams& gait, lcm_t* bus, const std::string& log_path,
                       SimNodeCounters& counters) {
  LogPublisher log(log_path, nullptr);  // the bus is the driver's, through the bus faults
  SimNodeDriver driver(bus, log, sc);
  SimBody body(sc, robot, gait::WalkEngine(gait::RobotModel{}, gait).stance_pose(), gait.tick_s);
  FixedRateLoop loop(static_cast<int64_t>(std::llround(gait.tick_s * 1e9)));
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  const int64_t pause_from_us =
      static_cast<int64_t>(std::llround(sc.faults.sim_pause_from_s * 1e6));
  bool paused = !sc.faults.pauses();
  double paused_s = 0;
  loop.run(
      [&](uint64_t) {
        if (!paused && body.world().utime() >= pause_from_us) {
          // A stalled process: no physics, no messages, the socket unread; the loop counts
          // the periods missed and goes on at the next deadline.
          paused = true;
          const auto p0 = std::chrono::steady_clock::now();
          std::this_thread::sleep_for(std::chrono::duration<double>(sc.faults.sim_pause_s));
          paused_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
        }
        stop = !body.tick(driver);
      },
      stop);
  counters = driver.counters();
  counters.paused_s = paused_s;
  RunResult res = body.finish(t0);
  res.loc = driver.localisation();
  res.steps = static_cast<int32_t>(counters.decisions);
  judge(res, sc.task);
  return res;
}

}  // namespace quadfuzz::runtime
