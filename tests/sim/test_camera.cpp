// The camera model: pinhole pixel sizes, bearings, field of view, occlusion by the goal
// frame, and noise statistics that match their parameters.
#include <gtest/gtest.h>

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
