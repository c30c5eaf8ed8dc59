#include "quadfuzz/runtime/sim_messages.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/runtime/messages.hpp"

namespace quadfuzz::runtime {

behaviors::VisionFrame vision_frame(const sim::VisionReading& v, const behaviors::HeadAngles& head,
                                    int64_t frame) noexcept {
  behaviors::VisionFrame f;
  f.utime = v.utime;
  f.frame = static_cast<int32_t>(frame);
  f.ball_seen = v.ball_seen;
  f.ball_px = v.ball_px;
  f.ball = {v.ball_bearing_rad, v.ball_elevation_rad};
  f.head = head;
  f.goal_seen = v.goal_seen;
  f.goal_bearing_rad = v.goal_bearing_rad;
  f.goal_width_px = v.goal_width_px;
  static_assert(sim::VisionReading::kMaxLandmarks == behaviors::VisionFrame::kMaxLandmarks);
  static_assert(static_cast<int>(sim::Colour::kSkyBlue) == landmark_t::SKY_BLUE &&
                static_cast<int>(sim::Colour::kYellow) == landmark_t::YELLOW &&
                static_cast<int>(sim::Colour::kPink) == landmark_t::PINK);
  static_assert(
      static_cast<int>(sim::LandmarkReading::Kind::kGoal) == landmark_t::GOAL &&
      static_cast<int>(sim::LandmarkReading::Kind::kPostLeft) == landmark_t::GOAL_POST_LEFT &&
      static_cast<int>(sim::LandmarkReading::Kind::kPostRight) == landmark_t::GOAL_POST_RIGHT);
  f.num_landmarks = v.num_landmarks;
  for (int i = 0; i < v.num_landmarks; ++i) {
    const sim::LandmarkReading& l = v.landmarks[static_cast<size_t>(i)];
    f.landmarks[static_cast<size_t>(i)] = {static_cast<int8_t>(l.kind),
                                           static_cast<int8_t>(l.top),
                                           static_cast<int8_t>(l.bottom),
                                           {l.bearing_rad, l.elevation_rad},
                                           l.size_px};
  }
  static_assert(sim::VisionReading::kMaxRobots == behaviors::VisionFrame::kMaxRobots);
  f.num_robots = v.num_robots;
  for (int i = 0; i < v.num_robots; ++i) {
    const sim::RobotReading& r = v.robots[static_cast<size_t>(i)];
    f.robots[static_cast<size_t>(i)] = {r.team, {r.bearing_rad, r.elevation_rad}, r.size_px};
  }
  static_assert(sim::VisionReading::kMaxLinePoints == behaviors::VisionFrame::kMaxLinePoints);
  f.num_line_points = v.num_line_points;
  for (int i = 0; i < v.num_line_points; ++i)
    f.line_points[static_cast<size_t>(i)] = {v.line_points[static_cast<size_t>(i)].bearing_rad,
                                             v.line_points[static_cast<size_t>(i)].elevation_rad};
  return f;
}

behaviors::HeadAngles head_angles(const sim::JointState& js) noexcept {
  return {js.position_rad[gait::kHeadTilt], js.position_rad[gait::kHeadPan],
          js.position_rad[gait::kHeadNod]};
}

vision_t vision_message(const sim::VisionReading& v, const sim::JointState& js, int64_t frame) {
  return to_message(vision_frame(v, head_angles(js), frame));
}

vision_t capture_vision(sim::Camera& camera, const sim::World& world, int64_t frame) {
  const sim::WorldSpec& spec = world.spec();
  const sim::VisionReading v = camera.observe(world.frame_pose("camera"), world.truth().ball,
                                              spec.ball.radius_m, spec.field, world.utime());
  return vision_message(v, world.joints(), frame);
}

joint_state_t joint_state_message(int64_t utime, const sim::JointState& js) {
  joint_state_t m{};
  m.utime = utime;
  static_assert(std::size(joint_state_t{}.position_rad) == sim::kNumJoints &&
                sim::kNumJoints == gait::kNumJoints);
  for (size_t j = 0; j < sim::kNumJoints; ++j) {
    m.position_rad[j] = js.position_rad[j];
    m.velocity_rad_s[j] = js.velocity_rad_s[j];
  }
  for (size_t i = 0; i < 3; ++i)
    m.accel_m_s2[i] = js.accel_m_s2[i];
  return m;
}

int truth_every_steps(double step_s) {
  return std::max(1, static_cast<int>(std::lround(0.01 / step_s)));
}

truth_t truth_message(const sim::Truth& t) {
  truth_t m{};
  m.utime = t.utime;
  m.robot_x_m = t.body.translation().x();
  m.robot_y_m = t.body.translation().y();
  m.robot_z_m = t.body.translation().z();
  m.robot_heading_rad = t.heading_rad;
  m.robot_roll_rad = t.roll_rad;
  m.robot_pitch_rad = t.pitch_rad;
  m.ball_x_m = t.ball.x();
  m.ball_y_m = t.ball.y();
  m.ball_vx_m_s = t.ball_velocity.x();
  m.ball_vy_m_s = t.ball_velocity.y();
  m.fell = t.fell;
  m.scored = t.scored;
  return m;
}

LogPublisher::LogPublisher(const std::string& log_path, lcm_t* bus) : bus_(bus) {
  if (log_path.empty()) return;
  log_ = lcm_create(("file://" + log_path + "?mode=w").c_str());
  if (!log_) throw std::runtime_error(log_path + ": cannot open the LCM log for writing");
}

LogPublisher::~LogPublisher() {
  if (log_) lcm_destroy(log_);
}

}  // namespace quadfuzz::runtime
