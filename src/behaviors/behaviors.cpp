#include "quadfuzz/behaviors/behaviors.hpp"

#include <cmath>

namespace quadfuzz::behaviors {
namespace {

constexpr double kDeg = 180.0 / M_PI;
using gait::StepCommand;

StepCommand turn_toward(double bearing_rad) {
  return bearing_rad >= 0 ? StepCommand::kTurnLeft : StepCommand::kTurnRight;
}

}  // namespace

double wrap_angle(double a) noexcept {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

FlcInputs flc_inputs(const LocalMap& map, double unknown_goal_alpha_deg) noexcept {
  FlcInputs in;
  in.theta_deg = map.ball().bearing_rad() * kDeg;
  in.ball_px = map.ball_px();
  in.alpha_deg = unknown_goal_alpha_deg;
  if (map.goal().known)
    in.alpha_deg = wrap_angle(map.goal().bearing_rad() - map.ball().bearing_rad()) * kDeg;
  return in;
}

FlcInputs block_inputs(const LocalMap& map, const BlockParams& p) noexcept {
  const Landmark& ball = map.ball();
  const BallMotion m = map.ball_motion();
  double x = ball.x_m, y = ball.y_m;
  if (m.known) {  // the fit's place now: less noisy than the fused one, and not lagging
    x = m.x_m;
    y = m.y_m;
  }
  FlcInputs in;
  in.theta_deg = y;
  in.ball_px = p.never_s;
  if (m.known && m.vx_m_s < -p.min_closing_m_s && x > 0) {
    const double t = x / -m.vx_m_s;
    in.theta_deg = y + m.vy_m_s * t;
    in.ball_px = std::fmin(t, p.never_s);
  }
  in.theta_deg = std::fmax(-p.max_cross_m, std::fmin(p.max_cross_m, in.theta_deg)) * 1e3;
  in.alpha_deg = std::hypot(x, y) * 1e3;
  return in;
}

Landmark meeting_point(const LocalMap& map, const InterceptParams& p) noexcept {
  Landmark out = map.ball();
  if (!out.known || !(p.max_lead_s > 0) || !(p.walk_speed_m_s > 0)) return out;
  const BallMotion m = map.ball_motion();
  const double speed = std::hypot(m.vx_m_s, m.vy_m_s);
  if (!m.known || !(speed > 0) || speed < p.min_speed_m_s ||
      speed < p.min_speed_se * m.velocity_se_m_s)
    return out;
  const double stop_s = p.ball_decel_m_s2 > 0 ? speed / p.ball_decel_m_s2 : 1e9;
  const double step = std::fmax(p.lead_step_s, 0.01);
  const int n = static_cast<int>(std::ceil(std::fmin(p.max_lead_s, 60.0) / step));
  for (int k = 0; k <= n; ++k) {
    const double t = std::fmin(k * step, p.max_lead_s), r = std::fmin(t, stop_s);
    const double s = speed * r - 0.5 * p.ball_decel_m_s2 * r * r;  // rolled so far
    out.x_m = m.x_m + m.vx_m_s / speed * s;
    out.y_m = m.y_m + m.vy_m_s / speed * s;
    if (std::hypot(out.x_m, out.y_m) <= p.walk_speed_m_s * t) break;
  }
  return out;
}

FlcInputs flc_inputs_toward(const LocalMap& map, const Landmark& point,
                            double unknown_goal_alpha_deg) noexcept {
  FlcInputs in;
  in.theta_deg = point.bearing_rad() * kDeg;
  in.ball_px = point.known ? map.ball_px_at(point.x_m, point.y_m) : 0.0;
  in.alpha_deg = unknown_goal_alpha_deg;
  if (map.goal().known)
    in.alpha_deg = wrap_angle(map.goal().bearing_rad() - point.bearing_rad()) * kDeg;
  return in;
}

Decision LookForBall::decide(const LocalMap& map, double t) noexcept {
  if (map.ball().known) {
    last_seen_left_ = map.ball().y_m >= 0;
    last_seen_m_ = map.ball().distance_m();
    seen_ = true;
  }
  Decision d{StepCommand::kStop, HeadMode::kScan};
  if (p_.near_search_within_m > 0 && (!seen_ || last_seen_m_ > p_.near_search_within_m))
    d.head = HeadMode::kScanFar;
  const Landmark& b = map.ball();
  if (b.known && b.age_s < t && b.age_s < p_.glimpse_look_s) d.head = HeadMode::kTrackBall;
  const bool last_seen_close = last_seen_m_ < p_.too_close_m;
  const double back_off_s = p_.back_off_s > 0 ? p_.back_off_s : p_.scan_before_turn_s;
  if (last_seen_close && t < back_off_s) {
    d.command = StepCommand::kBackward;
    if (p_.back_off_close_scan) d.head = HeadMode::kScanClose;
  } else if (t >= p_.scan_before_turn_s)
    d.command = last_seen_left_ ? StepCommand::kTurnLeft : StepCommand::kTurnRight;
  return d;
}

std::optional<ApproachBall> ApproachBall::build(const fuzzy::FlcSpec& spec,
                                                std::vector<std::string>* errors, bool kicks) {
  std::vector<std::string> local;
  std::vector<std::string>& err = errors ? *errors : local;
  const size_t before = err.size();
  if (spec.inputs.size() != 3)
    err.push_back(
        "approach-ball FLC: expected 3 inputs (theta deg, ball size px, alpha deg), got " +
        std::to_string(spec.inputs.size()));
  std::array<StepCommand, Flc::kMaxOutputs> map{};
  map.fill(StepCommand::kStop);
  for (size_t m = 0; m < spec.outputs.size() && m < map.size(); ++m) {
    bool found = false;
    for (int c = 0; c < (kicks ? gait::kNumCommands : gait::kNumStepCommands); ++c) {
      if (spec.outputs[m].name == gait::to_string(static_cast<StepCommand>(c))) {
        map[m] = static_cast<StepCommand>(c);
        found = true;
      }
    }
    if (!found)
      err.push_back("approach-ball FLC: output term '" + spec.outputs[m].name +
                    "': expected the name of a one-step command (MF LF RF LT RT BACKWARD STOP "
                    "SIDE_LEFT SIDE_RIGHT" +
                    (kicks ? std::string(" KICK_LEFT KICK_RIGHT") : std::string()) + ")");
  }
  auto flc = Flc::build(spec, &err);
  if (!flc || err.size() != before) return std::nullopt;
  return ApproachBall(*flc, map);
}

Decision ApproachBall::decide(const LocalMap& map) noexcept {
  return decide(flc_inputs(map));
}

Decision ApproachBall::decide(const FlcInputs& inputs) noexcept {
  inputs_ = inputs;
  flc_.infer_double({inputs_.theta_deg, inputs_.ball_px, inputs_.alpha_deg}, last_);
  Decision d{StepCommand::kStop, HeadMode::kTrackBall};
  if (last_.ok()) {
    int m = last_.command;
    if (chooser_) {
      const int chosen = chooser_->choose(inputs_, last_, flc_);
      if (chosen >= 0 && chosen < flc_.num_outputs()) m = chosen;
    }
    d.command = command_of_[static_cast<size_t>(m)];
  } else if (last_.status == fuzzy::InferenceStatus::kNoRuleFired)
    ++no_rule_fired_;  // a defined state: stand still
  else
    ++faults_;
  return d;
}

Decision AlignToGoal::decide(const LocalMap& map, const FlcInputs& in, bool aim_known, double t_s,
                             StepCommand way) noexcept {
  // The way round: the goal left of the ball, step right (counter-clockwise about the ball, seen
  // from above), and the other way round; while the goal is unknown, that way to look for it; the
  // caller's way where it gives one; once reversed, that way.
  auto way_round = [&] {
    if (forced_ != StepCommand::kStop) return forced_;
    if (way == StepCommand::kSideLeft || way == StepCommand::kSideRight) return way;
    return !aim_known || in.alpha_deg > 0 ? StepCommand::kSideRight : StepCommand::kSideLeft;
  };
  if (p_.reverse_after_s > 0) {
    // Blocked: alpha no further from where it was reverse_after_s ago than the progress.
    if (!aim_known) {
      tracking_ = false;  // alpha says nothing without an aim
    } else if (!tracking_ || std::fabs(std::remainder(in.alpha_deg - anchor_alpha_deg_, 360.0)) >=
                                 p_.reverse_progress_deg) {
      tracking_ = true;
      anchor_alpha_deg_ = in.alpha_deg;
      anchor_t_s_ = t_s;
    } else if (t_s - anchor_t_s_ >= p_.reverse_after_s) {
      forced_ = gait::mirror(way_round());
      anchor_t_s_ = t_s;
      ++reversals_;
    }
  }
  Decision d{StepCommand::kStop, HeadMode::kTrackBall};
  if (std::fabs(in.theta_deg) > p_.face_ball_deg)
    d.command = turn_toward(map.ball().bearing_rad());
  else if (map.ball().distance_m() > p_.close_in_m)
    d.command = StepCommand::kMoveForward;
  else if (map.ball().distance_m() < p_.back_off_m)
    d.command = StepCommand::kBackward;
  else
    d.command = way_round();
  return d;
}

Decision Kick::decide(const LocalMap& map) noexcept {
  return decide(map, map.goal().known, map.goal().bearing_rad());
}

FlcInputs shoot_inputs(const LocalMap& map, double aim_bearing_rad, bool& mirrored) noexcept {
  const Landmark& ball = map.ball();
  mirrored = !(ball.y_m > 0);  // as the crisp set-up: a ball on the axis counts as right
  FlcInputs in;
  in.theta_deg = ball.x_m * 1e3;
  in.ball_px = std::fabs(ball.y_m) * 1e3;
  in.alpha_deg = (mirrored ? -aim_bearing_rad : aim_bearing_rad) * kDeg;
  return in;
}

Decision Kick::decide(const LocalMap& map, bool aim_known, double aim_bearing_rad,
                      ApproachBall* shoot, bool may_shoot) noexcept {
  if (wait_ > 0) {
    --wait_;
    return {StepCommand::kStop, HeadMode::kTrackBall};
  }
  const Landmark& ball = map.ball();
  const bool can_set_up = p_.paw && may_shoot && setup_ < p_.paw_setup_steps && ball.known &&
                          aim_known && ball.distance_m() < p_.paw_setup_m;
  // Aimed: the crisp aim, or the Shoot FLC's answer (mirrored back for a ball on the right;
  // LF or RF: not aimed, no shot).
  std::optional<StepCommand> fuzzy;
  bool shot = can_set_up && std::fabs(aim_bearing_rad) * kDeg <= p_.paw_aim_deg;
  if (can_set_up && shoot) {
    bool mirrored = false;
    const Decision d = shoot->decide(shoot_inputs(map, aim_bearing_rad, mirrored));
    if (shoot->last().ok()) {
      fuzzy = mirrored ? gait::mirror(d.command) : d.command;
      shot = *fuzzy != StepCommand::kLeftForward && *fuzzy != StepCommand::kRightForward;
    } else {
      shot = false;  // no rule fired (the FLC's sets leave a gap): the walk kick
    }
  }
  if (shot) {
    ++setup_;
    if (stood_ < p_.paw_stand_steps) {
      ++stood_;
      return {StepCommand::kStop, HeadMode::kTrackBall};
    }
    stood_ = 0;
    const double y = std::fabs(ball.y_m);
    const bool left = ball.y_m > 0;
    StepCommand c;
    if (fuzzy)
      c = *fuzzy;
    else if (ball.x_m > p_.paw_x_max_m)
      c = StepCommand::kMoveForward;
    else if (ball.x_m < p_.paw_x_min_m)
      c = StepCommand::kBackward;
    else if (y < p_.paw_y_min_m)  // too central: step away from the ball's side
      c = left ? StepCommand::kSideRight : StepCommand::kSideLeft;
    else if (y > p_.paw_y_max_m)
      c = left ? StepCommand::kSideLeft : StepCommand::kSideRight;
    else
      c = left ? StepCommand::kKickLeft : StepCommand::kKickRight;
    if (gait::is_kick(c)) {
      wait_ = p_.paw_wait_steps;
      setup_ = p_.paw_setup_steps;  // done: no more setting up in this state
      ++paw_kicks_;
    }
    return {c, HeadMode::kTrackBall};
  }
  const double theta = ball.bearing_rad() * kDeg;
  Decision d{StepCommand::kMoveForward, HeadMode::kTrackBall};
  if (theta > p_.steer_deg) d.command = StepCommand::kLeftForward;
  if (theta < -p_.steer_deg) d.command = StepCommand::kRightForward;
  return d;
}

}  // namespace quadfuzz::behaviors
