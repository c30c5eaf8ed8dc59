// What the behaviour layer perceives (docs/architecture.md §3, §6): one camera exposure as vision_t
// reports it, in SI units, and the head geometry that turns camera-frame directions into
// body-frame ones. Angles positive to the left / up (AIBO convention).
//
// Head chain of the ERS-7 (models/quadfuzz_ers7.urdf): tilt about the body's -y axis (+ up),
// then pan about z (+ left), then nod about -y (+ up); the camera looks along the head's +x.
// Distances need the camera's position too: HeadGeometry holds the chain's offsets.
#pragma once

#include <array>
#include <cstdint>

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::behaviors {

struct HeadAngles {
  double tilt_rad = 0, pan_rad = 0, nod_rad = 0;
  friend bool operator==(const HeadAngles&, const HeadAngles&) = default;
};

/// A direction as bearing (about z, + left) and elevation (+ up), rad.
struct Direction {
  double bearing_rad = 0, elevation_rad = 0;
};

/// A landmark in a frame (vision_t's landmark_t): kind and colours as its codes.
struct LandmarkSighting {
  int8_t kind = 0;  // 0 a beacon, 1 a goal, 2 and 3 a goal's left and right post (landmark_t)
  int8_t top = 0, bottom = 0;
  Direction direction;  // in the camera frame
  double size_px = 0;
};

/// Another robot in a frame (a match): its team (0 red, 1 blue), its centre's direction and
/// its apparent width.
struct RobotSighting {
  int8_t team = 0;
  Direction direction;  // in the camera frame
  double size_px = 0;
};

/// One camera exposure (the fields of vision_t), SI.
struct VisionFrame {
  int64_t utime = 0;  // exposure time, us
  int32_t frame = 0;
  bool ball_seen = false;
  double ball_px = 0;  // apparent diameter, px
  Direction ball;      // in the camera frame
  HeadAngles head;     // joint angles at exposure
  bool goal_seen = false;
  double goal_bearing_rad = 0, goal_width_px = 0;  // camera frame
  static constexpr int kMaxLandmarks = 8;
  std::array<LandmarkSighting, kMaxLandmarks> landmarks{};
  int num_landmarks = 0;
  static constexpr int kMaxRobots = 4;
  std::array<RobotSighting, kMaxRobots> robots{};
  int num_robots = 0;
  static constexpr int kMaxLinePoints = 12;             // points of the white field lines
  std::array<Direction, kMaxLinePoints> line_points{};  // in the camera frame
  int num_line_points = 0;
};

/// The body's motion over one interval, in the body frame at the interval's start.
struct Odometry {
  double dx_m = 0, dy_m = 0, dtheta_rad = 0;
};

/// The body's motion over dt_s at a constant body velocity (the gait's: the robot's
/// odometry), integrated at the interval's middle heading.
Odometry odometry_over(const gait::BodyVelocity& v, double dt_s) noexcept;

/// The motion `first` then `then` (`then` in the body frame at `first`'s end), in the body
/// frame at `first`'s start.
Odometry followed_by(const Odometry& first, const Odometry& then) noexcept;

/// The head chain's offsets (defaults: models/quadfuzz_ers7.urdf), body frame at zero, m.
struct HeadGeometry {
  double neck_x_m = 0.09, neck_z_m = 0.05;      // tilt axis from the body centre
  double pan_z_m = 0.06;                        // pan axis above the tilt axis
  double camera_x_m = 0.07, camera_z_m = 0.02;  // camera from the nod axis
  friend bool operator==(const HeadGeometry&, const HeadGeometry&) = default;
};

struct Point3 {
  double x = 0, y = 0, z = 0;
};

/// The camera's position in the body frame for the given head angles.
Point3 camera_position(const HeadGeometry& g, const HeadAngles& head) noexcept;

/// A ball smaller than this is not a detection (the camera reports from 2 px): below it the
/// range from the size would be absurd (a denormal size gives an infinite range).
inline constexpr double kMinBallPx = 0.5;

/// True if every number a seen object carries is finite, a seen ball is at least
/// kMinBallPx and a seen goal's width is non-negative.
bool is_valid(const VisionFrame& v) noexcept;

/// A camera-frame direction in the body frame, through the head chain.
Direction camera_to_body(const HeadAngles& head, const Direction& in_camera) noexcept;

/// The body-frame point a sighting stands for: `depth_m` along the optical axis (a pinhole's
/// depth from the object's apparent size: focal x size / pixels), so that far along its ray
/// from the camera at `camera` (camera_position at `head`). `in_body`, if given, gets the
/// ray's body-frame direction (camera_to_body).
Point3 sighting_point(const Point3& camera, const HeadAngles& head, const Direction& in_camera,
                      double depth_m, Direction* in_body = nullptr) noexcept;

/// Body-frame bearing of a point on the horizon (body elevation 0) that the camera sees at
/// `bearing_rad` (the goal, whose elevation vision_t does not report).
double horizon_bearing_to_body(const HeadAngles& head, double bearing_rad) noexcept;

/// Tilt and pan (nod as given) that put a body-frame direction on the camera's axis; a
/// direction behind (x < 0) gets the pan turned a quarter turn to its side.
HeadAngles point_head(const Direction& in_body, double nod_rad) noexcept;

}  // namespace quadfuzz::behaviors
