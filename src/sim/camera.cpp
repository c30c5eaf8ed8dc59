#include "quadfuzz/sim/camera.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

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

// Does the segment a -> b pass through the vertical cylinder at c (standing on the ground)?
bool through_cylinder(const Vec3& a, const Vec3& b, const Eigen::Vector2d& c, double radius,
                      double height) {
  const Eigen::Vector2d a2 = a.head<2>(), d2 = (b - a).head<2>();
  const double len2 = d2.squaredNorm();
  if (len2 <= 0) return false;
  const double t = std::clamp((c - a2).dot(d2) / len2, 0.0, 1.0);
  const double z = a.z() + t * (b.z() - a.z());
  return (a2 + t * d2 - c).norm() < radius && z >= 0 && z <= height;
}

// Does the segment a -> b pass through another robot?
bool hidden_by_robot(const Vec3& a, const Vec3& b, std::span<const RobotObstacle> robots) {
  for (const RobotObstacle& r : robots)
    if (through_cylinder(a, b, {r.x_m, r.y_m}, r.radius_m, r.height_m)) return true;
  return false;
}

// A goal post's axis (side +1 the goal at +x, -1 the one at -x; py its y), m.
Eigen::Vector2d post_axis(const FieldSpec& f, double side, double py) {
  return {side * (f.length_m / 2 + f.post_radius_m), py};
}

// Does the segment a -> b pass through a goal post (both goals) or another robot?
bool blocked(const Vec3& a, const Vec3& b, const FieldSpec& f,
             std::span<const RobotObstacle> robots) {
  for (double side : {-1.0, 1.0})
    for (double py : {-f.goal_width_m / 2, f.goal_width_m / 2})
      if (through_cylinder(a, b, post_axis(f, side, py), f.post_radius_m, f.goal_height_m))
        return true;
  return hidden_by_robot(a, b, robots);
}

// The other robots in view, nearest first (at most VisionReading::kMaxRobots), each seen
// unless another one hides its centre.
void add_robots(const CameraSpec& cam, const Pose& camera, const FieldSpec& field,
                std::span<const RobotObstacle> robots, VisionReading& r) {
  std::array<std::pair<double, size_t>, 16> order{};
  size_t n = 0;
  for (size_t i = 0; i < robots.size() && n < order.size(); ++i) {
    const RobotObstacle& o = robots[i];
    const Vec3 centre(o.x_m, o.y_m, o.height_m / 2);
    const Direction d = direction(camera, centre);
    if (in_view(cam, d)) order[n++] = {d.distance, i};
  }
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
  for (size_t k = 0; k < n && r.num_robots < VisionReading::kMaxRobots; ++k) {
    const RobotObstacle& o = robots[order[k].second];
    const Vec3 centre(o.x_m, o.y_m, o.height_m / 2);
    // Its own cylinder does not hide it: only the others and the posts.
    bool hidden = false;
    for (size_t j = 0; j < robots.size() && !hidden; ++j)
      if (j != order[k].second)
        hidden = through_cylinder(camera.translation(), centre, {robots[j].x_m, robots[j].y_m},
                                  robots[j].radius_m, robots[j].height_m);
    if (hidden || blocked(camera.translation(), centre, field, {})) continue;
    const Direction d = direction(camera, centre);
    const Vec3 c = camera.inverse() * centre;
    r.robots[static_cast<size_t>(r.num_robots++)] = {o.team, d.bearing, d.elevation,
                                                     cam.focal_px * 2 * o.radius_m / c.x()};
  }
}

// Where the camera-frame ray (bearing b, elevation e) meets the ground, if it points below
// the horizon.
std::optional<Vec3> ground_hit(const Pose& cam, double b, double e) {
  const Vec3 d =
      cam.linear() * Vec3(std::cos(e) * std::cos(b), std::cos(e) * std::sin(b), std::sin(e));
  if (d.z() >= -1e-9) return std::nullopt;
  return Vec3(cam.translation() - cam.translation().z() / d.z() * d);
}

double ground_range(const Pose& cam, const Vec3& p) {
  return (p - cam.translation()).head<2>().norm();
}

