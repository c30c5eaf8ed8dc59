#include "quadfuzz/runtime/robot_controller.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::runtime {
namespace {

// The behaviours as configured, the localiser told how the gait carries the body (what it
// puts the field lines' points on the ground with).
behaviors::AttackerParams with_stance(const RobotConfig& c) noexcept {
  behaviors::AttackerParams a = c.behavior;
  a.localiser.body_height_m = c.motion.gait.stance_height_m + c.motion.model.paw_radius_m;
  a.localiser.body_tilt_rad = c.motion.gait.body_tilt_rad;
  return a;
}

}  // namespace

std::vector<std::string> RobotConfig::validate() const {
  std::vector<std::string> e = motion.validate();
  if (delay_steps < 0 || delay_steps > ActuationDelay::kMaxSteps)
    e.push_back("delay_steps: expected 0.." + std::to_string(ActuationDelay::kMaxSteps));
  if (settle_cycles < 0) e.push_back("settle_cycles: expected >= 0");
  if (!(tilt_guard_rad >= 0)) e.push_back("safety.tilt_guard_deg: expected >= 0");
  if (tilt_hold_steps < 1) e.push_back("safety.tilt_hold_steps: expected >= 1");
  if (!(body_silence_s >= 0)) e.push_back("safety.body_silence_s: expected >= 0 s");
  // The paw kick asked of a gait it does not fit would be a STOP at every kick.
  if (e.empty() && behavior.kick.paw)
    if (const std::string why = gait::WalkEngine(motion.model, motion.gait).kick_problem();
        !why.empty())
      e.push_back("kick.paw: expected a gait the paw kick fits; " + why);
  return e;
}

void RobotController::guard_tilt(const std::array<double, 3>& a) noexcept {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!(n > 1e-6) || !std::isfinite(n)) return;
  const double pitch = std::asin(std::clamp(a[0] / n, -1.0, 1.0));  // + nose up
  const double roll = std::asin(std::clamp(a[1] / n, -1.0, 1.0));   // + right side down
  const int64_t settle =
      static_cast<int64_t>(config_.settle_cycles) * config_.motion.gait.cycle_ticks;
  if (tick_ < settle || stand_samples_ == 0) {  // standing still: how level looks
    ++stand_samples_;
    stand_pitch_rad_ += (pitch - stand_pitch_rad_) / static_cast<double>(stand_samples_);
    stand_roll_rad_ += (roll - stand_roll_rad_) / static_cast<double>(stand_samples_);
    return;
  }
  if (std::fabs(pitch - stand_pitch_rad_) > config_.tilt_guard_rad ||
      std::fabs(roll - stand_roll_rad_) > config_.tilt_guard_rad) {
    if (tick_ >= tilt_until_tick_) ++tilt_trips_;
    tilt_until_tick_ =
        tick_ + static_cast<int64_t>(config_.tilt_hold_steps) * config_.motion.gait.cycle_ticks;
  }
}

RobotController::RobotController(const RobotConfig& config, const behaviors::ApproachBall& approach,
                                 const behaviors::ApproachBall* task_flc) noexcept
    : config_(config),
      attacker_(with_stance(config), approach, task_flc),
      delay_(config.delay_steps),
      motion_(config.motion) {}

behaviors::Odometry pending_motion(const gait::GaitParams& gp, const ActuationDelay& delay,
                                   gait::BodyVelocity commanded,
                                   const std::array<gait::Vec3, gait::kNumLegs>& homes) noexcept {
  behaviors::Odometry ahead;
  for (int i = 0; i < delay.steps(); ++i) {
    commanded = gait::blend_toward_command(gp, commanded, delay.due(i), homes);
    ahead = behaviors::followed_by(ahead, behaviors::odometry_over(commanded, gp.cycle_s()));
  }
  return ahead;
}

RobotOutput RobotController::step(const RobotInput& in) noexcept {
  if (in.accel_m_s2) {
    heard_body_ = true;
    last_body_us_ = in.utime;
  }
  if (heard_body_ && config_.body_silence_s > 0 &&
      static_cast<double>(in.utime - last_body_us_) > config_.body_silence_s * 1e6) {
    if (!holding_) ++body_holds_;
    holding_ = true;
    ++held_ticks_;
    RobotOutput held = last_out_;
    held.decided = held.sent_new = false;
    held.held = true;
    return held;
  }
  holding_ = false;
  const int cycle = config_.motion.gait.cycle_ticks;
  const double dt = config_.motion.gait.tick_s;
  behaviors::AttackerInput ai;
  ai.utime = in.utime;
  ai.vision = in.vision;
  // Odometry from what the gait executed: its paws on the ground over the last tick.
  ai.odometry = behaviors::odometry_over(velocity_, dt);
  ai.commanded = behaviors::odometry_over(commanded_, dt);
  ai.decide = tick_ >= static_cast<int64_t>(config_.settle_cycles) * cycle && tick_ % cycle == 0;
  if (ai.decide && delay_.steps() > 0 && config_.behavior.predict_pending)
    ai.pending = pending_motion(config_.motion.gait, delay_, commanded_, motion_.walk().homes());
  const behaviors::AttackerOutput ao = attacker_.step(ai);

  RobotOutput out;
  if (ai.decide) {
    out.decided = true;
    gait::StepCommand c = config_.fixed_command ? *config_.fixed_command : ao.command;
    if (team_ && !config_.fixed_command) {
      c = team_->decide(attacker_, c, in.utime);
      // A pass the team layer chose aims the attacker's next decisions at the mate.
      if (team_->pass_to() != 0)
        attacker_.aim_at(team_->pass_x_m(), team_->pass_y_m());
      else
        attacker_.aim_at_goal();
    }
    out.decided_command = last_decided_ = in.stand ? gait::StepCommand::kStop : c;
    executing_ = delay_.push(out.decided_command);
    ++decisions_;
    out.sent_new = true;
  }
  if (in.accel_m_s2 && config_.tilt_guard_rad > 0) guard_tilt(*in.accel_m_s2);
  const bool tilted = tick_ < tilt_until_tick_;
  ++tick_;
  // The executing command is sent every tick, each message with the next sequence number
  // (the motion node's watchdog and loss counters see a steady stream).
  out.sent = StepCommandIn{in.utime, static_cast<int32_t>(seq_++),
                           tilted ? config_.tilt_reaction : executing_};
  MotionInput mi;
  mi.utime = in.utime;
  mi.command = out.sent;
  if (!config_.fixed_command) mi.head_rad = {ao.head.tilt_rad, ao.head.pan_rad, ao.head.nod_rad};
  out.motion = motion_.step(mi);
  velocity_ = out.motion.walk.stance_velocity;
  commanded_ = out.motion.walk.velocity;
  last_out_ = out;
  return out;
}

}  // namespace quadfuzz::runtime
