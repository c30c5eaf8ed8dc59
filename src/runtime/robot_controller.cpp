#include "quadfuzz/runtime/robot_controller.hpp"

#include <cmath>

namespace quadfuzz::runtime {

std::vector<std::string> RobotConfig::validate() const {
  std::vector<std::string> e = motion.validate();
  if (delay_steps < 0 || delay_steps > ActuationDelay::kMaxSteps)
    e.push_back("delay_steps: expected 0.." + std::to_string(ActuationDelay::kMaxSteps));
  if (settle_cycles < 0) e.push_back("settle_cycles: expected >= 0");
  return e;
}

RobotController::RobotController(const RobotConfig& config,
                                 const behaviors::ApproachBall& approach) noexcept
    : config_(config),
      attacker_(config.behavior, approach),
      delay_(config.delay_steps),
      motion_(config.motion) {}

RobotOutput RobotController::step(const RobotInput& in) noexcept {
  const int cycle = config_.motion.gait.cycle_ticks;
  const double dt = config_.motion.gait.tick_s;
  behaviors::AttackerInput ai;
  ai.utime = in.utime;
  ai.vision = in.vision;
  // Odometry from what the gait executed: the commanded body velocity over one tick.
  ai.odometry = behaviors::odometry_over(velocity_, dt);
  ai.decide = tick_ >= static_cast<int64_t>(config_.settle_cycles) * cycle && tick_ % cycle == 0;
  const behaviors::AttackerOutput ao = attacker_.step(ai);

  RobotOutput out;
  if (ai.decide) {
    out.decided = true;
    out.decided_command = config_.fixed_command ? *config_.fixed_command : ao.command;
    executing_ = delay_.push(out.decided_command);
    ++decisions_;
    out.sent_new = true;
  }
  ++tick_;
  // The executing command is sent every tick, each message with the next sequence number
  // (the motion node's watchdog and loss counters see a steady stream).
  out.sent = StepCommandIn{in.utime, static_cast<int32_t>(seq_++), executing_};
  MotionInput mi;
  mi.utime = in.utime;
  mi.command = out.sent;
  if (!config_.fixed_command) mi.head_rad = {ao.head.tilt_rad, ao.head.pan_rad, ao.head.nod_rad};
  out.motion = motion_.step(mi);
  velocity_ = out.motion.walk.velocity;
  return out;
}

}  // namespace quadfuzz::runtime
