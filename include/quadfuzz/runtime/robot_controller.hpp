// The robot's controller as one object (docs/architecture.md §3): behaviours (the attacker FSM)
// decide one one-step command per step, the actuation delay holds it back, and the motion node
// turns the executed command and the head targets into joint targets every tick. Both
// runtimes call step() once per controller tick: the lockstep runner (the simulator is
// the clock) and quadfuzz-robot (paced by the fixed-rate loop, on LCM). noexcept, no heap.
//
// Steps: a decision every gait cycle, after `settle_cycles` cycles of standing, so that
// every run starts from a settled stance. With `fixed_command` set the behaviours are
// bypassed (the walking tests of `quadfuzz sim --command`), the head looks straight ahead.
// A tilt guard on the trunk's accelerometer stops the walk while the body tips, and a body
// watchdog holds the joints where they are while the trunk's readings stop (RobotConfig).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/behaviors/team.hpp"
#include "quadfuzz/runtime/actuation_delay.hpp"
#include "quadfuzz/runtime/motion_node.hpp"

namespace quadfuzz::runtime {

struct RobotConfig {
  MotionConfig motion;
  behaviors::AttackerParams behavior;
  int delay_steps = 1;
  int settle_cycles = 2;
  std::optional<gait::StepCommand> fixed_command;
  // The tilt guard: when the trunk's accelerometer says the body pitches or rolls more than
  // tilt_guard_rad away from how it stood while settling (a climb onto a goal wall, a post or
  // a pinned ball tips it), the command being executed is replaced by tilt_reaction for
  // tilt_hold_steps steps. 0: off. 12 deg: clear of the trot's own sway (about 5 deg).
  double tilt_guard_rad = 12 * (M_PI / 180);  // as the file's degrees are read
  gait::StepCommand tilt_reaction = gait::StepCommand::kStop;
  int tilt_hold_steps = 1;
  // The body watchdog: once the trunk's readings (RobotInput.accel_m_s2) have come, a
  // silence longer than this holds everything -- the joint targets stay the last ones sent,
  // no decision, no step, the gait's phase kept -- until they come again. A stalled body
  // (a simulator that stops, a sensor board that hangs) finds the legs where it left them
  // instead of a gait run on blind. 0: off. 0.1 s: 12 ticks, clear of the bus's delays.
  double body_silence_s = 0.1;
  std::vector<std::string> validate() const;
};

/// The body's motion over the decisions still in `delay` (the next to execute first), each
/// one gait cycle at the velocity the gait blends to from `commanded` (its commanded velocity
/// now), in the body frame of now: what a decision taken now looks through
/// (behaviors::AttackerInput::pending). The lockstep controller's and the learners' step
/// model's, so both decide alike.
behaviors::Odometry pending_motion(const gait::GaitParams& gp, const ActuationDelay& delay,
                                   gait::BodyVelocity commanded,
                                   const std::array<gait::Vec3, gait::kNumLegs>& homes) noexcept;

struct RobotInput {
  int64_t utime = 0;
  std::optional<behaviors::VisionFrame> vision;     // a new exposure since the last tick
  std::optional<std::array<double, 3>> accel_m_s2;  // the trunk's accelerometer, body frame
  bool stand = false;  // stand still (a match: before a kick-off, or down): decide STOP
};

struct RobotOutput {
  MotionOutput motion;   // joint targets in motion.walk.joints
  bool decided = false;  // a decision this tick (a step boundary)
  gait::StepCommand decided_command = gait::StepCommand::kStop;
  StepCommandIn sent;     // the command sent to the gait this tick
  bool sent_new = false;  // a new step began with this tick's command
  bool held = false;      // the body watchdog holds: the last tick's targets, nothing sent
};

class RobotController {
 public:
  /// `task_flc`: the task's second FLC, the Dribble FLC (behaviors::Attacker; copied; may be
  /// null).
  RobotController(const RobotConfig& config, const behaviors::ApproachBall& approach,
                  const behaviors::ApproachBall* task_flc = nullptr) noexcept;
  RobotOutput step(const RobotInput& in) noexcept;
  /// Team play (a match): every decision goes through the team layer, which keeps the
  /// attacker's command when it attacks and gives its role's otherwise. Not owned; null: the
  /// lone attacker.
  void set_team(behaviors::TeamPlayer* team) noexcept { team_ = team; }
  const behaviors::TeamPlayer* team() const noexcept { return team_; }
  /// A kick-off restart (Attacker::restart) in the controller's own field frame.
  void restart(double x_m, double y_m, double heading_rad, int64_t utime) noexcept {
    attacker_.restart(x_m, y_m, heading_rad, utime);
  }

  const behaviors::Attacker& attacker() const noexcept { return attacker_; }
  const MotionNode& motion() const noexcept { return motion_; }
  int64_t ticks() const noexcept { return tick_; }
  int32_t decisions() const noexcept { return decisions_; }
  /// The last decision's command (after the team layer and `stand`); STOP before the first.
  gait::StepCommand last_decided() const noexcept { return last_decided_; }
  /// Times the tilt guard took over.
  int32_t tilt_trips() const noexcept { return tilt_trips_; }
  /// Times the body watchdog held (a silence of the trunk's readings), and the ticks held.
  int32_t body_holds() const noexcept { return body_holds_; }
  int64_t held_ticks() const noexcept { return held_ticks_; }
  const RobotConfig& config() const noexcept { return config_; }

 private:
  RobotConfig config_;
  behaviors::Attacker attacker_;
  behaviors::TeamPlayer* team_ = nullptr;
  ActuationDelay delay_;
  MotionNode motion_;
  int64_t tick_ = 0;
  int32_t decisions_ = 0;
  uint32_t seq_ = 0;  // wraps modulo 2^32 (step_command_t.seq is its int32 image)
  gait::StepCommand executing_ = gait::StepCommand::kStop;
  gait::StepCommand last_decided_ = gait::StepCommand::kStop;
  gait::BodyVelocity velocity_;   // the paws on the ground last tick (the odometry of this tick)
  gait::BodyVelocity commanded_;  // the gait's commanded (blended) velocity last tick
  // The tilt guard: the pitch (nose up) and roll while standing, and the guard's hold.
  void guard_tilt(const std::array<double, 3>& accel) noexcept;
  double stand_pitch_rad_ = 0, stand_roll_rad_ = 0;
  int64_t stand_samples_ = 0, tilt_until_tick_ = -1;
  int32_t tilt_trips_ = 0;
  // The body watchdog: when the last reading came, and what the last running tick gave.
  bool heard_body_ = false, holding_ = false;
  int64_t last_body_us_ = 0, held_ticks_ = 0;
  int32_t body_holds_ = 0;
  RobotOutput last_out_;
};

}  // namespace quadfuzz::runtime
