#include "quadfuzz/behaviors/attacker.hpp"

#include <algorithm>
#include <cmath>

#include "quadfuzz/core/check.hpp"

namespace quadfuzz::behaviors {
namespace {

using gait::StepCommand;

double seconds(int64_t us) {
  return static_cast<double>(us) * 1e-6;
}

/// The body-frame bearing of the field point (x, y) seen from `pose`, wrapped to (-pi, pi].
double bearing_from(const localisation::PoseEstimate& pose, double x_m, double y_m) {
  return wrap_angle(std::atan2(y_m - pose.y_m, x_m - pose.x_m) - pose.heading_rad);
}

}  // namespace

const char* to_string(State s) noexcept {
  switch (s) {
    case State::kLookForBall:
      return "LookForBall";
    case State::kApproachBall:
      return "ApproachBall";
    case State::kAlignToGoal:
      return "AlignToGoal";
    case State::kKick:
      return "Kick";
    case State::kDribble:
      return "Dribble";
    case State::kBlock:
      return "Block";
  }
  return "?";
}

Attacker::Attacker(const AttackerParams& p, const ApproachBall& approach,
                   const ApproachBall* task_flc) noexcept
    : p_(p),
      map_(p.map),
      loc_(p.localiser, p.map.head, p.map.focal_px),
      head_(p.head),
      look_(p.look),
      approach_(approach),
      task_flc_(task_flc ? std::optional<ApproachBall>(*task_flc) : std::nullopt),
      align_(p.align),
      kick_(p.kick) {}

bool Attacker::in_corner() const noexcept {
  const Landmark& ball = map_.ball();
  if (!(p_.corner_depth_m > 0) || !ball.known) return false;
  double bx = 0, by = 0;
  localisation::to_field(pose(), ball.x_m, ball.y_m, bx, by);
  return bx > p_.localiser.field.length_m / 2 - p_.corner_depth_m &&
         std::fabs(by) > p_.map.goal_width_m / 2;
}

StepCommand Attacker::orbit_way(const localisation::PoseEstimate& pose) const noexcept {
  const Landmark& ball = map_.ball();
  if (!(p_.orbit_off_line_m > 0) || !aims_at_point() || !ball.known) return StepCommand::kStop;
  double bx = 0, by = 0;
  localisation::to_field(pose, ball.x_m, ball.y_m, bx, by);
  if (p_.localiser.field.length_m / 2 - bx > p_.orbit_off_line_m) return StepCommand::kStop;
  // Angles about the ball, counter-clockwise: where the robot stands, where the orbit ends
  // (behind the ball from the aim) and the goal line's side (+x). A side step right, facing
  // the ball, circles counter-clockwise.
  auto ccw = [](double from, double to) {
    return std::fmod(std::fmod(to - from, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
  };
  const double robot = std::atan2(pose.y_m - by, pose.x_m - bx);
  const double end = std::atan2(by - aim_y_m(), bx - aim_x_m());
  return ccw(robot, 0.0) < ccw(robot, end) ? StepCommand::kSideLeft : StepCommand::kSideRight;
}

bool Attacker::shoots_here() const noexcept {
  const Landmark& ball = map_.ball();
  if (!(p_.shoot_within_m > 0) || p_.task != Task::kAttack || aim_point_ || !ball.known)
    return true;
  double bx = 0, by = 0;
  localisation::to_field(pose(), ball.x_m, ball.y_m, bx, by);
  return std::hypot(p_.localiser.field.length_m / 2 - bx, by) <= p_.shoot_within_m;
}

FlcInputs Attacker::inputs(const localisation::PoseEstimate& pose) const noexcept {
  if (p_.task == Task::kBlock) return block_inputs(map_, p_.block);
  if (p_.task == Task::kIntercept)
    return flc_inputs_toward(map_, meeting_point(map_, p_.intercept), p_.unknown_goal_alpha_deg);
  FlcInputs in = flc_inputs(map_, p_.unknown_goal_alpha_deg);
  if (p_.task == Task::kDribble || aims_at_point()) {
    const double target = p_.task == Task::kDribble
                              ? bearing_from(pose, p_.target_x_m, p_.target_y_m)
                              : bearing_from(pose, aim_x_m(), aim_y_m());
    in.alpha_deg = wrap_angle(target - map_.ball().bearing_rad()) * 180 / M_PI;
  }
  return in;
}

localisation::PoseEstimate Attacker::pose() const noexcept {
  localisation::PoseEstimate p = loc_.pose();
  if (!predicting_) return p;
  const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
  const Odometry& o = predicted_;
  p.x_m = static_cast<float>(p.x_m + c * o.dx_m - s * o.dy_m);
  p.y_m = static_cast<float>(p.y_m + s * o.dx_m + c * o.dy_m);
  p.heading_rad = static_cast<float>(wrap_angle(p.heading_rad + o.dtheta_rad));
  return p;
}

double Attacker::aim_deg() const noexcept {
  const Landmark& goal = map_.goal();
  const Landmark& ball = map_.ball();
  const double half = 0.5 * p_.map.goal_width_m - p_.aim_margin_m;
  if (!(p_.aim_margin_m >= 0) || !ball.known || !(half > 0)) return p_.aligned_deg;
  double aim = 0;
  if (aims_at_point()) {
    // A pass, or the attack's aim at a mate: aligned_deg. Shooting by the pose: half the
    // angle the goal's opening, less the margin a side, makes at the ball where the pose
    // puts it (from the side it is narrower than from in front).
    if (p_.task != Task::kAttack || aim_point_) return p_.aligned_deg;
    double bx = 0, by = 0;
    localisation::to_field(pose(), ball.x_m, ball.y_m, bx, by);
    const double gx = p_.localiser.field.length_m / 2;
    const double left = std::atan2(half - by, gx - bx), right = std::atan2(-half - by, gx - bx);
    aim = std::fabs(std::remainder(left - right, 2 * M_PI)) / 2 * 180 / M_PI;
  } else {
    if (!goal.known) return p_.aligned_deg;
    const double to_goal = std::hypot(goal.x_m - ball.x_m, goal.y_m - ball.y_m);
    aim = std::atan2(half, to_goal) * 180 / M_PI;
  }
  return std::clamp(aim, std::fmin(p_.aim_min_deg, p_.aligned_deg), p_.aligned_deg);
}

void Attacker::restart(double x_m, double y_m, double heading_rad, int64_t utime) noexcept {
  loc_.reset_to(x_m, y_m, heading_rad, 0.1, 0.1);
  map_.reset();
  look_.forget_sightings();
  if (state_ != State::kLookForBall) enter(State::kLookForBall, utime);
}

Transition Attacker::recent_transition(int i) const noexcept {
  const int n = num_transitions_ < kTransitionLog ? num_transitions_ : kTransitionLog;
  if (i < 0 || i >= n) return {};
  return ring_[static_cast<size_t>((num_transitions_ - 1 - i) % kTransitionLog)];
}

void Attacker::enter(State s, int64_t utime) noexcept {
  ring_[static_cast<size_t>(num_transitions_ % kTransitionLog)] = {utime, state_, s};
  ++num_transitions_;
  previous_ = state_;
  state_ = s;
  entered_utime_ = utime;
  kick_steps_done_ = 0;
  approach_stands_ = far_stands_ = 0;
  kick_.begin();
  align_.begin();
}

State Attacker::next_state(State s, const FlcInputs& in) const noexcept {
  const Landmark& ball = map_.ball();
  const bool ball_recent = ball.known && ball.age_s <= p_.ball_lost_s;
  const State found = p_.task == Task::kBlock ? State::kBlock : State::kApproachBall;
  if (s == State::kLookForBall) return ball.known && ball.age_s <= p_.ball_found_s ? found : s;
  if (!ball_recent) return State::kLookForBall;
  if (p_.task == Task::kBlock) return State::kBlock;
  if (p_.task == Task::kApproach || p_.task == Task::kIntercept) return State::kApproachBall;
  const double dist = ball.distance_m();
  const bool facing = std::fabs(in.theta_deg) <= p_.facing_ball_deg;
  // Standing at the ball a while (STOP, or no rule fired), perhaps a little off the axis.
  const bool stood = p_.stand_hand_over_steps > 0 && approach_stands_ >= p_.stand_hand_over_steps;
  if (p_.task == Task::kDribble) {
    // Dribble from behind the ball as seen from the target (the approach FLC, whose alpha is
    // the target's, lines it up), or once the approach stands at the ball; back beyond far_m.
    if (!task_flc_) return State::kApproachBall;
    if (s == State::kDribble) return dist > p_.far_m ? State::kApproachBall : s;
    const bool lined_up = facing && std::fabs(in.alpha_deg) <= p_.aligned_deg;
    return dist < p_.near_m && (lined_up || stood) ? State::kDribble : State::kApproachBall;
  }
  const bool aligned = aim_known() && std::fabs(in.alpha_deg) <= aim_deg();
  switch (s) {
    case State::kApproachBall:
      // Near the ball: kick when lined up with the goal, otherwise orbit (also while the
      // goal is unknown: orbiting turns the head's glances toward it).
      if (dist < p_.near_m && facing) return aligned ? State::kKick : State::kAlignToGoal;
      // Stood there off the axis: AlignToGoal turns to the ball first.
      if (dist < p_.near_m && stood) return State::kAlignToGoal;
      return s;
    case State::kAlignToGoal:
      if (dist > p_.far_m) return State::kApproachBall;
      return aligned && facing ? State::kKick : s;
    case State::kKick:
      if (kick_.busy()) return s;  // a paw kick on its way
      // In the corner the aim is the goal's front: a kick not lined up with it ends.
      if (p_.kick_leaves_corner && kick_steps_done_ > 0 && !aligned && aims_at_corner())
        return State::kApproachBall;
      return kick_steps_done_ >= p_.kick_steps || dist > p_.far_m ? State::kApproachBall : s;
    case State::kLookForBall:
    case State::kDribble:  // Task::kDribble's only
    case State::kBlock:    // Task::kBlock's only
      break;
  }
  return s;
}

HeadMode Attacker::head_mode(HeadMode wanted, int64_t utime) noexcept {
  // Glance at the goal near the ball when the map's goal is old (not right after one).
  const Landmark& goal = map_.goal();
  if (glancing_) {
    const double t = seconds(utime - glance_utime_);
    const bool seen = goal.known && goal.age_s < 0.05;
    // An unknown goal is searched for with a sweep, which takes longer than a look.
    const double max_s = glance_for_unknown_ ? p_.glance_search_s : p_.glance_max_s;
    if (t >= max_s || (t >= p_.glance_min_s && seen) || wanted == HeadMode::kScan ||
        wanted == HeadMode::kScanFar || wanted == HeadMode::kScanClose) {
      glancing_ = false;
      glance_end_utime_ = utime;
    }
  } else if (wanted == HeadMode::kTrackBall && p_.task != Task::kBlock && map_.ball().known &&
             map_.ball().distance_m() < p_.glance_within_m &&
             (!goal.known || goal.age_s > p_.glance_goal_age_s) &&
             seconds(utime - glance_end_utime_) > p_.glance_goal_age_s) {
    glancing_ = true;
    glance_for_unknown_ = !goal.known;
    glance_utime_ = utime;
  }
  if (glancing_) {
    landmark_glancing_ = false;
    return HeadMode::kLookAtGoal;
  }
  return landmark_glance(wanted, utime) ? HeadMode::kLookAtLandmark : wanted;
}

bool Attacker::landmark_glance(HeadMode wanted, int64_t utime) noexcept {
  if (!(p_.landmark_glance_after_s > 0) || !loc_.enabled()) return false;
  const int64_t last_seen = p_.landmark_glance_beacons ? last_beacon_utime_ : last_landmark_utime_;
  const double since_seen = seconds(utime - last_seen);
  if (landmark_glancing_) {
    const double t = seconds(utime - landmark_glance_utime_);
    const bool seen = last_seen > landmark_glance_utime_;
    if (t >= p_.landmark_glance_max_s || (t >= p_.glance_min_s && seen) ||
        wanted != HeadMode::kTrackBall) {
      landmark_glancing_ = false;
      landmark_glance_end_utime_ = utime;
    }
    return landmark_glancing_;
  }
  const Landmark& ball = map_.ball();
  // Not while kicking, nor in the search (its look at a glimpsed ball is not a ball tracked).
  if (wanted != HeadMode::kTrackBall || state_ == State::kKick || state_ == State::kLookForBall ||
      p_.task == Task::kBlock || !ball.known || ball.distance_m() < p_.landmark_glance_beyond_m ||
      seconds(utime - landmark_glance_end_utime_) < p_.landmark_glance_after_s)
    return false;
  const localisation::PoseEstimate pose = loc_.pose();
  if (since_seen < p_.landmark_glance_after_s && !(pose.sigma_m > p_.landmark_glance_sigma_m))
    return false;
  // The landmark nearest the head's pan as the pose has it, within the pan's reach.
  const localisation::FieldMap& field = p_.localiser.field;
  const double pan = head_.target().pan_rad;
  double best_bearing = 0, best_cost = 1e9;
  for (int i = 0; i < field.count; ++i) {
    const localisation::Landmark& l = field.landmarks[static_cast<size_t>(i)];
    if (p_.landmark_glance_beacons && l.kind != localisation::LandmarkKind::kBeacon) continue;
    const double b = bearing_from(pose, l.x_m, l.y_m);
    if (std::fabs(b) > p_.head.max_pan_rad) continue;
    const double cost = std::fabs(b - pan);
    if (cost < best_cost) {
      best_cost = cost;
      best_bearing = b;
    }
  }
  if (best_cost > 1e8) return false;  // all behind: the next turn brings one round
  head_.set_landmark({best_bearing, 0.0});
  landmark_glancing_ = true;
  landmark_glance_utime_ = utime;
  ++landmark_glances_;
  return true;
}

AttackerOutput Attacker::step(const AttackerInput& in) noexcept {
  if (!started_) {
    started_ = true;
    entered_utime_ = head_mode_utime_ = last_utime_ = in.utime;
  }
  const double dt = in.utime > last_utime_ ? seconds(in.utime - last_utime_) : 0.0;
  last_utime_ = in.utime;
  map_.propagate(p_.map.odometry == MapOdometry::kStance ? in.odometry : in.commanded, dt);
  loc_.move(in.odometry);
  if (in.vision) {
    if (map_.observe(*in.vision)) {
      loc_.observe(*in.vision);
      if (loc_.counts().frames != landmark_frames_) {
        landmark_frames_ = loc_.counts().frames;
        last_landmark_utime_ = in.utime;
      }
      if (loc_.counts().beacon_frames != beacon_frames_) {
        beacon_frames_ = loc_.counts().beacon_frames;
        last_beacon_utime_ = in.utime;
      }
      // Arrival on this controller's clock (a distributed sender's clock may differ).
      last_vision_utime_ = in.utime;
      have_vision_ = true;
    }
  }
  // The goalie looks for a shot: the moment the ball is in view it tracks it (between
  // decisions: a scan would sweep past a ball that comes at it).
  if (p_.task == Task::kBlock && state_ == State::kLookForBall && map_.ball_in_view())
    wanted_head_ = HeadMode::kTrackBall;
  AttackerOutput out;
  if (in.decide) {
    // The pose and the FLC's inputs once for the decision (the state and the behaviour).
    const localisation::PoseEstimate pose_now = loc_.pose();
    const FlcInputs flc_now = inputs(pose_now);
    // Looking through the delay: the map and the pose moved ahead by the pending commands.
    std::optional<LocalMap> map_now;
    if (p_.predict_pending && in.pending) {
      map_now = map_;
      const double g = p_.pending_gain;
      predicted_ = {in.pending->dx_m * g, in.pending->dy_m * g, in.pending->dtheta_rad * g};
      map_.propagate(predicted_, 0.0);
      predicting_ = true;
    }
    const localisation::PoseEstimate pose = this->pose();
    const FlcInputs flc_in = predicting_ ? inputs(pose) : flc_now;
    const State next = next_state(state_, flc_in);
    if (next != state_) enter(next, in.utime);
    DecisionRecord& r = record_;
    r.utime = in.utime;
    r.flc = flc_in;
    r.flc_used = false;
    r.rule_fired = false;
    r.flc_output = 0;
    r.num_fired = 0;
    r.rule_strength.fill(0);
    r.done = false;
    Decision d;
    switch (state_) {
      case State::kLookForBall:
        d = look_.decide(map_, seconds(in.utime - entered_utime_));
        if (p_.task == Task::kBlock) d.command = StepCommand::kStop;  // the goalie keeps its place
        break;
      case State::kBlock:  // the given FLC is the Block FLC in Task::kBlock
      case State::kApproachBall:
      case State::kDribble: {
        ApproachBall& flc = state_ == State::kDribble ? *task_flc_ : approach_;
        if (predicting_ && !p_.predict_flc) r.flc = flc_now;  // the FLC on the map as it is
        d = flc.decide(r.flc);
        const auto& res = flc.last();
        r.flc_used = true;
        r.rule_fired = res.ok();
        r.flc_output = res.ok() ? res.output : 0.0;
        r.num_fired = res.num_fired;
        for (int i = 0; i < res.num_fired; ++i) {
          const size_t rule = res.fired_rule[static_cast<size_t>(i)];
          QF_DEMAND(rule < r.rule_strength.size());
          r.rule_strength[rule] = res.fired_strength[static_cast<size_t>(i)];
        }
        r.done = p_.task == Task::kApproach && res.ok() && d.command == StepCommand::kStop;
        const bool near = map_.ball().distance_m() < p_.near_m;
        approach_stands_ = d.command == StepCommand::kStop && near ? approach_stands_ + 1 : 0;
        // Standing far from the ball (STOP, or no rule: the learned FLC's theta sets end
        // before the head's pan does, so a ball at the side fires nothing): turn to it.
        const bool far_stand = state_ == State::kApproachBall && !near &&
                               (!res.ok() || d.command == StepCommand::kStop);
        far_stands_ = far_stand ? far_stands_ + 1 : 0;
        if (p_.far_stand_turn_steps > 0 && far_stands_ >= p_.far_stand_turn_steps) {
          if (p_.far_stand_walk_deg > 0 && std::fabs(r.flc.theta_deg) <= p_.far_stand_walk_deg)
            d.command = StepCommand::kMoveForward;  // ahead: walk at it
          else
            d.command = r.flc.theta_deg >= 0 ? StepCommand::kTurnLeft : StepCommand::kTurnRight;
          ++far_stand_turns_;
        }
        if (d.command == StepCommand::kMoveForward && state_ == State::kApproachBall &&
            p_.sprint_beyond_m > 0 && map_.ball().distance_m() > p_.sprint_beyond_m &&
            std::fabs(r.flc.theta_deg) <= p_.sprint_within_deg)
          d.command = StepCommand::kSprint;
        break;
      }
      case State::kAlignToGoal:
        d = align_.decide(map_, flc_in, aim_known(), seconds(in.utime - entered_utime_),
                          orbit_way(pose));
        break;
      case State::kKick:
        // The attack aims at the map's goal, the pass at the team-mate by the pose.
        // The attack's and the pass's second FLC is the Shoot FLC (the paw kick's set-up).
        d = kick_.decide(
            map_, aim_known(),
            aims_at_point() ? bearing_from(pose, aim_x_m(), aim_y_m()) : map_.goal().bearing_rad(),
            task_flc_ && p_.task != Task::kDribble ? &*task_flc_ : nullptr, shoots_here());
        ++kick_steps_done_;
        break;
    }
    if (map_now) {  // back to the map as it is
      map_ = *map_now;
      predicting_ = false;
    }
    if (!std::isfinite(r.flc.theta_deg) || !std::isfinite(r.flc.ball_px) ||
        !std::isfinite(r.flc.alpha_deg)) {
      ++r.nan_inputs;  // cannot happen from validated frames; a safe answer if it does
      d.command = StepCommand::kStop;
    }
    if (!have_vision_ || seconds(in.utime - last_vision_utime_) > p_.vision_timeout_s)
      ++r.stale_vision;
    r.pose = pose_now;
    r.landmarks_used = loc_.counts().used;
    r.landmark_glances = landmark_glances_;
    r.landmarks_rejected = loc_.counts().rejected;
    r.state = state_;
    r.previous = previous_;
    r.transitions = num_transitions_;
    r.state_time_s = seconds(in.utime - entered_utime_);
    r.command = d.command;
    r.head = d.head;
    r.no_rule_fired = static_cast<int32_t>(approach_.no_rule_fired() +
                                           (task_flc_ ? task_flc_->no_rule_fired() : 0));
    r.rejected_frames = static_cast<int32_t>(map_.rejected_frames());
    r.stale_frames = static_cast<int32_t>(map_.stale_frames());
    wanted_head_ = d.head;
    out.decided = true;
    out.command = d.command;
  }
  const HeadMode mode = head_mode(wanted_head_, in.utime);
  if (mode != head_mode_) {
    head_mode_ = mode;
    head_mode_utime_ = in.utime;
  }
  out.head = head_.step(mode, seconds(in.utime - head_mode_utime_), map_, dt);
  return out;
}

}  // namespace quadfuzz::behaviors
