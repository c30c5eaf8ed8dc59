// The distributed mode's simulator node: the simulated body (runtime/sim_body.hpp) paced by
// the wall clock, one controller tick of physics per tick period, its sensors published on
// an LCM bus (and into a log), its servos driven by the newest valid joint_targets_t it
// receives (from quadfuzz-robot or `quadfuzz motion`), behavior_t counted as the
// controller's decisions. Host side.
#pragma once

#include <lcm/lcm.h>

#include <cstdint>
#include <string>

#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/runtime/sim_body.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"

namespace quadfuzz::runtime {

struct SimNodeCounters {
  int64_t targets_received = 0, targets_rejected = 0;  // joint_targets_t decoded / refused
  int64_t decisions = 0;                               // behavior_t heard
};

/// The node's side of the body: sensors onto the bus and the log, the tick's targets from
/// the bus (every message waiting is handled first, without blocking).
class SimNodeDriver {
 public:
  /// Subscribes to joint_targets_t and behavior_t on `bus`.
  SimNodeDriver(lcm_t* bus, LogPublisher& out, const scenario::TaskSpec& task);
  ~SimNodeDriver();
  SimNodeDriver(const SimNodeDriver&) = delete;
  SimNodeDriver& operator=(const SimNodeDriver&) = delete;

  void vision(const vision_t& m);
  TickTargets targets(const joint_state_t& js, gait::JointArray& targets);
  void truth(const truth_t& m);
  bool ended(const RunResult& r) const;
  /// Handles every message waiting on the bus (the targets' and behaviours' handlers).
  void drain();
  const SimNodeCounters& counters() const { return counters_; }

 private:
  static void on_targets(const lcm_recv_buf_t* rbuf, const char*, void* self);
  static void on_behavior(const lcm_recv_buf_t* rbuf, const char*, void* self);

  lcm_t* bus_;
  LogPublisher& out_;
  const scenario::TaskSpec& task_;
  lcm_subscription_t* targets_sub_ = nullptr;
  lcm_subscription_t* behavior_sub_ = nullptr;
  bool fresh_ = false;
  gait::JointArray latest_{};
  SimNodeCounters counters_;
};

/// Runs the node for the scenario's time (or until an attacking robot scores), paced in real
/// time; the robot starts in the stance of `gait` (the controller's gait). Throws
/// std::runtime_error if the simulation diverges (with the time) or the log cannot be opened.
RunResult run_sim_node(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                       const gait::GaitParams& gait, lcm_t* bus, const std::string& log_path,
                       SimNodeCounters& counters);

}  // namespace quadfuzz::runtime
