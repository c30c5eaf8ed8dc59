// One message of each type with every field set to a distinct, non-default value.
#pragma once

#include <cstring>
#include <vector>

#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

namespace quadfuzz::test {

inline vision_t sample_vision() {
  vision_t m{};
  m.utime = 1234567;
  m.frame = 37;
  m.ball_seen = 1;
  m.ball_px = 16.25;
  m.ball_bearing_rad = 0.3125;
  m.ball_elevation_rad = -0.125;
  m.head_tilt_rad = -0.5;
  m.head_pan_rad = 0.75;
  m.head_nod_rad = 0.0625;
  m.goal_seen = 1;
  m.goal_bearing_rad = -1.25;
  m.goal_width_px = 44.5;
  m.num_landmarks = 2;
  m.landmarks[0] = {landmark_t::BEACON, landmark_t::PINK, landmark_t::SKY_BLUE, 0.25, 0.0625, 12.5};
  m.landmarks[1] = {
      landmark_t::GOAL, landmark_t::YELLOW, landmark_t::YELLOW, -0.5, -0.03125, 30.75};
  m.num_robots = 1;
  m.robots[0] = {robot_seen_t::BLUE, -0.375, 0.015625, 21.5};
  m.num_line_points = 2;
  m.line_points[0] = {-0.1875, -0.4375};
  m.line_points[1] = {0.046875, -0.28125};
  return m;
}

inline team_t sample_team() {
  team_t m{};
  m.utime = 3000002;
  m.seq = 17;
  m.team = team_t::BLUE;
  m.robot = 3;
  m.x_m = -1.25;
  m.y_m = 0.625;
  m.heading_rad = 2.5;
  m.pose_sigma_m = 0.125;
  m.pose_sigma_heading_rad = 0.0625;
  m.ball_known = 1;
  m.ball_x_m = 0.5;
  m.ball_y_m = -0.75;
  m.ball_age_s = 0.25;
  m.role = team_t::DEFENDER;
  m.intention = team_t::POSITION;
  m.cost_to_ball_s = 12.5;
  return m;
}

inline game_state_t sample_game_state() {
  game_state_t m{};
  m.utime = 4000003;
  m.seq = 5;
  m.state = game_state_t::PLAYING;
  m.half = 2;
  m.seconds_left = 37.5;
  m.kickoff_team = team_t::RED;
  m.score[0] = 2;
  m.score[1] = 1;
  m.goals = 3;
  m.outs = 4;
  m.kickoffs = 4;
  m.held[1][2] = 1;  // blue's number 3
  return m;
}

inline step_command_t sample_step_command() {
  step_command_t m{};
  m.utime = 2000001;
  m.seq = 42;
  m.command = step_command_t::SIDE_LEFT;
  return m;
}

inline joint_targets_t sample_joint_targets() {
  joint_targets_t m{};
  m.utime = 3000002;
  m.seq = 7;
  for (int i = 0; i < 15; ++i)
    m.position_rad[i] = -1.0 + 0.125 * i;
  m.clipped = 3;
  return m;
}

inline joint_state_t sample_joint_state() {
  joint_state_t m{};
  m.utime = 4000003;
  for (int i = 0; i < 15; ++i) {
    m.position_rad[i] = 0.5 - 0.0625 * i;
    m.velocity_rad_s[i] = -3.0 + 0.5 * i;
  }
  m.accel_m_s2[0] = 1.25;
  m.accel_m_s2[1] = -0.5;
  m.accel_m_s2[2] = 9.75;
  return m;
}

inline truth_t sample_truth() {
  truth_t m{};
  m.utime = 5000004;
  m.robot_x_m = -1.5;
  m.robot_y_m = 0.68;
  m.robot_z_m = 0.11;
  m.robot_heading_rad = 1.396;
  m.robot_roll_rad = 0.01;
  m.robot_pitch_rad = -0.02;
  m.ball_x_m = 1.2;
  m.ball_y_m = -0.4;
  m.ball_vx_m_s = 0.25;
  m.ball_vy_m_s = -0.125;
  m.fell = 0;
  m.scored = 1;
  return m;
}

inline behavior_t sample_behavior() {
  behavior_t m{};
  m.utime = 6000005;
  m.state = behavior_t::ALIGN_TO_GOAL;
  m.previous_state = behavior_t::APPROACH_BALL;
  m.transitions = 5;
  m.state_time_s = 1.75;
  m.theta_deg = -12.5;
  m.ball_px = 30.0;
  m.alpha_deg = 22.5;
  m.rule_fired = 1;
  m.flc_output = 2.75;
  m.num_fired = 4;
  for (int i = 0; i < 27; ++i)
    m.rule_strength[i] = (i % 7 == 0) ? 0.25 + 0.03125 * i : 0.0;
  m.command = step_command_t::LF;
  m.nan_inputs = 1;
  m.no_rule_fired = 2;
  m.stale_vision = 3;
  m.bad_messages = 4;
  m.stale_frames = 5;
  m.tilt_trips = 6;
  m.pose_valid = 1;
  m.x_m = -1.25;
  m.y_m = 0.5;
  m.heading_rad = 0.75;
  m.pose_sigma_m = 0.125;
  m.role = team_t::SUPPORTER;
  m.intention = team_t::POSITION;
  m.role_switches = 7;
  m.unsticks = 8;
  m.team_heard = 90;
  m.team_rejected = 10;
  m.blocks = 11;
  m.passes = 12;
  return m;
}

inline learning_t sample_learning() {
  learning_t m{};
  m.utime = 7000006;
  m.stage = learning_t::PARAMS;
  m.generation = 12;
  m.generations_total = 300;
  m.best_fitness = 812.5;
  m.mean_fitness = 640.25;
  m.elapsed_s = 3.5;
  return m;
}

template <class Msg>
std::vector<unsigned char> encode(const Msg& m) {
  std::vector<unsigned char> buf;
  const int n = msg::encode(m, buf);
  buf.resize(n < 0 ? 0 : static_cast<size_t>(n));
  return buf;
}

}  // namespace quadfuzz::test
