#include "quadfuzz/behaviors/perception.hpp"

#include <cmath>

namespace quadfuzz::behaviors {
namespace {

struct V3 {
  double x, y, z;
};

// Rotation about -y by a (positive a turns +x up toward +z).
V3 rot_up(const V3& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.z, v.y, s * v.x + c * v.z};
}
V3 rot_z(const V3& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}
V3 unit(const Direction& d) {
  const double ce = std::cos(d.elevation_rad);
  return {ce * std::cos(d.bearing_rad), ce * std::sin(d.bearing_rad), std::sin(d.elevation_rad)};
}
Direction to_direction(const V3& v) {
  return {std::atan2(v.y, v.x), std::atan2(v.z, std::hypot(v.x, v.y))};
}
bool finite(double x) {
  return std::isfinite(x);
}

}  // namespace

Odometry odometry_over(const gait::BodyVelocity& v, double dt_s) noexcept {
  const double dth = v.yaw_rad_s * dt_s;
  const double c = std::cos(dth / 2), s = std::sin(dth / 2);
  return {(c * v.vx_m_s - s * v.vy_m_s) * dt_s, (s * v.vx_m_s + c * v.vy_m_s) * dt_s, dth};
}

Odometry followed_by(const Odometry& first, const Odometry& then) noexcept {
  const double c = std::cos(first.dtheta_rad), s = std::sin(first.dtheta_rad);
  return {first.dx_m + c * then.dx_m - s * then.dy_m, first.dy_m + s * then.dx_m + c * then.dy_m,
          first.dtheta_rad + then.dtheta_rad};
}

bool is_valid(const VisionFrame& v) noexcept {
  if (!finite(v.head.tilt_rad) || !finite(v.head.pan_rad) || !finite(v.head.nod_rad)) return false;
  if (v.ball_seen && (!finite(v.ball_px) || v.ball_px < kMinBallPx || !finite(v.ball.bearing_rad) ||
                      !finite(v.ball.elevation_rad)))
    return false;
  if (v.goal_seen &&
      (!finite(v.goal_bearing_rad) || !finite(v.goal_width_px) || v.goal_width_px < 0))
    return false;
  return true;
}

Direction camera_to_body(const HeadAngles& h, const Direction& in_camera) noexcept {
  return to_direction(rot_up(rot_z(rot_up(unit(in_camera), h.nod_rad), h.pan_rad), h.tilt_rad));
}

Point3 sighting_point(const Point3& camera, const HeadAngles& head, const Direction& in_camera,
                      double depth_m, Direction* in_body) noexcept {
  const double along =
      depth_m / (std::cos(in_camera.bearing_rad) * std::cos(in_camera.elevation_rad));
  const Direction d = camera_to_body(head, in_camera);
  if (in_body) *in_body = d;
  const double ce = std::cos(d.elevation_rad);
  return {camera.x + along * ce * std::cos(d.bearing_rad),
          camera.y + along * ce * std::sin(d.bearing_rad),
          camera.z + along * std::sin(d.elevation_rad)};
}

double horizon_bearing_to_body(const HeadAngles& h, double bearing_rad) noexcept {
  // The camera elevation e whose body elevation is 0, in closed form: with the chain's
  // rotation R, the body z of (cos e cos b, cos e sin b, sin e) is
  //   cos e (R31 cos b + R32 sin b) + sin e R33 = 0,
  // so tan e = -(R31 cos b + R32 sin b) / R33 (the root in front: |e| < pi / 2).
  const V3 r1 = rot_up(rot_z(rot_up({1, 0, 0}, h.nod_rad), h.pan_rad), h.tilt_rad);
  const V3 r2 = rot_up(rot_z(rot_up({0, 1, 0}, h.nod_rad), h.pan_rad), h.tilt_rad);
  const V3 r3 = rot_up(rot_z(rot_up({0, 0, 1}, h.nod_rad), h.pan_rad), h.tilt_rad);
  const double cb = std::cos(bearing_rad), sb = std::sin(bearing_rad);
  const double num = -(r1.z * cb + r2.z * sb);
  const double e = r3.z != 0 ? std::atan(num / r3.z) : (num >= 0 ? M_PI / 2 : -M_PI / 2);
  const double ce = std::cos(e), se = std::sin(e);
  const V3 d{ce * cb, ce * sb, se};  // in the camera frame; R d in the body frame
  return std::atan2(r1.y * d.x + r2.y * d.y + r3.y * d.z, r1.x * d.x + r2.x * d.y + r3.x * d.z);
}

Point3 camera_position(const HeadGeometry& g, const HeadAngles& h) noexcept {
  const V3 in_head = rot_up({g.camera_x_m, 0, g.camera_z_m}, h.nod_rad);
  const V3 in_neck = rot_z(in_head, h.pan_rad);
  const V3 p = rot_up({in_neck.x, in_neck.y, in_neck.z + g.pan_z_m}, h.tilt_rad);
  return {g.neck_x_m + p.x, p.y, g.neck_z_m + p.z};
}

HeadAngles point_head(const Direction& d, double nod_rad) noexcept {
  // With nod n the camera axis in the pan frame is (cos n, 0, sin n); pan turns it about z
  // and tilt about -y. Solve pan from the lateral component, then tilt in the x-z plane.
  const V3 u = unit(d);
  if (u.x < 0) {
    // Behind the head's reach (pan turns +-90 deg at most in this solution): look fully to
    // that side, at the target's elevation.
    const double pan = u.y >= 0 ? M_PI / 2 : -M_PI / 2;
    return {std::atan2(u.z, std::hypot(u.x, u.y)) - nod_rad, pan, nod_rad};
  }
  const double cn = std::cos(nod_rad);
  const double sp = std::fmax(-1.0, std::fmin(1.0, u.y / cn));
  const double pan = std::asin(sp);
  // Axis after nod and pan, before tilt: (cos n cos p, cos n sin p, sin n); tilt rotates its
  // (x, z) = (cos n cos p, sin n) onto u's (x, z).
  const double tilt = std::atan2(u.z, u.x) - std::atan2(std::sin(nod_rad), cn * std::cos(pan));
  return {tilt, pan, nod_rad};
}

}  // namespace quadfuzz::behaviors
