// The camera model: pinhole pixel sizes, bearings, field of view, occlusion by the goal
// frame, and noise statistics that match their parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "quadfuzz/sim/camera.hpp"

namespace quadfuzz::sim {
namespace {

constexpr double kR = 0.042;  // ball radius, m

// A camera at height 0.2 m at (x, y) looking along heading yaw, level.
Pose camera_at(double x, double y, double yaw) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  p.translation() = Vec3(x, y, 0.2);
  return p;
}

TEST(Camera, PixelDiameterFollowsThePinholeModel) {
  const CameraSpec c;
  const FieldSpec f;
  for (double d : {0.3, 1.0, 2.0, 5.4}) {
    const VisionReading r = observe_exact(c, camera_at(0, 0, 0), Vec3(d, 0, 0.2), kR, f);
    ASSERT_TRUE(r.ball_seen) << d;
    EXPECT_NEAR(r.ball_px, c.focal_px * 2 * kR / d, 1e-12) << d;
    EXPECT_NEAR(r.ball_bearing_rad, 0, 1e-12);
  }
  // docs/architecture.md §7's figures: about 54 px at 0.3 m, 16 at 1 m, 3 at 5.4 m.
  EXPECT_NEAR(observe_exact(c, camera_at(0, 0, 0), Vec3(0.3, 0, 0.2), kR, f).ball_px, 54, 0.5);
  EXPECT_NEAR(observe_exact(c, camera_at(0, 0, 0), Vec3(1.0, 0, 0.2), kR, f).ball_px, 16, 0.5);
  EXPECT_NEAR(observe_exact(c, camera_at(0, 0, 0), Vec3(5.4, 0, 0.2), kR, f).ball_px, 3, 0.5);
}

TEST(Camera, BearingsAreInTheHeadFramePositiveLeftAndUp) {
  const CameraSpec c;
  const FieldSpec f;
  const Pose cam = camera_at(1.0, -0.5, 0.3);
  // A ball 1 m ahead and 0.2 m to the camera's left, 0.1 m below it.
  const Vec3 ball = cam * Vec3(1.0, 0.2, -0.1);
  const VisionReading r = observe_exact(c, cam, ball, kR, f);
  ASSERT_TRUE(r.ball_seen);
  EXPECT_NEAR(r.ball_bearing_rad, std::atan2(0.2, 1.0), 1e-12);
  EXPECT_NEAR(r.ball_elevation_rad, std::atan2(-0.1, std::hypot(1.0, 0.2)), 1e-12);
}

TEST(Camera, OutOfViewIsNotSeen) {
  const CameraSpec c;
  const FieldSpec f;
  const Pose cam = camera_at(0, 0, 0);
  EXPECT_FALSE(observe_exact(c, cam, Vec3(-1, 0, 0.2), kR, f).ball_seen);  // behind
  const double edge = std::tan(c.hfov_rad / 2);
  EXPECT_TRUE(observe_exact(c, cam, Vec3(1, 0.98 * edge, 0.2), kR, f).ball_seen);
  EXPECT_FALSE(observe_exact(c, cam, Vec3(1, 1.02 * edge, 0.2), kR, f).ball_seen);  // beside
  EXPECT_FALSE(observe_exact(c, cam, Vec3(1, 0, 0.2 - 1.02 * std::tan(c.vfov_rad / 2)), kR, f)
                   .ball_seen);                                           // below
  EXPECT_FALSE(observe_exact(c, cam, Vec3(9, 0, 0.2), kR, f).ball_seen);  // too small (< 2 px)
}

TEST(Camera, TheGoalFrameOccludesTheBall) {
  const CameraSpec c;
  const FieldSpec f;
  const double px = f.length_m / 2 + f.post_radius_m, py = f.goal_width_m / 2;
  // Camera in front of the left post, ball straight behind the post.
  const Pose cam = camera_at(px - 1.0, py, 0);
  EXPECT_FALSE(observe_exact(c, cam, Vec3(px + 0.3, py, 0.04), kR, f).ball_seen);
  EXPECT_TRUE(observe_exact(c, cam, Vec3(px + 0.3, py - 0.2, 0.04), kR, f).ball_seen);
}

TEST(Camera, TheGoalIsSeenWithItsWidth) {
  const CameraSpec c;
  const FieldSpec f;
  const VisionReading r = observe_exact(c, camera_at(0, 0, 0), Vec3(0.5, 3, 0), kR, f);
  ASSERT_TRUE(r.goal_seen);
  EXPECT_NEAR(r.goal_bearing_rad, std::atan2(0, f.length_m / 2), 1e-9);
  EXPECT_NEAR(r.goal_width_px, c.focal_px * f.goal_width_m / (f.length_m / 2), 1e-9);
  EXPECT_FALSE(observe_exact(c, camera_at(0, 0, M_PI), Vec3(0.5, 3, 0), kR, f).goal_seen);
}

TEST(Camera, NoiseAndDropoutsMatchTheirParameters) {
  CameraSpec spec;
  spec.ball_px_sigma_rel = 0.08;
  spec.bearing_sigma_rad = 0.02;
  spec.ball_dropout = 0.1;
  Camera cam(spec, 42);
  const FieldSpec f;
  const Pose pose = camera_at(0, 0, 0);
  const Vec3 ball(1.0, 0, 0.2);
  const double px0 = observe_exact(spec, pose, ball, kR, f).ball_px;
  const int n = 40000;
  int seen = 0;
  double s_rel = 0, s_rel2 = 0, s_b = 0, s_b2 = 0;
  for (int k = 0; k < n; ++k) {
    const VisionReading r = cam.observe(pose, ball, kR, f, cam.frame_utime(k));
    if (!r.ball_seen) continue;
    ++seen;
    const double rel = r.ball_px / px0 - 1;
    s_rel += rel;
    s_rel2 += rel * rel;
    s_b += r.ball_bearing_rad;
    s_b2 += r.ball_bearing_rad * r.ball_bearing_rad;
  }
  const double p_drop = 1.0 - static_cast<double>(seen) / n;
  // Within 4 standard errors of the parameters.
  EXPECT_NEAR(p_drop, spec.ball_dropout, 4 * std::sqrt(0.1 * 0.9 / n));
  const double mean_rel = s_rel / seen, sd_rel = std::sqrt(s_rel2 / seen - mean_rel * mean_rel);
  EXPECT_NEAR(mean_rel, 0, 4 * spec.ball_px_sigma_rel / std::sqrt(seen));
  EXPECT_NEAR(sd_rel, spec.ball_px_sigma_rel, 4 * spec.ball_px_sigma_rel / std::sqrt(2.0 * seen));
  const double mean_b = s_b / seen, sd_b = std::sqrt(s_b2 / seen - mean_b * mean_b);
  EXPECT_NEAR(mean_b, 0, 4 * spec.bearing_sigma_rad / std::sqrt(seen));
  EXPECT_NEAR(sd_b, spec.bearing_sigma_rad, 4 * spec.bearing_sigma_rad / std::sqrt(2.0 * seen));
  EXPECT_EQ(cam.frame_utime(30), 1'000'000);
  EXPECT_EQ(cam.frame_utime(1), 33'333);
}

const LandmarkReading* find(const VisionReading& r, LandmarkReading::Kind kind, Colour top) {
  for (int i = 0; i < r.num_landmarks; ++i)
    if (r.landmarks[static_cast<size_t>(i)].kind == kind &&
        r.landmarks[static_cast<size_t>(i)].top == top)
      return &r.landmarks[static_cast<size_t>(i)];
  return nullptr;
}

TEST(Camera, SeesTheBeaconsAndBothGoalsByThePinholeModel) {
  const CameraSpec c;
  const FieldSpec f;
  ASSERT_EQ(f.beacons.size(), 4u);
  // Facing the sky-blue goal from the centre spot: that goal, 2.7 m off, 0.8 m wide, and
  // its two posts.
  const VisionReading g = observe_exact(c, camera_at(0, 0, 0), Vec3(9, 9, 0), kR, f);
  ASSERT_EQ(g.num_landmarks, 3);
  const LandmarkReading& goal = g.landmarks[0];
  EXPECT_EQ(goal.kind, LandmarkReading::Kind::kGoal);
  EXPECT_EQ(goal.top, Colour::kSkyBlue);
  EXPECT_NEAR(goal.bearing_rad, 0, 1e-12);
  EXPECT_NEAR(goal.size_px, 192 * 0.8 / 2.7, 0.5);
  // The posts' axes 20 mm behind the line, 0.4 m either side, at half their 0.3 m height
  // (the camera 0.2 m up); the left one as seen from the pitch is the one at +y, ranged by
  // its height.
  for (const auto& [kind, y] : {std::pair{LandmarkReading::Kind::kPostLeft, 0.4},
                                std::pair{LandmarkReading::Kind::kPostRight, -0.4}}) {
    const LandmarkReading* post = find(g, kind, Colour::kSkyBlue);
    ASSERT_NE(post, nullptr);
    EXPECT_EQ(post->bottom, Colour::kSkyBlue);
    EXPECT_NEAR(post->bearing_rad, std::atan2(y, 2.72), 1e-12);
    EXPECT_NEAR(post->elevation_rad, std::atan2(0.15 - 0.2, std::hypot(2.72, y)), 1e-12);
    EXPECT_NEAR(post->size_px, 192 * 0.3 / 2.72, 1e-9);
  }
  // A robot on the line of sight hides the left post (and not the right); from behind the
  // goal line (inside the goal, looking out) that goal's posts are not seen.
  const RobotObstacle in_front[] = {{2.3, 2.3 * 0.4 / 2.72, 0, 0.1, 0.28}};
  const VisionReading hidden = observe_exact(c, camera_at(0, 0, 0), Vec3(9, 9, 0), kR, f, in_front);
  EXPECT_EQ(find(hidden, LandmarkReading::Kind::kPostLeft, Colour::kSkyBlue), nullptr);
  EXPECT_NE(find(hidden, LandmarkReading::Kind::kPostRight, Colour::kSkyBlue), nullptr);
  const VisionReading behind = observe_exact(c, camera_at(2.9, 0, M_PI), Vec3(9, 9, 0), kR, f);
  EXPECT_EQ(find(behind, LandmarkReading::Kind::kPostLeft, Colour::kSkyBlue), nullptr);
  EXPECT_EQ(find(behind, LandmarkReading::Kind::kPostRight, Colour::kSkyBlue), nullptr);
  // Facing the yellow goal from before it, its left post is the one at -y.
  const VisionReading yellow = observe_exact(c, camera_at(-1.5, 0, M_PI), Vec3(9, 9, 0), kR, f);
  const LandmarkReading* yl = find(yellow, LandmarkReading::Kind::kPostLeft, Colour::kYellow);
  ASSERT_NE(yl, nullptr);
  EXPECT_NEAR(yl->bearing_rad, std::atan2(0.4, 1.22), 1e-12);  // left of the view
  // Turned round: the yellow one.
  const VisionReading own = observe_exact(c, camera_at(0, 0, M_PI), Vec3(9, 9, 0), kR, f);
  ASSERT_NE(find(own, LandmarkReading::Kind::kGoal, Colour::kYellow), nullptr);
  // Facing the pink-over-sky-blue beacon from 1.95 m: its bands' 0.2 m, the line between them
  // 0.1 m above the camera.
  const VisionReading b = observe_exact(c, camera_at(1.35, 0, -M_PI / 2), Vec3(9, 9, 0), kR, f);
  const LandmarkReading* pb = find(b, LandmarkReading::Kind::kBeacon, Colour::kPink);
  ASSERT_NE(pb, nullptr);
  EXPECT_EQ(pb->bottom, Colour::kSkyBlue);
  EXPECT_NEAR(pb->bearing_rad, 0, 1e-12);
  EXPECT_NEAR(pb->elevation_rad, std::atan2(0.1, 1.95), 1e-12);
  EXPECT_NEAR(pb->size_px, 192 * 0.2 / 1.95, 1e-9);
  // From inside the sky-blue goal, looking at the sky-blue-over-pink beacon past the post at
  // (2.72, 0.4): hidden. A step to the side: seen.
  const double cx = 2.79, cy = 0.32;
  const double yaw = std::atan2(1.95 - cy, 1.35 - cx);
  auto sees_beacon = [&](double x, double y) {
    return find(observe_exact(c, camera_at(x, y, yaw), Vec3(9, 9, 0), kR, f),
                LandmarkReading::Kind::kBeacon, Colour::kSkyBlue) != nullptr;
  };
  const double along = (2.72 + 0.02 - 1.35) / (cx - 1.35);  // the post's centre on the line
  ASSERT_NEAR(1.95 + along * (cy - 1.95), 0.4, 0.05);
  EXPECT_FALSE(sees_beacon(cx, cy));
  EXPECT_TRUE(sees_beacon(cx, cy - 0.15));
}

TEST(Camera, LandmarkNoiseDropoutsAndFalseBeaconsMatchTheirParameters) {
  CameraSpec spec;
  spec.landmark_false_rate = 0.05;
  Camera cam(spec, 11);
  const FieldSpec f;
  const int n = 20000;
  int seen = 0, false_ones = 0;
  double s = 0, s2 = 0;
  const double exact = 192 * 0.8 / 2.7;
  for (int k = 0; k < n; ++k) {
    const VisionReading r = cam.observe(camera_at(0, 0, 0), Vec3(9, 9, 0), kR, f, k);
    for (int i = 0; i < r.num_landmarks; ++i) {
      const LandmarkReading& l = r.landmarks[static_cast<size_t>(i)];
      if (l.kind == LandmarkReading::Kind::kBeacon) {
        ++false_ones;  // no beacon is in view from here
        EXPECT_NE(l.top, l.bottom);
        continue;
      }
      if (l.kind != LandmarkReading::Kind::kGoal) continue;  // its posts
      ++seen;
      s += l.bearing_rad;
      s2 += l.bearing_rad * l.bearing_rad;
      EXPECT_NEAR(l.size_px / exact, 1, 6 * spec.landmark_px_sigma_rel);
    }
  }
  EXPECT_NEAR(1.0 - static_cast<double>(seen) / n, spec.landmark_dropout,
              4 * std::sqrt(0.1 * 0.9 / n));
  EXPECT_NEAR(static_cast<double>(false_ones) / n, 0.05, 4 * std::sqrt(0.05 * 0.95 / n));
  const double sd = std::sqrt(s2 / seen - (s / seen) * (s / seen));
  EXPECT_NEAR(sd, spec.landmark_bearing_sigma_rad,
              4 * spec.landmark_bearing_sigma_rad / std::sqrt(2.0 * seen));
}

// A camera 0.2 m up at (x, y) looking along yaw, pitched down by `down` rad.
Pose camera_down(double x, double y, double yaw, double down) {
  Pose p = camera_at(x, y, yaw);
  p.linear() = p.linear() * Eigen::AngleAxisd(down, Vec3::UnitY()).toRotationMatrix();
  return p;
}

// Where a camera-frame direction meets the ground, and how far that is from the nearest
// painted line's middle.
double off_line(const FieldSpec& f, const Pose& cam, const LinePointReading& p) {
  const Vec3 d = cam.linear() * Vec3(std::cos(p.elevation_rad) * std::cos(p.bearing_rad),
                                     std::cos(p.elevation_rad) * std::sin(p.bearing_rad),
                                     std::sin(p.elevation_rad));
  if (d.z() >= 0) return 1e9;
  const Vec3 g = cam.translation() - cam.translation().z() / d.z() * d;
  double best = std::fabs(g.head<2>().norm() - f.centre_circle_radius_m);
  for (const LineSegment& s : f.line_segments()) {
    const Eigen::Vector2d a(s.x0, s.y0), b(s.x1, s.y1), q = g.head<2>();
    const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - q).norm());
  }
  return best;
}

