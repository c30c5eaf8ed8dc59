// The motion node's core: step commands in, joint targets out, once per control tick. It
// knows nothing about transport (the LCM adapter and the lockstep runner both call step()).
// A command older than the timeout stops the robot (the watchdog) and is reported; commands
// carry a sequence number, checked by a SequenceGate (runtime/sequence_gate.hpp): loss (a
// gap) and reordering (an older seq) are counted and an out-of-order command is ignored --
// except after a silence longer than the timeout, when any sequence number starts a new
// stream (a restarted sender counts from 0 again).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/sequence_gate.hpp"

namespace quadfuzz::runtime {

struct MotionConfig {
  gait::RobotModel model;
  gait::GaitParams gait;
  int64_t command_timeout_us = 500'000;  // no command for this long: STOP
  std::vector<std::string> validate() const;
};

/// A received step command (the fields of step_command_t the node uses).
struct StepCommandIn {
  int64_t utime = 0;  // when it was decided, us
  int32_t seq = 0;
  gait::StepCommand command = gait::StepCommand::kStop;  // the wire's code only in the adapter
};

struct MotionInput {
  int64_t utime = 0;                           // this tick's time, us (sim time in lockstep)
  std::optional<StepCommandIn> command;        // a command that arrived since the last tick
  std::array<double, 3> head_rad = {0, 0, 0};  // tilt, pan, nod targets
};

struct MotionOutput {
  gait::WalkOutput walk;
  gait::StepCommand executing = gait::StepCommand::kStop;
  bool watchdog_stopped = false;  // no fresh command: the robot is being stopped
};

struct MotionCounters {
  uint32_t commands = 0;        // accepted
  uint32_t invalid = 0;         // bad command code (answered with STOP)
  uint32_t lost = 0;            // sequence numbers skipped
  uint32_t reordered = 0;       // older than the last accepted, ignored
  uint32_t restarts = 0;        // an older sequence number after a silence: a new stream
  uint32_t watchdog_trips = 0;  // times the watchdog stopped the robot
};

class MotionNode {
 public:
  explicit MotionNode(const MotionConfig& config) noexcept
      : config_(config), walk_(config.model, config.gait), gate_(config.command_timeout_us) {}
  MotionOutput step(const MotionInput& in) noexcept;
  const MotionCounters& counters() const noexcept { return counters_; }
  const gait::WalkEngine& walk() const noexcept { return walk_; }

 private:
  MotionConfig config_;
  gait::WalkEngine walk_;
  MotionCounters counters_;
  SequenceGate gate_;
  gait::StepCommand command_ = gait::StepCommand::kStop;
  bool watchdog_ = true;  // until the first command arrives the robot stands
};

}  // namespace quadfuzz::runtime
