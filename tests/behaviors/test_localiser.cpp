// The behaviours' Localiser: camera sightings through the head chain into the particle
// filter. Frames made from a true pose with the head straight ahead (the camera where the
// head chain puts it); sightings it cannot use refused and counted.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/behaviors/localiser.hpp"

namespace quadfuzz::behaviors {
namespace {

constexpr double kFocal = 192;

// What a camera at the head's zero pose sees of every landmark within 28 deg of the body's
// axis turned by `yaw` (the robot turns on the spot to look round): exact pinhole numbers.
VisionFrame frame_from(const localisation::FieldMap& m, double x, double y, double h) {
  VisionFrame v;
  const Point3 cam = camera_position(HeadGeometry{}, HeadAngles{});
  const double cx = x + cam.x * std::cos(h), cy = y + cam.x * std::sin(h);
  for (int i = 0; i < m.count; ++i) {
    const localisation::Landmark& l = m.landmarks[static_cast<size_t>(i)];
    const double dx = l.x_m - cx, dy = l.y_m - cy;
    const double b = std::remainder(std::atan2(dy, dx) - h, 2 * M_PI);
    if (std::fabs(b) > 28 * M_PI / 180) continue;
    const double depth = std::hypot(dx, dy) * std::cos(b);  // along the optical axis
    LandmarkSighting& s = v.landmarks[static_cast<size_t>(v.num_landmarks++)];
    s.kind = static_cast<int8_t>(l.kind);
    s.top = static_cast<int8_t>(l.top);
    s.bottom = static_cast<int8_t>(l.bottom);
    s.direction = {b, 0};
    s.size_px = kFocal * l.size_m / depth;
  }
  return v;
}

// Before the opponent goal, facing it, only the goal and its posts in view: the goal's
// bearing alone leaves the distance open; the posts' bearings and ranges fix it. Off, the
// posts are neither used nor refused.
TEST(Localiser, TheGoalsPostsFixWhereItStandsBeforeTheGoal) {
  for (const bool posts : {false, true}) {
    LocaliserParams p;
    p.goal_posts = posts;
    Localiser loc(p, HeadGeometry{}, kFocal);
    // The goal at -23 deg, its posts at +3 and -42 deg: all three within the frame's 28 deg.
    const double x = 1.9, y = 0.35;
    double h = -0.35 - 0.025;
    for (int k = 0; k < 300; ++k) {  // 10 s swinging the body 1.4 deg either side
      const double dh = (k / 20) % 2 ? -0.0025 : 0.0025;
      loc.move({0, 0, dh});
      h += dh;
      loc.observe(frame_from(p.field, x, y, h));
    }
    const localisation::PoseEstimate e = loc.pose();
    const double error = std::hypot(e.x_m - x, e.y_m - y);
    EXPECT_EQ(loc.counts().rejected, 0);
    EXPECT_EQ(loc.counts().beacon_frames, 0);  // the beacons are behind it
    if (posts) {
      EXPECT_LT(error, 0.1) << e.x_m << ", " << e.y_m;
      EXPECT_LT(e.sigma_m, 0.15);
      EXPECT_LT(std::fabs(std::remainder(e.heading_rad - h, 2 * M_PI)), 3 * M_PI / 180);
      EXPECT_GT(loc.counts().used, 600);  // the goal and mostly both posts (the swing's ends
                                          // take a post out of the frame)
    } else {
      EXPECT_GT(e.sigma_m, 0.3) << "the goal's bearing alone cannot know the distance";
      EXPECT_EQ(loc.counts().used, 300);
    }
  }
}

TEST(Localiser, FindsTheBodyFromTheCamerasSightings) {
  LocaliserParams p;
  Localiser loc(p, HeadGeometry{}, kFocal);
  // Turning on the spot at (-0.8, 0.5), 30 deg a second: every landmark comes into view.
  const double x = -0.8, y = 0.5;
  double h = 0.3;
  for (int k = 0; k < 450; ++k) {  // 15 s at 30 frames/s
    const double dh = (30 * M_PI / 180) / 30;
    loc.move({0, 0, dh});
    h += dh;
    loc.observe(frame_from(p.field, x, y, h));
  }
  const localisation::PoseEstimate e = loc.pose();
  EXPECT_LT(std::hypot(e.x_m - x, e.y_m - y), 0.1) << e.x_m << ", " << e.y_m;
  EXPECT_LT(std::fabs(std::remainder(e.heading_rad - h, 2 * M_PI)), 3 * M_PI / 180);
  EXPECT_GT(loc.counts().used, 300);
  EXPECT_EQ(loc.counts().rejected, 0);
  // Turning round, some frames hold a beacon and some only a goal or its posts.
  EXPECT_GT(loc.counts().beacon_frames, 0);
  EXPECT_LT(loc.counts().beacon_frames, loc.counts().frames);
}

// pose() keeps the filter's estimate between changes of the filter: asked before and after
// every frame and reset, it is always the filter's estimate of that moment.
TEST(Localiser, ThePoseFollowsEveryFrameAndReset) {
  LocaliserParams p;
  Localiser loc(p, HeadGeometry{}, kFocal);
  auto same = [](const localisation::PoseEstimate& a, const localisation::PoseEstimate& b) {
    return a.x_m == b.x_m && a.y_m == b.y_m && a.heading_rad == b.heading_rad &&
           a.sigma_m == b.sigma_m;
  };
  double h = 0.3;
  int changed = 0;
  localisation::PoseEstimate before = loc.pose();
  for (int k = 0; k < 60; ++k) {
    if (k == 30) loc.reset_to(1.0, -0.5, 2.0, 0.1, 0.1);
    EXPECT_TRUE(same(loc.pose(), loc.filter().estimate())) << "frame " << k;
    loc.observe(frame_from(p.field, -0.8, 0.5, h));
    h += 0.02;
    const localisation::PoseEstimate now = loc.pose();
    EXPECT_TRUE(same(now, loc.filter().estimate())) << "frame " << k;
    changed += !same(now, before);
    before = now;
  }
  EXPECT_GT(changed, 30);  // the frames moved it
  // Motion since the last frame moves the pose without a frame.
  loc.move({0.05, 0, 0});
  EXPECT_NE(loc.pose().x_m, loc.filter().estimate().x_m);
}

// A side step turns the body where the paws' odometry says it does not
// (turn_per_sideways_rad_m): 0.1 m stepped right is 0.072 rad turned left with the shipped
// -0.72 rad per m; with 0 the odometry is taken as it is.
TEST(Localiser, ASideStepTurnsThePoseByTurnPerSideways) {
  for (const double k : {-0.72, 0.0}) {
    LocaliserParams p;
    p.turn_per_sideways_rad_m = k;
    Localiser loc(p, HeadGeometry{}, kFocal);
    loc.reset_to(0, 0, 0, 1e-4, 1e-4);
    const double before = loc.pose().heading_rad;
    loc.move({0, -0.1, 0});
    EXPECT_NEAR(loc.pose().heading_rad - before, k * -0.1, 1e-4) << "k " << k;
    EXPECT_NEAR(loc.pose().y_m, -0.1, 1e-3);
  }
}

// A line point is put back on the ground where it lies: the head turned until the camera's
// axis meets a ground point (the chain moves the camera as it turns), that axis's
// direction is projected through the chain and the stance.
TEST(Localiser, PutsALinePointOnTheGroundWhereItLies) {
  LocaliserParams p;
  p.body_height_m = 0.115;
  const Localiser loc(p, HeadGeometry{}, kFocal);
  for (const auto& [gx, gy] : {std::pair{0.6, 0.2}, {0.3, -0.25}, {1.2, 0.5}}) {
    HeadAngles head;
    for (int it = 0; it < 20; ++it) {
      const Point3 c = camera_position(HeadGeometry{}, head);
      const double dx = gx - c.x, dy = gy - c.y, dz = -p.body_height_m - c.z;
      head = point_head({std::atan2(dy, dx), std::atan2(dz, std::hypot(dx, dy))}, 0);
    }
    localisation::LinePoint g;
    ASSERT_TRUE(loc.on_ground(head, {0, 0}, g)) << gx;
    EXPECT_NEAR(g.x_m, gx, 1e-3);
    EXPECT_NEAR(g.y_m, gy, 1e-3);
  }
  localisation::LinePoint g;
  EXPECT_FALSE(loc.on_ground(HeadAngles{}, {0, 0.1}, g));              // above the horizon
  EXPECT_FALSE(loc.on_ground(HeadAngles{}, {0, -0.05}, g));            // 5 m away: too far
  EXPECT_TRUE(loc.on_ground(HeadAngles{-0.6, 0, 0}, {0.2, -0.1}, g));  // head down, near
  EXPECT_LT(std::hypot(g.x_m, g.y_m), 0.5);
  // The body's tilt, nose down, turns the same sighting more steeply down: nearer, and
  // tilted nose up, further.
  const localisation::LinePoint level = g;
  LocaliserParams down = p, up = p;
  down.body_tilt_rad = 0.1;
  up.body_tilt_rad = -0.1;
  localisation::LinePoint gd, gu;
  ASSERT_TRUE(
      Localiser(down, HeadGeometry{}, kFocal).on_ground(HeadAngles{-0.6, 0, 0}, {0.2, -0.1}, gd));
  ASSERT_TRUE(
      Localiser(up, HeadGeometry{}, kFocal).on_ground(HeadAngles{-0.6, 0, 0}, {0.2, -0.1}, gu));
  EXPECT_LT(gd.x_m, level.x_m - 0.02);
  EXPECT_GT(gu.x_m, level.x_m + 0.02);
}

TEST(Localiser, RefusesAndCountsWhatItCannotUseWithoutAllocating) {
  LocaliserParams p;
  Localiser loc(p, HeadGeometry{}, kFocal);
  VisionFrame v = frame_from(p.field, 0, 0, 0);  // the sky-blue goal ahead, then its posts
  ASSERT_EQ(v.num_landmarks, 3);
  ASSERT_EQ(v.landmarks[0].kind, 1);
  const LandmarkSighting good = v.landmarks[0];
  v.num_landmarks = 6;
  v.landmarks[1] = good;
  v.landmarks[1].direction.bearing_rad = NAN;
  v.landmarks[2] = good;
  v.landmarks[2].size_px = 0;
  v.landmarks[3] = good;
  v.landmarks[3].top = 7;  // no such colour
  v.landmarks[4] = good;
  v.landmarks[4].kind = 0;  // a sky-blue-over-sky-blue beacon: not on this pitch
  v.landmarks[5] = good;
  v.landmarks[5].size_px = INFINITY;
  v.num_line_points = 3;
  v.line_points[0] = {NAN, -0.3};
  v.line_points[1] = {0.1, INFINITY};
  v.line_points[2] = {0.0, -0.3};  // on the ground, so counted (the filter decides its use)
  test::AllocCounter::start();
  loc.observe(v);
  EXPECT_EQ(test::AllocCounter::stop(), 0u);
  EXPECT_EQ(loc.counts().rejected, 7);
  EXPECT_EQ(loc.counts().line_points, 1);
  EXPECT_EQ(loc.counts().used, 1);
  EXPECT_TRUE(std::isfinite(loc.pose().x_m));
  // Off: nothing is done.
  p.enabled = false;
  Localiser off(p, HeadGeometry{}, kFocal);
  off.observe(v);
  EXPECT_EQ(off.counts().used + off.counts().rejected, 0);
}

}  // namespace
}  // namespace quadfuzz::behaviors
