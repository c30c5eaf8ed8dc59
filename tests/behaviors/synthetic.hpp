// Synthetic exposures for the behaviour tests: what an exact camera at the given head
// angles sees of a ball and the goal placed in the body frame. An independent
// implementation of the head chain (Eigen rotations) from the one under test.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "quadfuzz/behaviors/local_map.hpp"

namespace quadfuzz::test {

inline Eigen::Matrix3d head_rotation(const behaviors::HeadAngles& h) {
  const Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  return (Eigen::AngleAxisd(h.tilt_rad, up) *
          Eigen::AngleAxisd(h.pan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(h.nod_rad, up))
      .toRotationMatrix();
}

inline Eigen::Vector3d camera_in_body(const behaviors::HeadGeometry& g,
                                      const behaviors::HeadAngles& h) {
  const Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d pan_origin =
      Eigen::Vector3d(g.neck_x_m, 0, g.neck_z_m) +
      Eigen::AngleAxisd(h.tilt_rad, up) * Eigen::Vector3d(0, 0, g.pan_z_m);
  return pan_origin + head_rotation(h) * Eigen::Vector3d(g.camera_x_m, 0, g.camera_z_m);
}

/// The exposure of a ball centred at `ball` (body frame) and, if `goal_seen`, of a goal
/// of width goal_width_m centred at `goal` (its height ignored: on the horizon).
inline behaviors::VisionFrame see(const behaviors::LocalMapParams& p,
                                  const behaviors::HeadAngles& h, const Eigen::Vector3d& ball,
                                  bool goal_seen = false,
                                  const Eigen::Vector3d& goal = Eigen::Vector3d::Zero(),
                                  int64_t utime = 0) {
  behaviors::VisionFrame v;
  v.utime = utime;
  v.head = h;
  const Eigen::Vector3d c = camera_in_body(p.head, h);
  const Eigen::Vector3d d = head_rotation(h).transpose() * (ball - c);
  v.ball_seen = true;
  v.ball_px = p.focal_px * p.ball_diameter_m / d.norm();
  v.ball = {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
  if (goal_seen) {
    const Eigen::Vector3d g(goal.x(), goal.y(), c.z());  // the goal centre level with the camera
    const Eigen::Vector3d dg = head_rotation(h).transpose() * (g - c);
    v.goal_seen = true;
    v.goal_bearing_rad = std::atan2(dg.y(), dg.x());
    v.goal_width_px = p.focal_px * p.goal_width_m / (g - c).head<2>().norm();
  }
  return v;
}

/// Adds to `v` (taken at its head angles) a robot of `team` whose body centre is at `centre`
/// (body frame), as the camera reports one: the centre's direction and the apparent width of
/// a body robot_width_m wide at its depth.
inline void see_robot(const behaviors::LocalMapParams& p, behaviors::VisionFrame& v,
                      const Eigen::Vector3d& centre, int8_t team) {
  const Eigen::Vector3d c = camera_in_body(p.head, v.head);
  const Eigen::Vector3d d = head_rotation(v.head).transpose() * (centre - c);
  behaviors::RobotSighting& r = v.robots[static_cast<size_t>(v.num_robots++)];
  r.team = team;
  r.direction = {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
  r.size_px = p.focal_px * p.robot_width_m / d.x();
}

}  // namespace quadfuzz::test
