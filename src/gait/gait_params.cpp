#include "quadfuzz/gait/gait_params.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace quadfuzz::gait {

std::vector<std::string> GaitParams::validate() const {
  std::vector<std::string> e;
  auto positive = [&](double v, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0))
      e.push_back(std::string("gait.") + name + ": expected a finite value > 0 " + unit);
  };
  auto non_negative = [&](double v, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v >= 0))
      e.push_back(std::string("gait.") + name + ": expected a finite value >= 0 " + unit);
  };
  positive(tick_s, "tick_s", "s");
  if (cycle_ticks < 4) e.push_back("gait.cycle_ticks: expected >= 4 ticks");
  if (!(duty > 0 && duty < 1)) e.push_back("gait.duty: expected 0 < duty < 1");
  // A stance of whole ticks: the paw lifts off on the tick its stance ends.
  if (cycle_ticks >= 4 && duty > 0 && duty < 1 &&
      std::fabs(duty * cycle_ticks - std::round(duty * cycle_ticks)) > 1e-9)
    e.push_back("gait.duty: duty x cycle_ticks must be a whole number of ticks (the stance)");
  // A walk moves one leg at a time: with a quarter-cycle offset between legs it needs at
  // least three on the ground, i.e. a duty of at least 0.75.
  if (pattern == GaitPattern::kWalk && !(duty >= 0.75))
    e.push_back("gait.duty: the walk pattern needs duty >= 0.75 (three legs on the ground)");
  positive(stance_height_m, "stance_height_m", "m");
  if (!(std::isfinite(body_tilt_rad) && std::fabs(body_tilt_rad) < 0.5))
    e.push_back("gait.body_tilt_rad: expected a finite value within +-0.5 rad");
  if (!std::isfinite(home_dx_front_m))
    e.push_back("gait.home_dx_front_m: expected a finite value (m)");
  if (!std::isfinite(home_dx_hind_m))
    e.push_back("gait.home_dx_hind_m: expected a finite value (m)");
  if (!std::isfinite(home_dy_m)) e.push_back("gait.home_dy_m: expected a finite value (m)");
  non_negative(step_height_m, "step_height_m", "m");
  non_negative(forward_m_s, "forward_m_s", "m/s");
  non_negative(backward_m_s, "backward_m_s", "m/s");
  non_negative(sideways_m_s, "sideways_m_s", "m/s");
  non_negative(turn_rad_s, "turn_rad_s", "rad/s");
  non_negative(arc_forward_m_s, "arc_forward_m_s", "m/s");
  non_negative(arc_turn_rad_s, "arc_turn_rad_s", "rad/s");
  if (!(std::isfinite(forward_trim_rad_s) && std::fabs(forward_trim_rad_s) <= 0.5))
    e.push_back("gait.forward_trim_rad_s: expected a finite value within +-0.5 rad/s");
  positive(max_vx_m_s, "max_vx_m_s", "m/s");
  positive(max_vy_m_s, "max_vy_m_s", "m/s");
  positive(max_yaw_rad_s, "max_yaw_rad_s", "rad/s");
  positive(max_stroke_m, "max_stroke_m", "m");
  positive(max_dv_m_s, "max_dv_m_s", "m/s");
  positive(max_dyaw_rad_s, "max_dyaw_rad_s", "rad/s");
  for (const auto& [ticks, name] :
       {std::pair{kick.shift_ticks, "shift_ticks"}, std::pair{kick.lift_ticks, "lift_ticks"},
        std::pair{kick.strike_ticks, "strike_ticks"}, std::pair{kick.hold_ticks, "hold_ticks"},
        std::pair{kick.lower_ticks, "lower_ticks"}, std::pair{kick.unshift_ticks, "unshift_ticks"}})
    if (ticks < 1 || ticks > 250)
      e.push_back(std::string("gait.kick.") + name + ": expected 1..250 ticks");
  for (const auto& [v, name] :
       {std::pair{kick.shift_x_m, "shift_x_m"}, std::pair{kick.shift_y_m, "shift_y_m"},
        std::pair{kick.windup_x_m, "windup_x_m"}, std::pair{kick.strike_x_m, "strike_x_m"}})
    if (!std::isfinite(v))
      e.push_back(std::string("gait.kick.") + name + ": expected a finite value (m)");
  non_negative(kick.lift_z_m, "kick.lift_z_m", "m");
  non_negative(kick.strike_z_m, "kick.strike_z_m", "m");
  positive(kick.paw_y_m, "kick.paw_y_m", "m");
  return e;
}

