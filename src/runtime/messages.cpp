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
  return v;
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
  return m;
}

behavior_t to_message(const behaviors::DecisionRecord& r, int32_t bad_messages) noexcept {
  behavior_t m{};
  m.utime = r.utime;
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