TEST(Camera, SeesTheFieldLinesWhereTheyLie) {
  const CameraSpec c;
  const FieldSpec f;
  // 0.5 m past the halfway line, looking back at it, 20 deg down: every column crosses it.
  const Pose cam = camera_down(0.5, 0.6, M_PI, 20 * M_PI / 180);
  const VisionReading r = observe_exact(c, cam, Vec3(9, 9, 0), kR, f);
  EXPECT_GE(r.num_line_points, c.line_columns);
  for (int i = 0; i < r.num_line_points; ++i)
    EXPECT_LT(off_line(f, cam, r.line_points[static_cast<size_t>(i)]), 1e-6) << i;
  // The centre circle too, seen from above it.
  const Pose over = camera_down(0.45, 0, M_PI, 35 * M_PI / 180);
  const VisionReading o = observe_exact(c, over, Vec3(9, 9, 0), kR, f);
  int on_circle = 0;
  for (int i = 0; i < o.num_line_points; ++i) {
    EXPECT_LT(off_line(f, over, o.line_points[static_cast<size_t>(i)]), 1e-6) << i;
    const LinePointReading& p = o.line_points[static_cast<size_t>(i)];
    const Vec3 d = over.linear() * Vec3(std::cos(p.elevation_rad) * std::cos(p.bearing_rad),
                                        std::cos(p.elevation_rad) * std::sin(p.bearing_rad),
                                        std::sin(p.elevation_rad));
    const Vec3 g = over.translation() - over.translation().z() / d.z() * d;
    on_circle += std::fabs(g.head<2>().norm() - f.centre_circle_radius_m) < 1e-6;
  }
  EXPECT_GE(on_circle, 2);
  // Looking up: no ground in view, no points. Beyond max_line_range_m: none either.
  EXPECT_EQ(observe_exact(c, camera_down(0.5, 0.6, M_PI, -30 * M_PI / 180), Vec3(9, 9, 0), kR, f)
                .num_line_points,
            0);
  CameraSpec near = c;
  near.max_line_range_m = 0.3;
  EXPECT_EQ(observe_exact(near, cam, Vec3(9, 9, 0), kR, f).num_line_points, 0);
  // Off: none.
  CameraSpec off = c;
  off.line_columns = 0;
  EXPECT_EQ(observe_exact(off, cam, Vec3(9, 9, 0), kR, f).num_line_points, 0);
  // A robot standing on the line between hides the columns behind it.
  const RobotObstacle robot[] = {{0.05, 0.6, 0, 0.1, 0.28}};
  EXPECT_LT(observe_exact(c, cam, Vec3(9, 9, 0), kR, f, robot).num_line_points, r.num_line_points);
}

