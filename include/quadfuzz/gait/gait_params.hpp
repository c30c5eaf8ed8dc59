// Gait parameters, every one with its unit, and the mapping of commands to body velocities.
#pragma once

#include <string>
#include <vector>

#include "quadfuzz/gait/pattern_generator.hpp"
#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::gait {

/// The paw kick (KICK_LEFT, KICK_RIGHT; docs/architecture.md §3): the paws, in the body frame,
/// go through six phases of whole ticks, each a straight line from where the last ended --
/// shift: every paw moves by (shift_x_m, shift_y_m toward the kicking side) from where it was,
/// which moves the body's weight over the three paws that stay down; lift: the kicking paw to
/// the wind-up point (windup_x_m from the body centre, paw_y_m out, lift_z_m above the
/// ground); strike: to (strike_x_m, paw_y_m, strike_z_m above the ground), through the
/// height of a ball's centre, as fast as the joints' speed limits let it; hold there; lower:
/// back to its shifted neutral point; unshift: every paw to its neutral point. The robot then
/// stands until the next cycle boundary, where the walk resumes from standing. The kick's
/// ball is in front of the kicking paw: centre about paw_y_m - shift_y_m from the body's
/// axis, against the chest (measured in ODE: docs/behaviours.md, "The paw kick").
struct KickParams {
  int shift_ticks = 20, lift_ticks = 12, strike_ticks = 10, hold_ticks = 12, lower_ticks = 20,
      unshift_ticks = 22;
  double shift_x_m = 0.015, shift_y_m = 0.02;
  double windup_x_m = 0.075, lift_z_m = 0.035;
  double strike_x_m = 0.15, strike_z_m = 0.045;
  double paw_y_m = 0.065;
  int ticks() const {
    return shift_ticks + lift_ticks + strike_ticks + hold_ticks + lower_ticks + unshift_ticks;
  }
  friend bool operator==(const KickParams&, const KickParams&) = default;
};

// The defaults are the hand-tuned trot the behaviours and the learned FLCs were made with
// (config/gait.toml); config/gait_learned.toml is the learned, faster gait (quadfuzz learn-gait;
// docs/learning.md, "A learned walk").
struct GaitParams {
  double tick_s = 0.008;  // control period (125 Hz: the AIBO's 8 ms joint frame)
  int cycle_ticks = 48;   // one gait cycle, ticks (48 x 8 ms = 0.384 s)
  GaitPattern pattern = GaitPattern::kTrot;
  double duty = 0.5;  // share of the cycle on the ground
  // Stance: the paws' neutral points below and beside the shoulders.
  double stance_height_m = 0.105;  // ground below the shoulders' mid-point (body centre), m
  // Body tilt, nose down positive: the front shoulders sit lower than the hind ones by
  // 2 shoulder_x tan(tilt), and the paws' strokes follow the ground, which the tilted body
  // sees rising toward the front.
  double body_tilt_rad = 0.0;
  // Paw neutral point: x offset from the shoulder (+ forward), front and hind legs. Forward of
  // the shoulders the support sits under the centre of mass, which the head moves forward: in
  // ODE the trot falls within seconds with 0 and walks steadily with 15 mm.
  double home_dx_front_m = 0.015;
  double home_dx_hind_m = 0.015;
  double home_dy_m = 0.012;      // paw neutral point: outward offset from the shoulder
  double step_height_m = 0.012;  // paw lift during swing

  // What the one-step commands mean (body frame).
  double forward_m_s = 0.20;      // MF
  double backward_m_s = 0.12;     // BACKWARD
  double sideways_m_s = 0.08;     // SIDE_LEFT / SIDE_RIGHT
  double turn_rad_s = 1.2;        // LT / RT, on the spot
  double arc_forward_m_s = 0.14;  // LF / RF forward speed
  double arc_turn_rad_s = 0.6;    // LF / RF yaw rate
  // MF's yaw rate: a calibration that cancels the trot's own heading drift (0: none).
  double forward_trim_rad_s = 0.0;
  // SPRINT: MF's direction (and trim) at this speed (0: MF's own speed). The trot makes
  // 0.4 m/s asked (the stroke limit leaves 0.39) about 420 mm/s steady, against MF's 157.
  double sprint_m_s = 0.4;

  // Limits of the omnidirectional velocity.
  double max_vx_m_s = 0.40, max_vy_m_s = 0.15, max_yaw_rad_s = 2.0;  // vx: the sprint's
  double max_stroke_m = 0.075;  // no paw strokes farther than this over one stance
  // Blending: per cycle, the velocity changes by at most these amounts.
  double max_dv_m_s = 0.12, max_dyaw_rad_s = 1.0;

  KickParams kick;

  double cycle_s() const { return tick_s * cycle_ticks; }
  double stance_s() const { return cycle_s() * duty; }
  friend bool operator==(const GaitParams&, const GaitParams&) = default;
  /// Every broken condition, naming the field and what was expected (empty: valid).
  std::vector<std::string> validate() const;
};

/// The body velocity a one-step command stands for (STOP is zero).
BodyVelocity command_velocity(const GaitParams& p, StepCommand c) noexcept;

/// v limited to the omnidirectional limits, then scaled down (direction kept) until no
/// leg's stroke exceeds max_stroke_m. Non-finite components become 0.
BodyVelocity limit_velocity(const GaitParams& p, const BodyVelocity& v,
                            const std::array<Vec3, kNumLegs>& homes) noexcept;

/// One blending step from `from` toward `to` by at most the per-cycle changes.
BodyVelocity blend_toward(const GaitParams& p, const BodyVelocity& from,
                          const BodyVelocity& to) noexcept;

/// The commanded velocity a cycle on, as the walk engine blends it once a cycle: from `from`
/// toward one-step command c's velocity, limited (the learners' step model and the
/// controller's look through the actuation delay).
BodyVelocity blend_toward_command(const GaitParams& p, const BodyVelocity& from, StepCommand c,
                                  const std::array<Vec3, kNumLegs>& homes) noexcept;

/// Paw stroke over one stance for a body velocity: the paw moves with -(v + w x r).
Vec3 stroke_for(const BodyVelocity& v, const Vec3& home, double stance_s) noexcept;

}  // namespace quadfuzz::gait