// Where the ground segment a -> b crosses the segment s (at most once), as a share of a -> b.
std::optional<double> crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const LineSegment& s) {
  const Eigen::Vector2d p(s.x0, s.y0), q(s.x1, s.y1), r = b - a, u = q - p;
  const double den = r.x() * u.y() - r.y() * u.x();
  if (std::fabs(den) < 1e-12) return std::nullopt;
  const Eigen::Vector2d w = p - a;
  const double t = (w.x() * u.y() - w.y() * u.x()) / den, v = (w.x() * r.y() - w.y() * r.x()) / den;
  if (t < 0 || t > 1 || v < 0 || v > 1) return std::nullopt;
  return t;
}

// The white lines' points: per scan column, the ground trace the column sees (a straight
// segment: the column's rays lie in one plane through the camera), crossed with every line
// and the centre circle; a crossing counts while the line is min_line_px thick along the
// column, in view and hidden by no post or robot. The nearest two per column, nearer first.
void add_line_points(const CameraSpec& cam, const Pose& camera, const FieldSpec& field,
                     std::span<const RobotObstacle> robots, VisionReading& r) {
  const int columns = std::clamp(cam.line_columns, 0, CameraSpec::kMaxLineColumns);
  const auto segments = field.line_segments();
  for (int k = 0; k < columns; ++k) {
    const double b = (-0.5 + (k + 0.5) / columns) * cam.hfov_rad;
    const auto near = ground_hit(camera, b, -cam.vfov_rad / 2);
    if (!near || ground_range(camera, *near) > cam.max_line_range_m) continue;
    // The far end: the top of the column, or where the trace reaches the range limit.
    double lo = -cam.vfov_rad / 2, hi = cam.vfov_rad / 2;
    auto far = ground_hit(camera, b, hi);
    if (!far || ground_range(camera, *far) > cam.max_line_range_m) {
      for (int it = 0; it < 40; ++it) {
        const double mid = (lo + hi) / 2;
        const auto g = ground_hit(camera, b, mid);
        if (g && ground_range(camera, *g) <= cam.max_line_range_m)
          lo = mid;
        else
          hi = mid;
      }
      far = ground_hit(camera, b, lo);
    }
    if (!far) continue;
    const Eigen::Vector2d a = near->head<2>(), e = far->head<2>(), t = e - a;
    const double len = t.norm();
    if (len < 1e-6) continue;
    const Eigen::Vector2d along = t / len;
    // (share of the trace, tangent): every segment and both of the circle's crossings.
    std::array<std::pair<double, Eigen::Vector2d>, FieldSpec::kNumLineSegments + 2> hits{};
    int n = 0;
    for (const LineSegment& s : segments)
      if (const auto c = crossing(a, e, s); c)
        hits[static_cast<size_t>(n++)] = {*c,
                                          Eigen::Vector2d(s.x1 - s.x0, s.y1 - s.y0).normalized()};
    // The centre circle: |a + t s| = radius.
    const double rc = field.centre_circle_radius_m, qa = t.squaredNorm(), qb = 2 * a.dot(t),
                 qc = a.squaredNorm() - rc * rc, disc = qb * qb - 4 * qa * qc;
    if (rc > 0 && disc > 0)
      for (double sign : {-1.0, 1.0}) {
        const double s = (-qb + sign * std::sqrt(disc)) / (2 * qa);
        if (s >= 0 && s <= 1) {
          const Eigen::Vector2d p = a + s * t;
          hits[static_cast<size_t>(n++)] = {s, Eigen::Vector2d(-p.y(), p.x()).normalized()};
        }
      }
    for (int i = 1; i < n; ++i)  // nearest first (a few hits: insertion)
      for (int j = i;
           j > 0 && hits[static_cast<size_t>(j)].first < hits[static_cast<size_t>(j - 1)].first;
           --j)
        std::swap(hits[static_cast<size_t>(j)], hits[static_cast<size_t>(j - 1)]);
    int kept = 0;
    for (int i = 0; i < n && kept < 2 && r.num_line_points < VisionReading::kMaxLinePoints; ++i) {
      const Eigen::Vector2d p = a + hits[static_cast<size_t>(i)].first * t;
      const Eigen::Vector2d& tangent = hits[static_cast<size_t>(i)].second;
      const double sin_cross = std::fabs(along.x() * tangent.y() - along.y() * tangent.x());
      if (sin_cross < 0.1) continue;  // the column runs along the line: no crossing to find
      // The painted strip's two edges along the column, and how far apart they look.
      const double half = field.line_width_m / 2 / sin_cross;
      const Direction d0 =
          direction(camera, Vec3(p.x() - half * along.x(), p.y() - half * along.y(), 0));
      const Direction d1 =
          direction(camera, Vec3(p.x() + half * along.x(), p.y() + half * along.y(), 0));
      const Vec3 g(p.x(), p.y(), 0);
      const Direction d = direction(camera, g);
      if (cam.focal_px * std::fabs(d1.elevation - d0.elevation) < cam.min_line_px ||
          !in_view(cam, d) || blocked(camera.translation(), g, field, robots))
        continue;
      r.line_points[static_cast<size_t>(r.num_line_points++)] = {d.bearing, d.elevation};
      ++kept;
    }
  }
}

