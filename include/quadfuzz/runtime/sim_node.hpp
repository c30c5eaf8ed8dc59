// The distributed mode's simulator node: the simulated body (runtime/sim_body.hpp) paced by
// the wall clock, one controller tick of physics per tick period, its sensors published on
// an LCM bus (and into a log), its servos driven by the newest valid joint_targets_t it
// receives (from quadfuzz-robot or `quadfuzz motion`): decoded and validated, then taken in
// sequence (runtime/sequence_gate.hpp: a late or repeated one is ignored, a gap counted, a
// restarted sender taken after 0.5 s without targets). behavior_t is counted as the
// controller's decisions, its fault counters kept for the summary and its pose estimate
// judged against the truth (RunResult::loc, as lockstep's). The scenario's bus
// faults (runtime/bus_faults.hpp) sit between the node and the bus in both directions, and
// its simulator pause stops physics and messages for a while. Host side.
#pragma once

#include <lcm/lcm.h>

#include <cstdint>
#include <string>
#include <vector>

#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/runtime/bus_faults.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/sequence_gate.hpp"
#include "quadfuzz/runtime/sim_body.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"

namespace quadfuzz::runtime {

struct SimNodeCounters {
  int64_t targets_received = 0, targets_rejected = 0;  // joint_targets_t decoded / refused
  SequenceCounts targets;  // the decoded ones' sequence: taken, lost, reordered, restarts
  int64_t decisions = 0;   // behavior_t heard
  int64_t behaviors_rejected = 0;
  // The controller's own counters, from the last behavior_t heard: messages it rejected by
  // validation, frames it ignored out of sequence, decisions on stale vision.
  int32_t controller_bad_messages = 0, controller_stale_frames = 0, controller_stale_vision = 0;
  BusFaultCounters bus_out, bus_in;  // the scenario's bus faults, each direction
  double paused_s = 0;               // wall time the simulator stood paused
};

/// The node's side of the body: sensors onto the bus and the log, the tick's targets from
/// the bus (every message waiting is handled first, without blocking).
class SimNodeDriver {
 public:
  /// Subscribes to joint_targets_t and behavior_t on `bus`; every message to and from the
  /// bus through the scenario's bus faults, every message sent into the log `out` as it is.
  SimNodeDriver(lcm_t* bus, LogPublisher& log, const scenario::Scenario& scenario);
  ~SimNodeDriver();
  SimNodeDriver(const SimNodeDriver&) = delete;
  SimNodeDriver& operator=(const SimNodeDriver&) = delete;

  void vision(const vision_t& m);
  TickTargets targets(const joint_state_t& js, gait::JointArray& targets);
  void truth(const truth_t& m);
  bool ended(const RunResult& r) const;
  /// Handles every message waiting on the bus (the targets' and behaviours' handlers), and
  /// the delayed messages whose time has come.
  void drain();
  SimNodeCounters counters() const;
  /// The controller's pose estimates (its behavior_t) against the truth.
  RunResult::Localisation localisation() const { return pose_judge_.result(); }

  /// The sequence gate's silence after which a sender is taken as restarted, us.
  static constexpr int64_t kTargetsTimeoutUs = 500'000;

 private:
  static void on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  void receive(const std::string& channel, const void* data, int size);
  auto to_receiver();  // the bus faults' deliveries, in and out
  auto to_bus();
  template <class Msg>
  void send(const char* channel, const Msg& m);

  lcm_t* bus_;
  LogPublisher& log_;
  const scenario::TaskSpec& task_;
  double kidnap_at_s_;  // the scenario's kidnap, s (< 0: none)
  BusFaults out_faults_, in_faults_;
  SequenceGate gate_{kTargetsTimeoutUs};
  lcm_subscription_t* targets_sub_ = nullptr;
  lcm_subscription_t* behavior_sub_ = nullptr;
  int64_t now_us_ = 0;  // the simulator's clock at the last tick
  bool fresh_ = false;
  gait::JointArray latest_{};
  std::vector<unsigned char> buf_;
  SimNodeCounters counters_;
  sim::RobotPose2D truth_;  // the last truth published
  bool have_truth_ = false;
  PoseJudge pose_judge_;
};

/// Runs the node for the scenario's time (or until an attacking robot scores), paced in real
/// time, through the scenario's pause if it has one; the robot starts in the stance of `gait`
/// (the controller's gait). Throws
/// std::runtime_error if the simulation diverges (with the time) or the log cannot be opened.
RunResult run_sim_node(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                       const gait::GaitParams& gait, lcm_t* bus, const std::string& log_path,
                       SimNodeCounters& counters);

}  // namespace quadfuzz::runtime
