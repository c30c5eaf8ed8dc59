#include "quadfuzz/runtime/messages.hpp"

#include <algorithm>
#include <iterator>
#include <tuple>

namespace quadfuzz::runtime {

behaviors::VisionFrame from_message(const vision_t& m) noexcept {
  behaviors::VisionFrame v;
  v.utime = m.utime;
  v.frame = m.frame;
  v.ball_seen = m.ball_seen;
  v.ball_px = m.ball_px;
  v.ball = {m.ball_bearing_rad, m.ball_elevation_rad};
  v.head = {m.head_tilt_rad, m.head_pan_rad, m.head_nod_rad};
  v.goal_seen = m.goal_seen;
  v.goal_bearing_rad = m.goal_bearing_rad;
  v.goal_width_px = m.goal_width_px;
  v.num_landmarks = std::clamp<int>(m.num_landmarks, 0, behaviors::VisionFrame::kMaxLandmarks);
  for (int i = 0; i < v.num_landmarks; ++i) {
    const landmark_t& l = m.landmarks[i];
    v.landmarks[static_cast<size_t>(i)] = {
        l.kind, l.top_colour, l.bottom_colour, {l.bearing_rad, l.elevation_rad}, l.size_px};
  }
  v.num_robots = std::clamp<int>(m.num_robots, 0, behaviors::VisionFrame::kMaxRobots);
  for (int i = 0; i < v.num_robots; ++i) {
    const robot_seen_t& r = m.robots[i];
    v.robots[static_cast<size_t>(i)] = {r.team, {r.bearing_rad, r.elevation_rad}, r.size_px};
  }
  v.num_line_points = std::clamp<int>(m.num_line_points, 0, behaviors::VisionFrame::kMaxLinePoints);
  for (int i = 0; i < v.num_line_points; ++i)
    v.line_points[static_cast<size_t>(i)] = {m.line_points[i].bearing_rad,
                                             m.line_points[i].elevation_rad};
  return v;
}

behaviors::TeamMessage from_message(const team_t& m) noexcept {
  behaviors::TeamMessage t;
  t.utime = m.utime;
  t.seq = m.seq;
  t.team = m.team;
  t.robot = m.robot;
  t.pose = {static_cast<float>(m.x_m), static_cast<float>(m.y_m), static_cast<float>(m.heading_rad),
            static_cast<float>(m.pose_sigma_m), static_cast<float>(m.pose_sigma_heading_rad)};
  t.ball_known = m.ball_known;
  t.ball_x_m = m.ball_x_m;
  t.ball_y_m = m.ball_y_m;
  t.ball_age_s = m.ball_age_s;
  t.role = static_cast<behaviors::Role>(m.role);
  t.intention = static_cast<behaviors::Intention>(m.intention);
  t.cost_to_ball_s = m.cost_to_ball_s;
  return t;
}

team_t to_message(const behaviors::TeamMessage& t) noexcept {
  static_assert(static_cast<int>(behaviors::Role::kDefender) == team_t::DEFENDER &&
                behaviors::kNumRoles == team_t::NUM_ROLES);
  static_assert(static_cast<int>(behaviors::Intention::kWait) == team_t::WAIT);
  team_t m{};
  m.utime = t.utime;
  m.seq = t.seq;
  m.team = t.team;
  m.robot = t.robot;
  m.x_m = t.pose.x_m;
  m.y_m = t.pose.y_m;
  m.heading_rad = t.pose.heading_rad;
  m.pose_sigma_m = t.pose.sigma_m;
  m.pose_sigma_heading_rad = t.pose.sigma_heading_rad;
  m.ball_known = t.ball_known;
  m.ball_x_m = t.ball_x_m;
  m.ball_y_m = t.ball_y_m;
  m.ball_age_s = t.ball_age_s;
  m.role = static_cast<int8_t>(t.role);
  m.intention = static_cast<int8_t>(t.intention);
  m.cost_to_ball_s = t.cost_to_ball_s;
  return m;
}

vision_t to_message(const behaviors::VisionFrame& v) noexcept {
  vision_t m{};
  m.utime = v.utime;
  m.frame = v.frame;
  m.ball_seen = v.ball_seen;
  m.ball_px = v.ball_px;
  m.ball_bearing_rad = v.ball.bearing_rad;
  m.ball_elevation_rad = v.ball.elevation_rad;
  m.head_tilt_rad = v.head.tilt_rad;
  m.head_pan_rad = v.head.pan_rad;
  m.head_nod_rad = v.head.nod_rad;
  m.goal_seen = v.goal_seen;
  m.goal_bearing_rad = v.goal_bearing_rad;
  m.goal_width_px = v.goal_width_px;
  static_assert(behaviors::VisionFrame::kMaxLandmarks == vision_t::MAX_LANDMARKS);
  m.num_landmarks = static_cast<int8_t>(
      std::clamp(v.num_landmarks, 0, static_cast<int>(vision_t::MAX_LANDMARKS)));
  for (int i = 0; i < m.num_landmarks; ++i) {
    const behaviors::LandmarkSighting& l = v.landmarks[static_cast<size_t>(i)];
    m.landmarks[i] = {l.kind,   l.top, l.bottom, l.direction.bearing_rad, l.direction.elevation_rad,
                      l.size_px};
  }
  static_assert(behaviors::VisionFrame::kMaxRobots == vision_t::MAX_ROBOTS);
  m.num_robots =
      static_cast<int8_t>(std::clamp(v.num_robots, 0, static_cast<int>(vision_t::MAX_ROBOTS)));
  for (int i = 0; i < m.num_robots; ++i) {
    const behaviors::RobotSighting& r = v.robots[static_cast<size_t>(i)];
    m.robots[i] = {r.team, r.direction.bearing_rad, r.direction.elevation_rad, r.size_px};
  }
  static_assert(behaviors::VisionFrame::kMaxLinePoints == vision_t::MAX_LINE_POINTS);
  m.num_line_points = static_cast<int8_t>(
      std::clamp(v.num_line_points, 0, static_cast<int>(vision_t::MAX_LINE_POINTS)));
  for (int i = 0; i < m.num_line_points; ++i)
    m.line_points[i] = {v.line_points[static_cast<size_t>(i)].bearing_rad,
                        v.line_points[static_cast<size_t>(i)].elevation_rad};
  return m;
}

behavior_t to_message(const behaviors::DecisionRecord& r, int32_t bad_messages) noexcept {
  behavior_t m{};
  m.utime = r.utime;
  static_assert(behaviors::kNumStates == behavior_t::NUM_STATES,
                "behavior_t names every state of the FSM");
  m.state = static_cast<int8_t>(r.state);
  m.previous_state = static_cast<int8_t>(r.previous);
  m.transitions = r.transitions;
  m.state_time_s = r.state_time_s;
  m.theta_deg = r.flc.theta_deg;
  m.ball_px = r.flc.ball_px;
  m.alpha_deg = r.flc.alpha_deg;
  m.rule_fired = r.flc_used && r.rule_fired;
  m.flc_output = r.flc_used ? r.flc_output : 0.0;
  m.num_fired = static_cast<int16_t>(r.flc_used ? r.num_fired : 0);
  static_assert(
      std::size(behavior_t{}.rule_strength) == std::tuple_size_v<decltype(r.rule_strength)>,
      "behavior_t carries one strength per rule of the approach FLC");
  for (size_t i = 0; i < r.rule_strength.size(); ++i)
    m.rule_strength[i] = r.flc_used ? r.rule_strength[i] : 0.0;
  m.command = static_cast<int8_t>(r.command);
  m.nan_inputs = r.nan_inputs;
  m.no_rule_fired = r.no_rule_fired;
  m.stale_vision = r.stale_vision;
  m.bad_messages = bad_messages + r.rejected_frames;
  m.stale_frames = r.stale_frames;
  return m;
}

behavior_t behavior_message(const RobotController& c, int32_t bad_messages) noexcept {
  const behaviors::DecisionRecord& r = c.attacker().record();
  behavior_t m = to_message(r, bad_messages);
  m.command = static_cast<int8_t>(c.last_decided());  // the team's and the referee's say too
  m.tilt_trips = c.tilt_trips();
  m.pose_valid = c.attacker().localiser().enabled();
  if (m.pose_valid) {
    m.x_m = r.pose.x_m;
    m.y_m = r.pose.y_m;
    m.heading_rad = r.pose.heading_rad;
    m.pose_sigma_m = r.pose.sigma_m;
  }
  m.role = m.intention = -1;
  if (const behaviors::TeamPlayer* t = c.team()) {
    m.role = static_cast<int8_t>(t->role());
    m.intention = static_cast<int8_t>(t->intention());
    m.role_switches = t->role_switches();
    m.unsticks = t->unsticks();
    m.team_heard = t->model().heard();
    m.team_rejected = t->model().rejected();
    m.blocks = t->blocks();
    m.passes = t->passes();
  }
  return m;
}

joint_targets_t to_message(int64_t utime, int32_t seq, const gait::WalkOutput& w) noexcept {
  joint_targets_t m{};
  m.utime = utime;
  m.seq = seq;
  static_assert(std::size(joint_targets_t{}.position_rad) == gait::kNumJoints);
  for (size_t j = 0; j < w.joints.size(); ++j)
    m.position_rad[j] = w.joints[j];
  m.clipped = w.clipped;
  return m;
}

step_command_t to_message(const StepCommandIn& c) noexcept {
  step_command_t m{};
  m.utime = c.utime;
  m.seq = c.seq;
  m.command = static_cast<int8_t>(c.command);
  return m;
}

}  // namespace quadfuzz::runtime
