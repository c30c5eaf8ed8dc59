#include "quadfuzz/behaviors/team.hpp"

#include <algorithm>
#include <cmath>

#include "quadfuzz/localisation/field_map.hpp"

namespace quadfuzz::behaviors {

const char* to_string(Role r) noexcept {
  switch (r) {
    case Role::kGoalie:
      return "goalie";
    case Role::kAttacker:
      return "attacker";
    case Role::kSupporter:
      return "supporter";
    case Role::kDefender:
      return "defender";
  }
  return "?";
}

namespace {

bool finite_message(const TeamMessage& m) noexcept {
  return std::isfinite(m.pose.x_m) && std::isfinite(m.pose.y_m) &&
         std::isfinite(m.pose.heading_rad) && std::isfinite(m.ball_x_m) &&
         std::isfinite(m.ball_y_m) && std::isfinite(m.ball_age_s) && m.ball_age_s >= 0 &&
         std::isfinite(m.cost_to_ball_s) && m.cost_to_ball_s >= 0 &&
         static_cast<int>(m.role) >= 0 && static_cast<int>(m.role) < kNumRoles;
}

}  // namespace

Rejection TeamModel::hear(const TeamMessage& m, int64_t utime) noexcept {
  Rejection why = Rejection::kNone;
  if (m.team != p_.team)
    why = Rejection::kOtherTeam;
  else if (m.robot < 1 || m.robot > std::min(p_.team_size, kMaxTeam))
    why = Rejection::kUnknownRobot;
  else if (m.robot == p_.number)
    why = Rejection::kOwnNumber;
  else if (!finite_message(m))
    why = Rejection::kBad;
  if (why == Rejection::kNone) {
    Slot& s = slots_[static_cast<size_t>(m.robot)];
    // Older than the one kept (a late or repeated message): the kept one stays. A sequence
    // far behind is a restarted robot: taken.
    if (s.valid && m.seq <= s.m.seq && s.m.seq - m.seq < 50) why = Rejection::kStale;
  }
  if (why != Rejection::kNone) {
    ++rejected_;
    return why;
  }
  Slot& s = slots_[static_cast<size_t>(m.robot)];
  s.valid = true;
  s.heard_utime = utime;
  s.m = m;
  ++heard_;
  return Rejection::kNone;
}

const TeamMessage* TeamModel::mate(int number, int64_t utime) const noexcept {
  if (number < 1 || number > kMaxTeam) return nullptr;
  const Slot& s = slots_[static_cast<size_t>(number)];
  if (!s.valid || static_cast<double>(utime - s.heard_utime) > p_.mate_timeout_s * 1e6)
    return nullptr;
  return &s.m;
}

int TeamModel::fresh_mates(int64_t utime) const noexcept {
  int n = 0;
  for (int i = 1; i <= kMaxTeam; ++i)
    n += mate(i, utime) != nullptr;
  return n;
}

std::array<Role, TeamModel::kMaxTeam + 1> assign_roles(const RoleInputs& in,
                                                       const TeamParams& p) noexcept {
  std::array<Role, TeamModel::kMaxTeam + 1> roles{};
  roles.fill(Role::kSupporter);
  const int n = std::min(p.team_size, TeamModel::kMaxTeam);
  roles[1] = Role::kGoalie;
  int attacker = 0;
  double best = HUGE_VAL;
  for (int i = 2; i <= n; ++i) {
    if (in.cost_s[static_cast<size_t>(i)] < 0) continue;
    const double c =
        in.cost_s[static_cast<size_t>(i)] - (i == in.current_attacker ? p.attacker_bonus_s : 0.0);
    if (c < best) {
      best = c;
      attacker = i;
    }
  }
  if (attacker == 0) return roles;
  roles[static_cast<size_t>(attacker)] = Role::kAttacker;
  int defender = 0;
  double back = HUGE_VAL;
  for (int i = 2; i <= n; ++i) {
    if (i == attacker || in.cost_s[static_cast<size_t>(i)] < 0) continue;
    if (in.x_m[static_cast<size_t>(i)] < back) {
      back = in.x_m[static_cast<size_t>(i)];
      defender = i;
    }
  }
  if (defender != 0) roles[static_cast<size_t>(defender)] = Role::kDefender;
  return roles;
}

bool TeamPlayer::own_ball(const Attacker& a, const Pose& pose, double& x_m, double& y_m) noexcept {
  const Landmark& b = a.map().ball();
  if (!b.known) return false;
  localisation::to_field(pose, b.x_m, b.y_m, x_m, y_m);
  return true;
}

bool TeamPlayer::team_ball(const Attacker& a, const Pose& pose, int64_t utime, double& x_m,
                           double& y_m) const noexcept {
  constexpr double kOwnFreshS = 1.5;
  const Landmark& own = a.map().ball();
  if (own.known && own.age_s < kOwnFreshS) return own_ball(a, pose, x_m, y_m);
  double best_age = own.known ? own.age_s : HUGE_VAL;
  bool found = false;
  for (int i = 1; i <= TeamModel::kMaxTeam; ++i) {
    const TeamMessage* m = model_.mate(i, utime);
    if (!m || !m->ball_known) continue;
    // Aged on this robot's clock from when it was heard: a sender's utime is its own clock's
    // (robots' clocks are not synchronised; the time in the air, 50-80 ms, is not counted).
    const double age = m->ball_age_s + static_cast<double>(utime - model_.heard_utime(i)) * 1e-6;
    if (age < best_age) {
      best_age = age;
      x_m = m->ball_x_m;
      y_m = m->ball_y_m;
      found = true;
    }
  }
  if (found) return true;
  return own.known && own_ball(a, pose, x_m, y_m);
}

double TeamPlayer::cost_to_ball(const Attacker& a, const Pose& pose) const noexcept {
  double bx = 0, by = 0;
  if (!own_ball(a, pose, bx, by)) return 1e3;  // not seen: about to search
  const Landmark& b = a.map().ball();
  double cost = b.distance_m() / p_.walk_speed_m_s +
                std::fabs(b.bearing_rad()) / p_.turn_speed_rad_s + p_.ball_age_penalty * b.age_s;
  if (pose.x_m > bx) cost += p_.behind_ball_penalty_s;  // it would have to go round the ball
  return cost;
}

Role TeamPlayer::default_role() const noexcept {
  switch (p_.number) {
    case 1:
      return Role::kGoalie;
    case 2:
      return Role::kAttacker;
    case 3:
      return Role::kDefender;
    default:
      return Role::kSupporter;
  }
}

Role TeamPlayer::choose_role(const Attacker& a, const Pose& pose, int64_t utime) noexcept {
  if (!p_.coordinated) return Role::kAttacker;
  if (p_.number == 1) return Role::kGoalie;
  if (model_.fresh_mates(utime) == 0) {
    // Alone: the number's role, but a ball near enough is chased.
    const Landmark& b = a.map().ball();
    if (b.known && b.distance_m() < p_.alone_chase_m) return Role::kAttacker;
    return default_role();
  }
  RoleInputs in;
  in.cost_s.fill(-1);
  in.cost_s[static_cast<size_t>(p_.number)] = cost_to_ball(a, pose);
  in.x_m[static_cast<size_t>(p_.number)] = pose.x_m;
  int current = role_ == Role::kAttacker && started_ ? p_.number : 0;
  for (int i = 1; i <= TeamModel::kMaxTeam; ++i) {
    const TeamMessage* m = model_.mate(i, utime);
    if (!m) continue;
    in.cost_s[static_cast<size_t>(i)] = m->cost_to_ball_s;
    in.x_m[static_cast<size_t>(i)] = m->pose.x_m;
    // The current attacker: the smallest number that says it attacks (both robots of a
    // double claim agree which one keeps the bonus).
    if (m->role == Role::kAttacker && (current == 0 || i < current)) current = i;
  }
  in.current_attacker = current;
  return assign_roles(in, p_)[static_cast<size_t>(p_.number)];
}

void role_place(Role r, const TeamParams& p, bool ball, double bx, double by, double& x_m,
                double& y_m) noexcept {
  const double goal_x = -p.field_length_m / 2;
  switch (r) {
    case Role::kGoalie:
      x_m = goal_x + p.goalie_x_m;
      y_m = ball ? std::clamp(0.3 * by, -0.3, 0.3) : 0.0;
      break;
    case Role::kDefender:
      if (ball && p.defender_mark_m > 0) {  // on the line from the ball to the own goal
        const double dx = goal_x - bx, dy = -by, d = std::hypot(dx, dy);
        const double k = d > p.defender_mark_m ? p.defender_mark_m / d : 1.0;
        x_m = bx + k * dx;
        y_m = by + k * dy;
      } else {
        x_m = ball ? goal_x + p.defender_share * (bx - goal_x) : -1.5;
        y_m = ball ? p.defender_share * by : 0.0;
      }
      x_m = std::min(std::max(x_m, goal_x + 0.6), p.defender_max_x_m);
      break;
    case Role::kSupporter:
    case Role::kAttacker:
      x_m = ball ? bx + p.supporter_x_m : -0.5;
      y_m = ball ? by + (by > 0 ? -p.supporter_side_m : p.supporter_side_m) : 0.0;
      break;
  }
  // Never into a goal (the robot gets stuck between its walls) nor against a line.
  if (r != Role::kGoalie) x_m = std::max(x_m, goal_x + p.place_clear_m);
  x_m = std::clamp(x_m, goal_x + 0.2, p.field_length_m / 2 - p.place_clear_m);
  y_m = std::clamp(y_m, -p.field_width_m / 2 + 0.3, p.field_width_m / 2 - 0.3);
}

double path_bearing(const Landmark& b, double bearing_rad, double d_m,
                    const TeamParams& p) noexcept {
  if (p.avoid_ball_m <= 0 || !b.known || b.age_s > 1.0) return bearing_rad;
  // The path's direction u and its left normal n, robot frame; the ball along and across it.
  const double ux = std::cos(bearing_rad), uy = std::sin(bearing_rad);
  const double along = ux * b.x_m + uy * b.y_m, across = ux * b.y_m - uy * b.x_m;
  if (along <= 0 || along >= d_m || along > p.avoid_within_m || std::fabs(across) >= p.avoid_ball_m)
    return bearing_rad;
  // Pass on the side away from the ball: a point avoid_ball_m beside it.
  const double side = across > 0 ? -1.0 : 1.0;
  const double wx = b.x_m - side * uy * p.avoid_ball_m, wy = b.y_m + side * ux * p.avoid_ball_m;
  return std::atan2(wy, wx);
}

gait::StepCommand TeamPlayer::wait_facing(double bearing_rad) noexcept {
  constexpr double kDeg = M_PI / 180;
  intention_ = Intention::kWait;
  if (bearing_rad > p_.face_ball_deg * kDeg) return gait::StepCommand::kTurnLeft;
  if (bearing_rad < -p_.face_ball_deg * kDeg) return gait::StepCommand::kTurnRight;
  return gait::StepCommand::kStop;
}

gait::StepCommand TeamPlayer::go_to(const Attacker& a, const Pose& pose, double x_m, double y_m,
                                    int64_t utime) noexcept {
  using C = gait::StepCommand;
  constexpr double kDeg = M_PI / 180;
  const double dx = x_m - pose.x_m, dy = y_m - pose.y_m;
  const double d = std::hypot(dx, dy);
  at_place_ = d < (at_place_ ? p_.place_leave_m : p_.place_reached_m);
  if (at_place_ || intention_ != Intention::kPosition) {  // a new walk to a place
    best_place_m_ = HUGE_VAL;
    progress_utime_ = utime;
  }
  if (at_place_) {
    backing_ = 0;
    // Face the ball (or, not knowing it, the goal the team attacks).
    const Landmark& b = a.map().ball();
    return wait_facing(b.known ? b.bearing_rad() : wrap_angle(-pose.heading_rad));
  }
  intention_ = Intention::kPosition;
  // Stuck (no nearer to the place for unstick_after_s: against a robot, a post, a wall):
  // back off for unstick_steps decisions, then head for the place again.
  if (backing_ > 0) {
    --backing_;
    return C::kBackward;
  }
  if (d < best_place_m_ - 0.1 || utime < progress_utime_) {
    best_place_m_ = d;
    progress_utime_ = utime;
  } else if (static_cast<double>(utime - progress_utime_) > p_.unstick_after_s * 1e6) {
    backing_ = p_.unstick_steps - 1;
    best_place_m_ = HUGE_VAL;
    progress_utime_ = utime;
    ++unsticks_;
    return C::kBackward;
  }
  const double bearing =
      path_bearing(a.map().ball(), wrap_angle(std::atan2(dy, dx) - pose.heading_rad), d, p_);
  if (std::fabs(bearing) > p_.turn_to_place_deg * kDeg)
    return bearing > 0 ? C::kTurnLeft : C::kTurnRight;
  if (std::fabs(bearing) > p_.arc_to_place_deg * kDeg)
    return bearing > 0 ? C::kLeftForward : C::kRightForward;
  return p_.sprint_to_place_m > 0 && d > p_.sprint_to_place_m ? C::kSprint : C::kMoveForward;
}

bool lane_blocked(const LocalMap& map, int8_t team, double x_m, double y_m,
                  double lane_m) noexcept {
  const Landmark& b = map.ball();
  for (const Obstacle& o : map.obstacles())
    if (o.known && o.team != team &&
        localisation::distance_to_segment(o.x_m, o.y_m, b.x_m, b.y_m, x_m, y_m) < lane_m)
      return true;
  return false;
}

void TeamPlayer::choose_pass(const Attacker& a, const Pose& pose, int64_t utime) noexcept {
  const int kept = pass_to_;
  if (a.state() == State::kKick && p_.pass) {
    // A kick on its way keeps its aim: at the goal, or at the mate (where it was last heard).
    if (const TeamMessage* m = kept ? model_.mate(kept, utime) : nullptr) {
      pass_x_m_ = m->pose.x_m;
      pass_y_m_ = m->pose.y_m;
    }
    return;
  }
  pass_to_ = 0;
  const Landmark& b = a.map().ball();
  double bx = 0, by = 0;
  if (!p_.pass || !p_.coordinated || !b.known || b.age_s > 1.0 || b.distance_m() > p_.pass_near_m ||
      !(pose.sigma_m <= p_.pass_sigma_m) || !own_ball(a, pose, bx, by))
    return;
  const double goal_x = p_.field_length_m / 2;
  const double ball_to_goal = std::hypot(goal_x - bx, by);
  if (ball_to_goal < p_.shoot_within_m) return;  // near enough to shoot
  double best = HUGE_VAL;
  for (int i = 2; i <= TeamModel::kMaxTeam; ++i) {
    const TeamMessage* m = model_.mate(i, utime);
    if (!m || !(m->pose.sigma_m <= p_.pass_sigma_m)) continue;
    const double slack = i == kept ? p_.pass_keep_m : 0.0;  // the mate chosen before
    const double d = std::hypot(m->pose.x_m - bx, m->pose.y_m - by);
    const double to_goal = std::hypot(goal_x - m->pose.x_m, m->pose.y_m);
    if (d < p_.pass_min_m - slack || d > p_.pass_max_m + slack ||
        m->pose.x_m < bx + p_.pass_ahead_m - slack ||
        to_goal > ball_to_goal - p_.pass_ahead_m + slack)
      continue;
    if (p_.pass_lane_m > 0) {  // the mate in the body frame: an opponent in the way?
      const double dx = m->pose.x_m - pose.x_m, dy = m->pose.y_m - pose.y_m;
      const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
      if (lane_blocked(a.map(), p_.team, c * dx + s * dy, -s * dx + c * dy, p_.pass_lane_m))
        continue;
    }
    if (to_goal < best) {
      best = to_goal;
      pass_to_ = i;
      pass_x_m_ = m->pose.x_m;
      pass_y_m_ = m->pose.y_m;
    }
  }
}

gait::StepCommand TeamPlayer::decide(const Attacker& a, gait::StepCommand attacker_command,
                                     int64_t utime) noexcept {
  const Pose pose = a.localiser().pose();  // one estimate for the whole decision
  const Role r = choose_role(a, pose, utime);
  if (started_ && r != role_) ++role_switches_;
  role_ = r;
  started_ = true;
  const State last = last_state_;
  last_state_ = a.state();
  // The attacker's decision just taken aimed at the mate chosen at the last one (the
  // controller hands it over: Attacker::aim_at); shoot_by_pose also aims at a point, the goal.
  const bool passing = pass_to_ != 0;
  if (r == Role::kAttacker)
    choose_pass(a, pose, utime);
  else
    pass_to_ = 0;
  auto attacking = [&] {
    switch (a.state()) {
      case State::kLookForBall:
        intention_ = Intention::kSearch;
        break;
      case State::kAlignToGoal:
      case State::kKick:
        intention_ = passing ? Intention::kPass : Intention::kKick;
        if (a.state() == State::kKick && last != State::kKick && passing) ++passes_;
        break;
      default:
        intention_ = Intention::kGoToBall;
    }
    at_place_ = false;
    return attacker_command;
  };
  if (r == Role::kAttacker) return attacking();
  const double clear_m = r == Role::kDefender    ? p_.defender_clear_m
                         : r == Role::kSupporter ? p_.supporter_clear_m
                                                 : 0.0;
  if (clear_m > 0) {
    // A ball near the defender (or supporter), on the far side of it from its own goal: it
    // plays it.
    double bx = 0, by = 0;
    if (own_ball(a, pose, bx, by) && a.map().ball().distance_m() < clear_m && bx > pose.x_m)
      return attacking();
  }
  if (r == Role::kGoalie && block_ && at_place_ && a.map().ball().known) {
    // A shot coming at the goalie standing on its place (walking, the commanded-walk
    // odometry makes a still ball seem to roll): the Block FLC steps into its path.
    const FlcInputs in = block_inputs(a.map(), a.params().block);
    if (in.ball_px < a.params().block.never_s) {
      const Decision d = block_->decide(in);
      if (block_->last().ok()) {
        ++blocks_;
        intention_ = Intention::kGoToBall;  // meeting it
        return d.command;
      }
    }
  }
  if (r == Role::kSupporter && p_.pass && p_.pass_receive_wait) {
    for (int i = 1; i <= TeamModel::kMaxTeam; ++i) {
      const TeamMessage* m = model_.mate(i, utime);
      if (!m || m->intention != Intention::kPass) continue;
      // A pass coming: wait for it facing the ball (or, not seeing it, the passer).
      const Landmark& b = a.map().ball();
      at_place_ = false;
      return wait_facing(
          b.known ? b.bearing_rad()
                  : wrap_angle(std::atan2(m->pose.y_m - pose.y_m, m->pose.x_m - pose.x_m) -
                               pose.heading_rad));
    }
  }
  double ball_x = 0, ball_y = 0, x = 0, y = 0;
  const bool ball = team_ball(a, pose, utime, ball_x, ball_y);
  role_place(r, p_, ball, ball_x, ball_y, x, y);
  if (ball) {
    last_ball_ = true;
    last_ball_x_m_ = ball_x;
    last_ball_y_m_ = ball_y;
    last_ball_utime_ = utime;
  }
  if (r == Role::kGoalie && ball) {
    // A ball in the goalie's area and near it: the goalie clears it as an attacker would.
    double bx = 0, by = 0;
    const Landmark& b = a.map().ball();
    if (own_ball(a, pose, bx, by) && b.distance_m() < p_.goalie_clear_m &&
        bx < -p_.field_length_m / 2 + p_.goalie_area_x_m && std::fabs(by) < p_.goalie_area_y_m)
      return attacking();
  }
  const gait::StepCommand to_place = go_to(a, pose, x, y, utime);  // also decides at_place_
  // The goalie on its place does not see a ball that lies near it (its mates' ball, or the
  // last it knew, within goalie_search_s): it turns toward it while it lies off its heading,
  // and steps back from one ahead (under its chin, below the head's reach), never over its
  // goal line.
  const double to_ball_x = last_ball_x_m_ - pose.x_m, to_ball_y = last_ball_y_m_ - pose.y_m;
  const bool search = r == Role::kGoalie && at_place_ && p_.goalie_search_m > 0 &&
                      !a.map().ball().known && last_ball_ &&
                      static_cast<double>(utime - last_ball_utime_) < p_.goalie_search_s * 1e6 &&
                      std::hypot(to_ball_x, to_ball_y) < p_.goalie_search_m;
  if (!search) {
    searching_ = false;
    return to_place;
  }
  if (!searching_) ++searches_;
  searching_ = true;
  intention_ = Intention::kSearch;
  constexpr double kDeg = M_PI / 180;
  const double bearing = wrap_angle(std::atan2(to_ball_y, to_ball_x) - pose.heading_rad);
  if (std::fabs(bearing) > p_.face_ball_deg * kDeg) {
    // Behind it the way it turned before (a bearing near 180 deg flips from step to step).
    if (std::fabs(bearing) < 150 * kDeg) search_left_ = bearing > 0;
    return search_left_ ? gait::StepCommand::kTurnLeft : gait::StepCommand::kTurnRight;
  }
  constexpr double kBackStepM = 0.1;  // about two steps back, then the line is near
  const double goal_x = -p_.field_length_m / 2;
  if (pose.x_m - kBackStepM * std::cos(pose.heading_rad) > goal_x + 0.05)
    return gait::StepCommand::kBackward;
  return wait_facing(bearing);  // on its line, facing it: it waits for it to come out
}

bool TeamPlayer::message_due(int64_t utime) const noexcept {
  return static_cast<double>(utime - last_sent_utime_) >= p_.send_every_s * 1e6 - 1;
}

TeamMessage TeamPlayer::message(const Attacker& a, int64_t utime) noexcept {
  TeamMessage m;
  m.utime = utime;
  m.seq = seq_++;
  m.team = p_.team;
  m.robot = p_.number;
  m.pose = a.localiser().pose();
  m.ball_known = own_ball(a, m.pose, m.ball_x_m, m.ball_y_m);
  m.ball_age_s = m.ball_known ? a.map().ball().age_s : 0.0;
  m.role = role_;
  m.intention = intention_;
  m.cost_to_ball_s = cost_to_ball(a, m.pose);
  last_sent_utime_ = utime;
  return m;
}

}  // namespace quadfuzz::behaviors
