#include "quadfuzz/sim/camera.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::sim {
namespace {

struct Direction {
  double bearing, elevation, distance;
  bool in_front;
};

Direction direction(const Pose& cam, const Vec3& p) {
  const Vec3 v = cam.inverse() * p;
  return {std::atan2(v.y(), v.x()), std::atan2(v.z(), std::hypot(v.x(), v.y())), v.norm(),
          v.x() > 0};
}

bool in_view(const CameraSpec& c, const Direction& d) {
  return d.in_front && std::fabs(d.bearing) <= c.hfov_rad / 2 &&
         std::fabs(d.elevation) <= c.vfov_rad / 2;
}

// Does the segment a -> b pass through a goal post (vertical cylinder, both goals)?
bool blocked_by_posts(const Vec3& a, const Vec3& b, const FieldSpec& f) {
  for (double side : {-1.0, 1.0}) {
    for (double py : {-f.goal_width_m / 2, f.goal_width_m / 2}) {
      const Eigen::Vector2d c(side * (f.length_m / 2 + f.post_radius_m), py);
      const Eigen::Vector2d a2 = a.head<2>(), d2 = (b - a).head<2>();
      const double len2 = d2.squaredNorm();
      if (len2 <= 0) continue;
      const double t = std::clamp((c - a2).dot(d2) / len2, 0.0, 1.0);
      const double z = a.z() + t * (b.z() - a.z());
      if ((a2 + t * d2 - c).norm() < f.post_radius_m && z >= 0 && z <= f.goal_height_m) return true;
    }
  }
  return false;
}

}  // namespace

VisionReading observe_exact(const CameraSpec& cam, const Pose& camera, const Vec3& ball,
                            double ball_radius_m, const FieldSpec& field) {
  VisionReading r;
  const Direction db = direction(camera, ball);
  const double px = db.distance > 0 ? cam.focal_px * 2 * ball_radius_m / db.distance : 0;
  if (in_view(cam, db) && px >= cam.min_ball_px &&
      !blocked_by_posts(camera.translation(), ball, field)) {
    r.ball_seen = true;
    r.ball_px = px;
    r.ball_bearing_rad = db.bearing;
    r.ball_elevation_rad = db.elevation;
  }
  // The opponent goal: its centre must be in view; its width from the two posts.
  const double gx = field.length_m / 2;
  const Direction dg = direction(camera, Vec3(gx, 0, field.goal_height_m / 2));
  if (in_view(cam, dg)) {
    const Vec3 left = camera.inverse() * Vec3(gx, field.goal_width_m / 2, field.goal_height_m / 2);
    const Vec3 right =
        camera.inverse() * Vec3(gx, -field.goal_width_m / 2, field.goal_height_m / 2);
    if (left.x() > 0 && right.x() > 0) {
      r.goal_seen = true;
      r.goal_bearing_rad = dg.bearing;
      r.goal_width_px = cam.focal_px * std::fabs(left.y() / left.x() - right.y() / right.x());
    }
  }
  return r;
}

VisionReading Camera::observe(const Pose& camera, const Vec3& ball, double ball_radius_m,
                              const FieldSpec& field, int64_t utime) {
  VisionReading r = observe_exact(spec_, camera, ball, ball_radius_m, field);
  r.utime = utime;
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Draw every random number every frame, seen or not, so that one reading's visibility
  // does not shift the noise of the others (runs stay comparable across changes).
  const double e_px = n01(rng_), e_b = n01(rng_), e_e = n01(rng_), e_g = n01(rng_);
  const double drop_ball = u01(rng_), drop_goal = u01(rng_);
  if (r.ball_seen) {
    if (drop_ball < spec_.ball_dropout) {
      r.ball_seen = false;
    } else {
      r.ball_px = std::max(0.0, r.ball_px * (1.0 + spec_.ball_px_sigma_rel * e_px));
      r.ball_bearing_rad += spec_.bearing_sigma_rad * e_b;
      r.ball_elevation_rad += spec_.bearing_sigma_rad * e_e;
    }
  }
  if (r.goal_seen) {
    if (drop_goal < spec_.goal_dropout)
      r.goal_seen = false;
    else
      r.goal_bearing_rad += spec_.goal_bearing_sigma_rad * e_g;
  }
  if (!r.ball_seen) r.ball_px = r.ball_bearing_rad = r.ball_elevation_rad = 0;
  if (!r.goal_seen) r.goal_bearing_rad = r.goal_width_px = 0;
  return r;
}

}  // namespace quadfuzz::sim