BodyVelocity command_velocity(const GaitParams& p, StepCommand c) noexcept {
  switch (c) {
    case StepCommand::kMoveForward:
      return {p.forward_m_s, 0, p.forward_trim_rad_s};
    case StepCommand::kSprint:
      return {p.sprint_m_s > 0 ? p.sprint_m_s : p.forward_m_s, 0, p.forward_trim_rad_s};
    case StepCommand::kLeftForward:
      return {p.arc_forward_m_s, 0, p.arc_turn_rad_s};
    case StepCommand::kRightForward:
      return {p.arc_forward_m_s, 0, -p.arc_turn_rad_s};
    case StepCommand::kTurnLeft:
      return {0, 0, p.turn_rad_s};
    case StepCommand::kTurnRight:
      return {0, 0, -p.turn_rad_s};
    case StepCommand::kBackward:
      return {-p.backward_m_s, 0, 0};
    case StepCommand::kSideLeft:
      return {0, p.sideways_m_s, 0};
    case StepCommand::kSideRight:
      return {0, -p.sideways_m_s, 0};
    case StepCommand::kStop:
    case StepCommand::kKickLeft:  // a kick is no walk: the engine runs it (KickParams)
    case StepCommand::kKickRight:
      break;
  }
  return {};
}

Vec3 stroke_for(const BodyVelocity& v, const Vec3& home, double stance_s) noexcept {
  // Velocity of a ground point relative to the body: -(v + w x r), r the paw's position.
  const Vec3 paw_v(-(v.vx_m_s - v.yaw_rad_s * home.y()), -(v.vy_m_s + v.yaw_rad_s * home.x()), 0.0);
  return paw_v * stance_s;
}

BodyVelocity limit_velocity(const GaitParams& p, const BodyVelocity& in,
                            const std::array<Vec3, kNumLegs>& homes) noexcept {
  auto finite_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  BodyVelocity v{std::clamp(finite_or_zero(in.vx_m_s), -p.max_vx_m_s, p.max_vx_m_s),
                 std::clamp(finite_or_zero(in.vy_m_s), -p.max_vy_m_s, p.max_vy_m_s),
                 std::clamp(finite_or_zero(in.yaw_rad_s), -p.max_yaw_rad_s, p.max_yaw_rad_s)};
  double longest = 0;
  for (const Vec3& h : homes)
    longest = std::max(longest, stroke_for(v, h, p.stance_s()).norm());
  if (longest > p.max_stroke_m) {
    const double k = p.max_stroke_m / longest;
    v = {v.vx_m_s * k, v.vy_m_s * k, v.yaw_rad_s * k};
  }
  return v;
}

BodyVelocity blend_toward(const GaitParams& p, const BodyVelocity& from,
                          const BodyVelocity& to) noexcept {
  // Along the straight line from -> to, as far as the per-cycle limits allow: every
  // intermediate velocity is a mix of the two, so no paw moves faster than it does at one
  // of the ends (stepping each component on its own would pass through combinations such
  // as full speed and half the turn, faster at the outer paws than any command).
  const double dx = to.vx_m_s - from.vx_m_s, dy = to.vy_m_s - from.vy_m_s,
               dw = to.yaw_rad_s - from.yaw_rad_s;
  double f = 1.0;
  if (std::fabs(dx) > p.max_dv_m_s) f = std::min(f, p.max_dv_m_s / std::fabs(dx));
  if (std::fabs(dy) > p.max_dv_m_s) f = std::min(f, p.max_dv_m_s / std::fabs(dy));
  if (std::fabs(dw) > p.max_dyaw_rad_s) f = std::min(f, p.max_dyaw_rad_s / std::fabs(dw));
  if (f >= 1.0) return to;
  return {from.vx_m_s + f * dx, from.vy_m_s + f * dy, from.yaw_rad_s + f * dw};
}

BodyVelocity blend_toward_command(const GaitParams& p, const BodyVelocity& from, StepCommand c,
                                  const std::array<Vec3, kNumLegs>& homes) noexcept {
  return blend_toward(p, from, limit_velocity(p, command_velocity(p, c), homes));
}

}  // namespace quadfuzz::gait
