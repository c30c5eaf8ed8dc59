#include "quadfuzz/runtime/sim_messages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::runtime {

vision_t vision_message(const sim::VisionReading& v, const sim::JointState& js, int64_t frame) {
  vision_t m{};
  m.utime = v.utime;
  m.frame = static_cast<int32_t>(frame);
  m.ball_seen = v.ball_seen;
  m.ball_px = v.ball_px;
  m.ball_bearing_rad = v.ball_bearing_rad;
  m.ball_elevation_rad = v.ball_elevation_rad;
  m.head_tilt_rad = js.position_rad[gait::kHeadTilt];
  m.head_pan_rad = js.position_rad[gait::kHeadPan];
  m.head_nod_rad = js.position_rad[gait::kHeadNod];
  m.goal_seen = v.goal_seen;
  m.goal_bearing_rad = v.goal_bearing_rad;
  m.goal_width_px = v.goal_width_px;
  return m;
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
  for (size_t j = 0; j < 15; ++j) {
    m.position_rad[j] = js.position_rad[j];
    m.velocity_rad_s[j] = js.velocity_rad_s[j];
  }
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
