#include "quadfuzz/behaviors/localiser.hpp"

#include <array>
#include <cmath>

namespace quadfuzz::behaviors {

namespace {

// The filter's table of distances to the lines is built only where it will be used.
localisation::FilterParams filter_params(const LocaliserParams& p) noexcept {
  localisation::FilterParams f = p.filter;
  f.lines = f.lines && p.lines && p.enabled;
  return f;
}

}  // namespace

Localiser::Localiser(const LocaliserParams& p, const HeadGeometry& head, double focal_px) noexcept
    : p_(p), head_(head), focal_px_(focal_px), filter_(p.field, filter_params(p)) {}

bool Localiser::on_ground(const HeadAngles& head, const Direction& in_camera,
                          localisation::LinePoint& out) const noexcept {
  // The ray from the camera in the body frame, turned by the body's tilt into a frame level
  // with the ground whose origin is on the ground below the body's centre.
  const Direction d = camera_to_body(head, in_camera);
  const Point3 c = camera_position(head_, head);
  const double ce = std::cos(d.elevation_rad);
  const double vx = ce * std::cos(d.bearing_rad), vy = ce * std::sin(d.bearing_rad),
               vz = std::sin(d.elevation_rad);
  const double ct = std::cos(p_.body_tilt_rad), st = std::sin(p_.body_tilt_rad);
  const double gx = ct * vx + st * vz, gz = -st * vx + ct * vz;
  const double cx = ct * c.x + st * c.z, cz = -st * c.x + ct * c.z + p_.body_height_m;
  if (!(gz < -0.02) || !(cz > 0)) return false;  // at or above the horizon
  const double s = cz / -gz;
  const double x = cx + s * gx, y = c.y + s * vy;
  if (!(std::hypot(x, y) <= p_.max_line_range_m)) return false;
  out = {static_cast<float>(x), static_cast<float>(y)};
  return true;
}

void Localiser::move(const Odometry& o) noexcept {
  if (!p_.enabled || !std::isfinite(o.dx_m) || !std::isfinite(o.dy_m) ||
      !std::isfinite(o.dtheta_rad))
    return;
  Odometry body = o;
  body.dtheta_rad += p_.turn_per_sideways_rad_m * o.dy_m;
  pending_ = followed_by(pending_, body);
}

void Localiser::reset_to(double x_m, double y_m, double heading_rad, double sigma_m,
                         double sigma_rad) noexcept {
  pending_ = {};
  estimate_fresh_ = false;
  filter_.reset_to(static_cast<float>(x_m), static_cast<float>(y_m),
                   static_cast<float>(heading_rad), static_cast<float>(sigma_m),
                   static_cast<float>(sigma_rad));
}

void Localiser::observe(const VisionFrame& v) noexcept {
  if (!p_.enabled) return;
  estimate_fresh_ = false;
  filter_.predict(static_cast<float>(pending_.dx_m), static_cast<float>(pending_.dy_m),
                  static_cast<float>(pending_.dtheta_rad));
  pending_ = {};
  std::array<localisation::Observation, VisionFrame::kMaxLandmarks> obs;
  int n = 0;
  bool beacon = false;
  const Point3 cam = camera_position(head_, v.head);
  // Every sighting of a frame whose head angles are not finite is refused.
  const bool head_ok = std::isfinite(v.head.tilt_rad) && std::isfinite(v.head.pan_rad) &&
                       std::isfinite(v.head.nod_rad);
  for (int i = 0; i < v.num_landmarks && i < VisionFrame::kMaxLandmarks; ++i) {
    const LandmarkSighting& s = v.landmarks[static_cast<size_t>(i)];
    if (is_post(static_cast<localisation::LandmarkKind>(s.kind)) && !p_.goal_posts)
      continue;  // told not to use posts
    const bool colours_ok = s.top >= 0 && s.top < localisation::kNumColours && s.bottom >= 0 &&
                            s.bottom < localisation::kNumColours;
    const int index = colours_ok && s.kind >= 0 && s.kind <= 3
                          ? p_.field.find(static_cast<localisation::LandmarkKind>(s.kind),
                                          static_cast<localisation::Colour>(s.top),
                                          static_cast<localisation::Colour>(s.bottom))
                          : -1;
    if (index < 0 || !std::isfinite(s.direction.bearing_rad) ||
        !std::isfinite(s.direction.elevation_rad) || !std::isfinite(s.size_px) ||
        !(s.size_px > 0) || !head_ok) {
      ++counts_.rejected;
      continue;
    }
    const localisation::Landmark& l = p_.field.landmarks[static_cast<size_t>(index)];
    // The point in the body frame at the range its size gives, its bearing and ground range
    // from the body centre.
    Direction d;
    const Point3 q = sighting_point(cam, v.head, s.direction, focal_px_ * l.size_m / s.size_px, &d);
    const double px = q.x, py = q.y;
    // Beacons and posts by their height, which a view from the side does not shrink; goals
    // only when told (their width does shrink).
    const bool ranged = l.kind != localisation::LandmarkKind::kGoal || p_.goal_ranges;
    beacon = beacon || l.kind == localisation::LandmarkKind::kBeacon;
    const double bearing = ranged ? std::atan2(py, px) : d.bearing_rad;
    obs[static_cast<size_t>(n++)] = {index, static_cast<float>(bearing),
                                     ranged ? static_cast<float>(std::hypot(px, py)) : 0.0f};
  }
  std::array<localisation::LinePoint, VisionFrame::kMaxLinePoints> lines;
  int k = 0;
  for (int i = 0; p_.lines && i < v.num_line_points && i < VisionFrame::kMaxLinePoints; ++i) {
    const Direction& d = v.line_points[static_cast<size_t>(i)];
    if (!head_ok || !std::isfinite(d.bearing_rad) || !std::isfinite(d.elevation_rad)) {
      ++counts_.rejected;
      continue;
    }
    if (on_ground(v.head, d, lines[static_cast<size_t>(k)])) ++k;
  }
  counts_.line_points += k;
  if (n == 0 && k == 0) return;
  ++counts_.frames;
  if (beacon) ++counts_.beacon_frames;
  counts_.used += filter_.update(obs.data(), n, lines.data(), k);
}

localisation::PoseEstimate Localiser::pose() const noexcept {
  if (!estimate_fresh_) {
    estimate_ = filter_.estimate();
    estimate_fresh_ = true;
  }
  localisation::PoseEstimate e = estimate_;
  const double c = std::cos(e.heading_rad), s = std::sin(e.heading_rad);
  e.x_m += static_cast<float>(c * pending_.dx_m - s * pending_.dy_m);
  e.y_m += static_cast<float>(s * pending_.dx_m + c * pending_.dy_m);
  e.heading_rad = static_cast<float>(std::remainder(e.heading_rad + pending_.dtheta_rad, 2 * M_PI));
  return e;
}

}  // namespace quadfuzz::behaviors
