// Checked decoding of quadfuzz messages (docs/architecture.md §9), and encoding into a
// reused buffer.
//
// LCM's generated decode() rejects a wrong type fingerprint and a buffer too
// short for the fields, but a corrupted payload still decodes into garbage
// (a command code of 97, a NaN angle, a boolean of 5). decode() below adds a
// field-by-field validation after LCM's own checks, so that a receiver gets
// either a message whose every field is meaningful or an error naming the
// first bad field. Every message uses fixed-size arrays only, so decoding
// never allocates and is safe on the real-time path: no heap, no throw, the
// error text is a string literal.
#pragma once

#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/game_state_t.hpp>
#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/learning_t.hpp>
#include <quadfuzz/step_command_t.hpp>
#include <quadfuzz/team_t.hpp>
#include <quadfuzz/truth_t.hpp>
#include <quadfuzz/vision_t.hpp>

namespace quadfuzz::msg {

/// nullptr when the message is valid, else a literal naming the field and what was expected.
using ValidationError = const char*;

namespace detail {
inline bool finite(double v) noexcept {
  return std::isfinite(v);
}
inline bool is_bool(int8_t v) noexcept {
  return v == 0 || v == 1;
}
inline bool angle(double v) noexcept {
  return std::isfinite(v) && std::fabs(v) <= 2.0 * M_PI;
}
template <int N>
bool all_finite(const double (&a)[N]) noexcept {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace detail

inline ValidationError validate(const vision_t& m) noexcept {
  using namespace detail;
  if (m.utime < 0) return "vision_t.utime: expected >= 0 microseconds";
  if (m.frame < 0) return "vision_t.frame: expected >= 0";
  if (!is_bool(m.ball_seen)) return "vision_t.ball_seen: expected a boolean (0 or 1)";
  if (!is_bool(m.goal_seen)) return "vision_t.goal_seen: expected a boolean (0 or 1)";
  if (!angle(m.head_tilt_rad)) return "vision_t.head_tilt_rad: expected a finite angle";
  if (!angle(m.head_pan_rad)) return "vision_t.head_pan_rad: expected a finite angle";
  if (!angle(m.head_nod_rad)) return "vision_t.head_nod_rad: expected a finite angle";
  if (m.ball_seen) {
    if (!finite(m.ball_px) || m.ball_px < 0) return "vision_t.ball_px: expected finite >= 0 px";
    if (!angle(m.ball_bearing_rad)) return "vision_t.ball_bearing_rad: expected a finite angle";
    if (!angle(m.ball_elevation_rad)) return "vision_t.ball_elevation_rad: expected a finite angle";
  }
  if (m.goal_seen) {
    if (!angle(m.goal_bearing_rad)) return "vision_t.goal_bearing_rad: expected a finite angle";
    if (!finite(m.goal_width_px) || m.goal_width_px < 0)
      return "vision_t.goal_width_px: expected finite >= 0 px";
  }
  if (m.num_landmarks < 0 || m.num_landmarks > vision_t::MAX_LANDMARKS)
    return "vision_t.num_landmarks: expected 0..8";
  for (int i = 0; i < m.num_landmarks; ++i) {
    const landmark_t& l = m.landmarks[i];
    auto colour = [](int8_t c) { return c >= 0 && c < landmark_t::NUM_COLOURS; };
    if (l.kind < landmark_t::BEACON || l.kind > landmark_t::GOAL_POST_RIGHT)
      return "vision_t.landmarks[].kind: expected BEACON (0), GOAL (1), GOAL_POST_LEFT (2) or "
             "GOAL_POST_RIGHT (3)";
    if (!colour(l.top_colour) || !colour(l.bottom_colour))
      return "vision_t.landmarks[].top_colour/bottom_colour: expected a colour code 0..2";
    if (!angle(l.bearing_rad)) return "vision_t.landmarks[].bearing_rad: expected a finite angle";
    if (!angle(l.elevation_rad))
      return "vision_t.landmarks[].elevation_rad: expected a finite angle";
    if (!finite(l.size_px) || l.size_px < 0)
      return "vision_t.landmarks[].size_px: expected finite >= 0 px";
  }
  if (m.num_robots < 0 || m.num_robots > vision_t::MAX_ROBOTS)
    return "vision_t.num_robots: expected 0..4";
  for (int i = 0; i < m.num_robots; ++i) {
    const robot_seen_t& r = m.robots[i];
    if (r.team != robot_seen_t::RED && r.team != robot_seen_t::BLUE)
      return "vision_t.robots[].team: expected RED (0) or BLUE (1)";
    if (!angle(r.bearing_rad)) return "vision_t.robots[].bearing_rad: expected a finite angle";
    if (!angle(r.elevation_rad)) return "vision_t.robots[].elevation_rad: expected a finite angle";
    if (!finite(r.size_px) || r.size_px < 0)
      return "vision_t.robots[].size_px: expected finite >= 0 px";
  }
  if (m.num_line_points < 0 || m.num_line_points > vision_t::MAX_LINE_POINTS)
    return "vision_t.num_line_points: expected 0..12";
  for (int i = 0; i < m.num_line_points; ++i) {
    const line_point_t& p = m.line_points[i];
    if (!angle(p.bearing_rad)) return "vision_t.line_points[].bearing_rad: expected a finite angle";
    if (!angle(p.elevation_rad))
      return "vision_t.line_points[].elevation_rad: expected a finite angle";
  }
  return nullptr;
}

inline ValidationError validate(const step_command_t& m) noexcept {
  if (m.utime < 0) return "step_command_t.utime: expected >= 0 microseconds";
  if (m.command < 0 || m.command >= step_command_t::NUM_COMMANDS)
    return "step_command_t.command: expected a command code 0..11 (MF..SIDE_RIGHT, KICK_LEFT, "
           "KICK_RIGHT, SPRINT)";
  return nullptr;
}

inline ValidationError validate(const joint_targets_t& m) noexcept {
  if (m.utime < 0) return "joint_targets_t.utime: expected >= 0 microseconds";
  for (double v : m.position_rad)
    if (!detail::angle(v)) return "joint_targets_t.position_rad: expected finite angles";
  if (m.clipped < 0) return "joint_targets_t.clipped: expected >= 0";
  return nullptr;
}

inline ValidationError validate(const joint_state_t& m) noexcept {
  if (m.utime < 0) return "joint_state_t.utime: expected >= 0 microseconds";
  for (double v : m.position_rad)
    if (!detail::angle(v)) return "joint_state_t.position_rad: expected finite angles";
  if (!detail::all_finite(m.velocity_rad_s))
    return "joint_state_t.velocity_rad_s: expected finite values";
  for (double a : m.accel_m_s2)
    if (!std::isfinite(a) || std::fabs(a) > 1000)
      return "joint_state_t.accel_m_s2: expected finite values within 1000 m/s^2";
  return nullptr;
}

inline ValidationError validate(const truth_t& m) noexcept {
  using namespace detail;
  if (m.utime < 0) return "truth_t.utime: expected >= 0 microseconds";
  if (!finite(m.robot_x_m) || !finite(m.robot_y_m) || !finite(m.robot_z_m))
    return "truth_t.robot_*_m: expected finite positions";
  if (!angle(m.robot_heading_rad) || !angle(m.robot_roll_rad) || !angle(m.robot_pitch_rad))
    return "truth_t.robot_*_rad: expected finite angles";
  if (!finite(m.ball_x_m) || !finite(m.ball_y_m) || !finite(m.ball_vx_m_s) ||
      !finite(m.ball_vy_m_s))
    return "truth_t.ball_*: expected finite values";
  if (!is_bool(m.fell) || !is_bool(m.scored)) return "truth_t.fell/scored: expected booleans";
  return nullptr;
}

inline ValidationError validate(const behavior_t& m) noexcept {
  using namespace detail;
  if (m.utime < 0) return "behavior_t.utime: expected >= 0 microseconds";
  if (m.state < 0 || m.state >= behavior_t::NUM_STATES)
    return "behavior_t.state: expected a state code 0..5";
  if (m.previous_state < 0 || m.previous_state >= behavior_t::NUM_STATES)
    return "behavior_t.previous_state: expected a state code 0..5";
  if (m.transitions < 0) return "behavior_t.transitions: expected >= 0";
  if (!finite(m.state_time_s) || m.state_time_s < 0)
    return "behavior_t.state_time_s: expected finite >= 0 s";
  if (!is_bool(m.rule_fired)) return "behavior_t.rule_fired: expected a boolean";
  if (!finite(m.flc_output)) return "behavior_t.flc_output: expected a finite value";
  if (m.num_fired < 0 || m.num_fired > static_cast<int>(std::size(m.rule_strength)))
    return "behavior_t.num_fired: expected 0..27 (one per rule)";
  for (double s : m.rule_strength)
    if (!finite(s) || s < 0 || s > 1) return "behavior_t.rule_strength: expected values in [0, 1]";
  if (m.command < 0 || m.command >= step_command_t::NUM_COMMANDS)
    return "behavior_t.command: expected a command code 0..11";
  if (m.nan_inputs < 0 || m.no_rule_fired < 0 || m.stale_vision < 0 || m.bad_messages < 0 ||
      m.stale_frames < 0 || m.tilt_trips < 0)
    return "behavior_t fault counters: expected >= 0";
  if (!is_bool(m.pose_valid)) return "behavior_t.pose_valid: expected a boolean";
  if (!finite(m.x_m) || !finite(m.y_m) || !finite(m.heading_rad))
    return "behavior_t.x_m/y_m/heading_rad: expected finite values";
  if (!finite(m.pose_sigma_m) || m.pose_sigma_m < 0)
    return "behavior_t.pose_sigma_m: expected finite >= 0 m";
  if (m.role < -1 || m.role >= team_t::NUM_ROLES)
    return "behavior_t.role: expected -1 (no team layer) or a role code 0..3";
  if (m.intention < -1 || m.intention >= team_t::NUM_INTENTIONS)
    return "behavior_t.intention: expected -1 (no team layer) or an intention code 0..5";
  if (m.role_switches < 0 || m.unsticks < 0 || m.team_heard < 0 || m.team_rejected < 0 ||
      m.blocks < 0 || m.passes < 0)
    return "behavior_t team counters: expected >= 0";
  return nullptr;
}

inline ValidationError validate(const learning_t& m) noexcept {
  if (m.stage != learning_t::STRUCTURE && m.stage != learning_t::PARAMS)
    return "learning_t.stage: expected STRUCTURE (0) or PARAMS (1)";
  if (m.generation < 0 || m.generations_total < 0) return "learning_t.generation: expected >= 0";
  if (!std::isfinite(m.best_fitness) || !std::isfinite(m.mean_fitness))
    return "learning_t.*_fitness: expected finite values";
  if (!std::isfinite(m.elapsed_s) || m.elapsed_s < 0)
    return "learning_t.elapsed_s: expected finite >= 0 s";
  return nullptr;
}

inline ValidationError validate(const team_t& m) noexcept {
  if (m.utime < 0) return "team_t.utime: expected >= 0 microseconds";
  if (m.team != team_t::RED && m.team != team_t::BLUE)
    return "team_t.team: expected RED (0) or BLUE (1)";
  if (!std::isfinite(m.x_m) || !std::isfinite(m.y_m) || !std::isfinite(m.heading_rad))
    return "team_t.x_m/y_m/heading_rad: expected finite values";
  if (!std::isfinite(m.pose_sigma_m) || m.pose_sigma_m < 0 ||
      !std::isfinite(m.pose_sigma_heading_rad) || m.pose_sigma_heading_rad < 0)
    return "team_t.pose_sigma_*: expected finite >= 0";
  if (!detail::is_bool(m.ball_known)) return "team_t.ball_known: expected a boolean (0 or 1)";
  if (!std::isfinite(m.ball_x_m) || !std::isfinite(m.ball_y_m))
    return "team_t.ball_x_m/ball_y_m: expected finite values";
  if (!std::isfinite(m.ball_age_s) || m.ball_age_s < 0)
    return "team_t.ball_age_s: expected finite >= 0 s";
  if (m.role < 0 || m.role >= team_t::NUM_ROLES) return "team_t.role: expected a role code 0..3";
  if (m.intention < 0 || m.intention >= team_t::NUM_INTENTIONS)
    return "team_t.intention: expected an intention code 0..5";
  if (!std::isfinite(m.cost_to_ball_s) || m.cost_to_ball_s < 0)
    return "team_t.cost_to_ball_s: expected finite >= 0 s";
  return nullptr;  // the robot number is the receiver's to judge (its team's size)
}

inline ValidationError validate(const game_state_t& m) noexcept {
  if (m.utime < 0) return "game_state_t.utime: expected >= 0 microseconds";
  if (m.state < game_state_t::INITIAL || m.state > game_state_t::FINISHED)
    return "game_state_t.state: expected a state code 0..4";
  if (m.half != 1 && m.half != 2) return "game_state_t.half: expected 1 or 2";
  if (!std::isfinite(m.seconds_left) || m.seconds_left < 0)
    return "game_state_t.seconds_left: expected finite >= 0 s";
  if (m.kickoff_team != team_t::RED && m.kickoff_team != team_t::BLUE)
    return "game_state_t.kickoff_team: expected RED (0) or BLUE (1)";
  if (m.score[0] < 0 || m.score[1] < 0 || m.goals < 0 || m.outs < 0 || m.kickoffs < 0)
    return "game_state_t.score/goals/outs/kickoffs: expected >= 0";
  for (const auto& team : m.held)
    for (int8_t h : team)
      if (!detail::is_bool(h)) return "game_state_t.held: expected booleans (0 or 1)";
  return nullptr;
}

struct DecodeResult {
  const char* error = nullptr;  // nullptr on success
  explicit operator bool() const noexcept { return error == nullptr; }
};

/// Decodes exactly `size` bytes into `out` and validates it. On failure `out` is unspecified.
template <class Msg>
DecodeResult decode(const void* data, int size, Msg& out) noexcept {
  if (data == nullptr || size <= 0) return {"empty buffer"};
  const int used = out.decode(data, 0, size);
  if (used < 0) return {"not a valid encoding of this type (wrong fingerprint or truncated)"};
  if (used != size) return {"trailing bytes after the message (wrong type or corrupted length)"};
  return {validate(out)};
}

/// Encodes `m` into `buf`, resized to fit (it grows once to a type's size, then is reused:
/// for I/O threads and host code, not for the real-time loop); the encoded size, <= 0 if
/// encoding failed.
template <class Msg>
int encode(const Msg& m, std::vector<unsigned char>& buf) {
  buf.resize(static_cast<size_t>(m.getEncodedSize()));
  return m.encode(buf.data(), 0, static_cast<int>(buf.size()));
}

}  // namespace quadfuzz::msg