TEST(Camera, LinePointNoiseDropoutsAndFalsePointsMatchTheirParameters) {
  const CameraSpec spec;
  const FieldSpec f;
  const Pose cam = camera_down(0.5, 0.6, M_PI, 20 * M_PI / 180);
  const int exact = observe_exact(spec, cam, Vec3(9, 9, 0), kR, f).num_line_points;
  const Pose sky = camera_down(0.5, 0.6, M_PI, -30 * M_PI / 180);  // sees no line
  Camera a(spec, 5), b(spec, 5);
  const int n = 4000;
  int kept = 0, false_ones = 0;
  double s = 0, s2 = 0;
  for (int k = 0; k < n; ++k) {
    const VisionReading r = a.observe(cam, Vec3(9, 9, 0), kR, f, k);
    for (int i = 0; i < r.num_line_points; ++i) {
      const double e = off_line(f, cam, r.line_points[static_cast<size_t>(i)]);
      if (e > 0.3) continue;  // a false point, mostly
      ++kept;
    }
    false_ones += b.observe(sky, Vec3(9, 9, 0), kR, f, k).num_line_points;
  }
  EXPECT_NEAR(static_cast<double>(kept) / (n * exact), 1 - spec.line_dropout, 0.02);
  EXPECT_NEAR(static_cast<double>(false_ones) / n, spec.line_false_rate,
              4 * std::sqrt(spec.line_false_rate * (1 - spec.line_false_rate) / n));
  // The noise on the angles: a point's elevation about its exact one (no false points, so
  // that a frame with all its points is the exact frame's points in order).
  CameraSpec clean = spec;
  clean.line_false_rate = 0;
  Camera c(clean, 9);
  const VisionReading e = observe_exact(spec, cam, Vec3(9, 9, 0), kR, f);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const VisionReading r = c.observe(cam, Vec3(9, 9, 0), kR, f, k);
    if (r.num_line_points != e.num_line_points) continue;  // one dropped: pairs unknown
    for (int i = 0; i < r.num_line_points; ++i) {
      const double d = r.line_points[static_cast<size_t>(i)].elevation_rad -
                       e.line_points[static_cast<size_t>(i)].elevation_rad;
      s += d;
      s2 += d * d;
      ++m;
    }
  }
  ASSERT_GT(m, 1000);
  const double sd = std::sqrt(s2 / m - (s / m) * (s / m));
  EXPECT_NEAR(sd, spec.line_sigma_rad, 4 * spec.line_sigma_rad / std::sqrt(2.0 * m));
}

TEST(Camera, TheSameSeedGivesTheSameReadings) {
  Camera a(CameraSpec{}, 7), b(CameraSpec{}, 7);
  const FieldSpec f;
  for (int k = 0; k < 100; ++k) {
    const VisionReading ra = a.observe(camera_at(0, 0, 0), Vec3(1, 0.1, 0.1), kR, f, k);
    const VisionReading rb = b.observe(camera_at(0, 0, 0), Vec3(1, 0.1, 0.1), kR, f, k);
    ASSERT_EQ(ra.ball_seen, rb.ball_seen);
    ASSERT_EQ(ra.ball_px, rb.ball_px);
    ASSERT_EQ(ra.ball_bearing_rad, rb.ball_bearing_rad);
  }
}

}  // namespace
}  // namespace quadfuzz::sim