// Noise and dropout on the first `n` of `sightings` (landmarks or robots: bearing,
// elevation, size), the kept ones moved to the front; a fixed count of numbers per slot and
// frame, seen or not. Returns how many were kept.
template <class Reading, size_t N>
int perturb(std::array<Reading, N>& sightings, int n, const CameraSpec& spec,
            std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int kept = 0;
  for (int i = 0; i < static_cast<int>(N); ++i) {
    const double drop = u01(rng), eb = n01(rng), ee = n01(rng), es = n01(rng);
    if (i >= n || drop < spec.landmark_dropout) continue;
    Reading l = sightings[static_cast<size_t>(i)];
    l.bearing_rad += spec.landmark_bearing_sigma_rad * eb;
    l.elevation_rad += spec.landmark_bearing_sigma_rad * ee;
    l.size_px = std::max(0.0, l.size_px * (1 + spec.landmark_px_sigma_rel * es));
    sightings[static_cast<size_t>(kept++)] = l;
  }
  return kept;
}

}  // namespace

VisionReading observe_exact(const CameraSpec& cam, const Pose& camera, const Vec3& ball,
                            double ball_radius_m, const FieldSpec& field,
                            std::span<const RobotObstacle> robots) {
  VisionReading r;
  const Direction db = direction(camera, ball);
  const double px = db.distance > 0 ? cam.focal_px * 2 * ball_radius_m / db.distance : 0;
  if (in_view(cam, db) && px >= cam.min_ball_px &&
      !blocked(camera.translation(), ball, field, robots)) {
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
  // The landmarks: both goals (the same view test as above), then the beacons.
  auto add = [&](LandmarkReading::Kind kind, Colour top, Colour bottom, const Direction& d,
                 double size_px) {
    if (r.num_landmarks >= VisionReading::kMaxLandmarks) return;
    r.landmarks[static_cast<size_t>(r.num_landmarks++)] = {kind,      top,         bottom,
                                                           d.bearing, d.elevation, size_px};
  };
  for (double side : {1.0, -1.0}) {
    const double x = side * field.length_m / 2;
    const Direction d = direction(camera, Vec3(x, 0, field.goal_height_m / 2));
    const Vec3 left = camera.inverse() * Vec3(x, field.goal_width_m / 2, field.goal_height_m / 2);
    const Vec3 right = camera.inverse() * Vec3(x, -field.goal_width_m / 2, field.goal_height_m / 2);
    if (in_view(cam, d) && left.x() > 0 && right.x() > 0) {
      const Colour c = side > 0 ? field.opponent_goal : field.own_goal;
      add(LandmarkReading::Kind::kGoal, c, c, d,
          cam.focal_px * std::fabs(left.y() / left.x() - right.y() / right.x()));
    }
  }
  for (const Beacon& b : field.beacons) {
    const Vec3 centre(b.x_m, b.y_m, field.beacon_base_m + field.beacon_band_m);
    const Direction d = direction(camera, centre);
    const Vec3 c = camera.inverse() * centre;
    const double size_px = c.x() > 0 ? cam.focal_px * 2 * field.beacon_band_m / c.x() : 0;
    if (in_view(cam, d) && size_px >= cam.min_landmark_px &&
        !blocked(camera.translation(), centre, field, robots))
      add(LandmarkReading::Kind::kBeacon, b.top, b.bottom, d, size_px);
  }
  // The goals' posts, last (a full frame drops them first), each seen from the pitch's side
  // of its goal line with its axis at half height in view and no robot in front of it. As
  // seen from the pitch facing a goal, its left post is the one on the robot's left.
  for (double side : {1.0, -1.0}) {
    if (!(side * camera.translation().x() < field.length_m / 2)) continue;
    const Colour c = side > 0 ? field.opponent_goal : field.own_goal;
    for (const bool left : {true, false}) {
      const Eigen::Vector2d axis =
          post_axis(field, side, (left ? side : -side) * field.goal_width_m / 2);
      const Vec3 centre(axis.x(), axis.y(), field.goal_height_m / 2);
      const Direction d = direction(camera, centre);
      const Vec3 q = camera.inverse() * centre;
      const double size_px = q.x() > 0 ? cam.focal_px * field.goal_height_m / q.x() : 0;
      if (in_view(cam, d) && size_px >= cam.min_landmark_px &&
          !hidden_by_robot(camera.translation(), centre, robots))
        add(left ? LandmarkReading::Kind::kPostLeft : LandmarkReading::Kind::kPostRight, c, c, d,
            size_px);
    }
  }
  add_robots(cam, camera, field, robots, r);
  add_line_points(cam, camera, field, robots, r);
  return r;
}

VisionReading Camera::observe(const Pose& camera, const Vec3& ball, double ball_radius_m,
                              const FieldSpec& field, int64_t utime,
                              std::span<const RobotObstacle> robots) {
  VisionReading r = observe_exact(spec_, camera, ball, ball_radius_m, field, robots);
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
  // The landmarks, from their own stream.
  int kept = perturb(r.landmarks, r.num_landmarks, spec_, landmark_rng_);
  const double false_one = u01(landmark_rng_), fb = u01(landmark_rng_), fe = u01(landmark_rng_),
               fs = u01(landmark_rng_), fc = u01(landmark_rng_);
  if (false_one < spec_.landmark_false_rate && kept < VisionReading::kMaxLandmarks) {
    // A false beacon: some pair of different colours, anywhere in the image, 3-40 px.
    static constexpr Colour kPairs[6][2] = {
        {Colour::kPink, Colour::kYellow},    {Colour::kPink, Colour::kSkyBlue},
        {Colour::kYellow, Colour::kPink},    {Colour::kSkyBlue, Colour::kPink},
        {Colour::kYellow, Colour::kSkyBlue}, {Colour::kSkyBlue, Colour::kYellow}};
    const auto& pair = kPairs[std::min(5, static_cast<int>(fc * 6))];
    r.landmarks[static_cast<size_t>(kept++)] = {
        LandmarkReading::Kind::kBeacon, pair[0],    pair[1], (fb - 0.5) * spec_.hfov_rad,
        (fe - 0.5) * spec_.vfov_rad,    3 + 37 * fs};
  }
  for (int i = kept; i < VisionReading::kMaxLandmarks; ++i)
    r.landmarks[static_cast<size_t>(i)] = {};
  r.num_landmarks = kept;
  // The other robots (a match only: a single robot's frames draw nothing here), with the
  // landmarks' noise and dropout.
  if (!robots.empty()) {
    const int seen = perturb(r.robots, r.num_robots, spec_, robot_rng_);
    for (int i = seen; i < VisionReading::kMaxRobots; ++i)
      r.robots[static_cast<size_t>(i)] = {};
    r.num_robots = seen;
  }
  // The field lines' points, from their own stream: noise, dropouts, and the odd false one
  // (nothing drawn with the lines off).
  if (spec_.line_columns <= 0) return r;
  int lines = 0;
  for (int i = 0; i < VisionReading::kMaxLinePoints; ++i) {
    const double drop = u01(line_rng_), eb = n01(line_rng_), ee = n01(line_rng_);
    if (i >= r.num_line_points || drop < spec_.line_dropout) continue;
    LinePointReading p = r.line_points[static_cast<size_t>(i)];
    p.bearing_rad += spec_.line_sigma_rad * eb;
    p.elevation_rad += spec_.line_sigma_rad * ee;
    r.line_points[static_cast<size_t>(lines++)] = p;
  }
  const double false_line = u01(line_rng_), lb = u01(line_rng_), le = u01(line_rng_);
  if (false_line < spec_.line_false_rate && lines < VisionReading::kMaxLinePoints)
    r.line_points[static_cast<size_t>(lines++)] = {(lb - 0.5) * spec_.hfov_rad,
                                                   -le * spec_.vfov_rad / 2};
  for (int i = lines; i < VisionReading::kMaxLinePoints; ++i)
    r.line_points[static_cast<size_t>(i)] = {};
  r.num_line_points = lines;
  return r;
}

}  // namespace quadfuzz::sim
