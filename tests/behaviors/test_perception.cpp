#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/behaviors/local_map.hpp"
#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/behaviors/team.hpp"
#include "synthetic.hpp"

namespace quadfuzz::behaviors {
namespace {

Eigen::Vector3d unit(const Direction& d) {
  return {std::cos(d.elevation_rad) * std::cos(d.bearing_rad),
          std::cos(d.elevation_rad) * std::sin(d.bearing_rad), std::sin(d.elevation_rad)};
}

TEST(Perception, CameraToBodyAgreesWithAnIndependentHeadChain) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> tilt(-1.3, 0.05), pan(-1.6, 1.6), nod(-0.3, 0.8),
      b(-0.5, 0.5), e(-0.4, 0.4);
  for (int i = 0; i < 1000; ++i) {
    const HeadAngles h{tilt(rng), pan(rng), nod(rng)};
    const Direction in_cam{b(rng), e(rng)};
    const Eigen::Vector3d want = test::head_rotation(h) * unit(in_cam);
    const Eigen::Vector3d got = unit(camera_to_body(h, in_cam));
    EXPECT_LT((got - want).norm(), 1e-12) << i;
  }
}

TEST(Perception, PanAloneAddsToTheBearing) {
  const Direction d = camera_to_body({0, 0.4, 0}, {0.1, 0});
  EXPECT_NEAR(d.bearing_rad, 0.5, 1e-12);
  EXPECT_NEAR(d.elevation_rad, 0, 1e-12);
}

TEST(Perception, PointHeadPutsTheDirectionOnTheCameraAxis) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> b(-1.4, 1.4), e(-1.0, 0.3), nod(-0.2, 0.5);
  int reachable = 0;
  for (int i = 0; i < 1000; ++i) {
    const Direction want{b(rng), e(rng)};
    const double n = nod(rng);
    // With the head nodded by n the axis leans at most cos(n) sideways: beyond, no pan
    // reaches the direction.
    if (std::fabs(unit(want).y()) > std::cos(n)) continue;
    ++reachable;
    const HeadAngles h = point_head(want, n);
    const Direction axis = camera_to_body(h, {0, 0});
    EXPECT_LT((unit(axis) - unit(want)).norm(), 1e-9) << i;
  }
  EXPECT_GT(reachable, 800);
}

TEST(Perception, PointHeadTurnsToTheSideOfATargetBehind) {
  const HeadAngles left = point_head({3.0, -0.2}, 0);
  EXPECT_NEAR(left.pan_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(left.tilt_rad, -0.2, 1e-12);
  EXPECT_NEAR(point_head({-2.5, 0}, 0).pan_rad, -M_PI / 2, 1e-12);
}

TEST(Perception, CameraPositionMatchesTheChain) {
  const HeadGeometry g;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> tilt(-1.3, 0.05), pan(-1.6, 1.6), nod(-0.3, 0.8);
  for (int i = 0; i < 200; ++i) {
    const HeadAngles h{tilt(rng), pan(rng), nod(rng)};
    const Point3 p = camera_position(g, h);
    EXPECT_LT((Eigen::Vector3d(p.x, p.y, p.z) - test::camera_in_body(g, h)).norm(), 1e-12);
  }
  const Point3 zero = camera_position(g, {});
  EXPECT_NEAR(zero.x, 0.16, 1e-12);
  EXPECT_NEAR(zero.z, 0.13, 1e-12);
}

TEST(Perception, HorizonBearingOfATiltedAndPannedHead) {
  const LocalMapParams p;
  for (double tilt : {-0.6, -0.2, 0.0}) {
    for (double pan : {-0.8, 0.0, 0.5}) {
      const HeadAngles h{tilt, pan, 0};
      // A point level with the camera, 2 m away, 20 degrees left of the camera's yaw.
      const Eigen::Vector3d c = test::camera_in_body(p.head, h);
      const Eigen::Vector3d g =
          c + 2.0 * Eigen::Vector3d(std::cos(pan + 0.35), std::sin(pan + 0.35), 0);
      const Eigen::Vector3d d = test::head_rotation(h).transpose() * (g - c);
      const double got = horizon_bearing_to_body(h, std::atan2(d.y(), d.x()));
      EXPECT_NEAR(got, pan + 0.35, 1e-9) << tilt << " " << pan;
    }
  }
}

TEST(Perception, InvalidFramesAreRecognised) {
  VisionFrame v;
  v.ball_seen = true;
  v.ball_px = 10;
  EXPECT_TRUE(is_valid(v));
  v.ball.bearing_rad = NAN;
  EXPECT_FALSE(is_valid(v));
  v.ball.bearing_rad = 0;
  v.ball_px = -1;
  EXPECT_FALSE(is_valid(v));
  v.ball_px = 1e-320;  // a denormal size would put the ball at an infinite range
  EXPECT_FALSE(is_valid(v));
  v.ball_px = 10;
  v.head.pan_rad = INFINITY;
  EXPECT_FALSE(is_valid(v));
  v.head.pan_rad = 0;
  v.ball_seen = false;
  v.ball_px = NAN;  // meaningless when not seen
  EXPECT_TRUE(is_valid(v));
}

TEST(LocalMap, PlacesTheBallFromItsSizeAndDirection) {
  const LocalMapParams p;
  for (const Eigen::Vector3d& ball :
       {Eigen::Vector3d(0.5, 0.1, -0.07), Eigen::Vector3d(1.5, -0.6, -0.07),
        Eigen::Vector3d(0.35, 0.0, -0.07)}) {
    LocalMap m(p);
    const Eigen::Vector3d c = test::camera_in_body(p.head, {});
    const Eigen::Vector3d d = ball - c;
    const HeadAngles h =
        point_head({std::atan2(d.y(), d.x()), std::atan2(d.z(), d.head<2>().norm())}, 0);
    m.observe(test::see(p, h, ball));
    ASSERT_TRUE(m.ball().known);
    EXPECT_NEAR(m.ball().x_m, ball.x(), 1e-9);
    EXPECT_NEAR(m.ball().y_m, ball.y(), 1e-9);
    EXPECT_NEAR(m.ball().age_s, 0, 0);
    EXPECT_TRUE(m.ball_in_view());
  }
}

// The other robots: placed from their width and direction, one seen again nearby is the same
// one, another team's beside it another; carried along the odometry, forgotten after their
// time, bad sightings skipped; the lane a pass would take is blocked by an opponent near it.
TEST(LocalMap, RemembersTheRobotsItSeesAndWhetherOneBlocksALane) {
  const LocalMapParams p;
  LocalMap m(p);
  const Eigen::Vector3d ball(0.3, 0.0, -0.07);
  const HeadAngles h = point_head({0.0, -0.4}, 0);
  VisionFrame v = test::see(p, h, ball);
  test::see_robot(p, v, {1.2, 0.4, 0.02}, 1);
  test::see_robot(p, v, {0.9, -0.6, 0.02}, 0);
  v.frame = 1;
  ASSERT_TRUE(m.observe(v));
  auto known = [&] {
    int n = 0;
    for (const Obstacle& o : m.obstacles())
      n += o.known;
    return n;
  };
  ASSERT_EQ(known(), 2);
  const Obstacle& blue = m.obstacles()[0];
  EXPECT_EQ(blue.team, 1);
  EXPECT_NEAR(blue.x_m, 1.2, 1e-9);
  EXPECT_NEAR(blue.y_m, 0.4, 1e-9);
  EXPECT_EQ(m.obstacles()[1].team, 0);
  // The blue robot seen again 0.1 m on: the same one, moved; a red one there: another.
  VisionFrame again = test::see(p, h, ball);
  test::see_robot(p, again, {1.3, 0.4, 0.02}, 1);
  test::see_robot(p, again, {1.25, -0.35, 0.02}, 0);
  again.num_robots = 3;  // and a sighting of no size: skipped
  again.robots[2] = {1, {0.1, 0.0}, 0.0};
  again.frame = 2;
  ASSERT_TRUE(m.observe(again));
  EXPECT_EQ(known(), 3);
  EXPECT_NEAR(m.obstacles()[0].x_m, 1.3, 1e-9);
  // A pass from the ball to (2.0, 0.6) runs past the blue robot at (1.3, 0.4): blocked for
  // red, not for blue (its own mate); to (0.6, -1.2) the lane is clear for red.
  EXPECT_TRUE(lane_blocked(m, 0, 2.0, 0.6, 0.25));
  EXPECT_FALSE(lane_blocked(m, 1, 2.0, 0.6, 0.25));  // the red ones at (0.9, -0.6), (1.25, -0.35)
  EXPECT_TRUE(lane_blocked(m, 1, 2.0, -0.6, 0.25));  // ... in the way to (2.0, -0.6)
  EXPECT_FALSE(lane_blocked(m, 0, 0.6, -1.2, 0.25));
  // Carried along: 0.2 m forward brings it 0.2 m nearer; forgotten after obstacle_forget_s.
  m.propagate({0.2, 0.0, 0.0}, 0.1);
  EXPECT_NEAR(m.obstacles()[0].x_m, 1.1, 1e-9);
  m.propagate({}, p.obstacle_forget_s);
  EXPECT_EQ(known(), 0);
  EXPECT_FALSE(lane_blocked(m, 0, 2.0, 0.6, 0.25));
}

TEST(LocalMap, PlacesTheGoalFromItsBearingAndWidth) {
  const LocalMapParams p;
  LocalMap m(p);
  const Eigen::Vector3d goal(2.0, -0.5, 0);
  m.observe(test::see(p, {-0.1, -0.2, 0}, {0.6, 0, -0.07}, true, goal));
  ASSERT_TRUE(m.goal().known);
  EXPECT_NEAR(m.goal().x_m, goal.x(), 1e-6);
  EXPECT_NEAR(m.goal().y_m, goal.y(), 1e-6);
}

TEST(LocalMap, OdometryCarriesTheMapAlong) {
  const LocalMapParams p;
  LocalMap m(p);
  m.observe(test::see(p, point_head({0, -0.5}, 0), {1.0, 0.0, -0.07}));
  ASSERT_NEAR(m.ball().x_m, 1.0, 1e-9);
  // Forward 0.2 m: the ball is 0.8 m ahead.
  m.propagate({0.2, 0, 0}, 0.5);
  EXPECT_NEAR(m.ball().x_m, 0.8, 1e-12);
  EXPECT_NEAR(m.ball().y_m, 0.0, 1e-12);
  EXPECT_NEAR(m.ball().age_s, 0.5, 1e-12);
  // A quarter turn to the left: the ball is now on the right.
  m.propagate({0, 0, M_PI / 2}, 0.5);
  EXPECT_NEAR(m.ball().x_m, 0.0, 1e-12);
  EXPECT_NEAR(m.ball().y_m, -0.8, 1e-12);
}

// Walking into an unseen ball pushes it: with push_x_m the odometry carries it no nearer than
// the chest's front (within the lane of push_half_width_m); beside the lane, in view (the
// camera decides), or with push_x_m = 0 (the earlier map) it is carried through.
TEST(LocalMap, AnUnseenBallWalkedIntoIsPushedAheadOfTheChest) {
  auto after_walk = [](double push_x_m, double ball_y, bool in_view) {
    LocalMapParams p;
    p.push_x_m = push_x_m;
    LocalMap m(p);
    VisionFrame v = test::see(p, point_head({0, -0.6}, 0), {0.3, ball_y, -0.07});
    v.frame = 1;
    m.observe(v);
    if (!in_view) {
      v.ball_seen = false;
      v.frame = 2;
      m.observe(v);
    }
    EXPECT_EQ(m.ball_in_view(), in_view);
    for (int s = 0; s < 4; ++s)
      m.propagate({0.05, 0, 0}, 0.1);         // 0.2 m forward
    EXPECT_NEAR(m.ball().age_s, 0.4, 1e-12);  // pushed or not, unseen since
    return Eigen::Vector2d(m.ball().x_m, m.ball().y_m);
  };
  const Eigen::Vector2d pushed = after_walk(0.15, 0.02, false);
  EXPECT_NEAR(pushed.x(), 0.15, 1e-12);
  EXPECT_NEAR(pushed.y(), 0.02, 1e-9);
  EXPECT_NEAR(after_walk(0.0, 0.02, false).x(), 0.1, 1e-9);   // off: through the chest
  EXPECT_NEAR(after_walk(0.15, 0.02, true).x(), 0.1, 1e-9);   // in view: the camera's
  EXPECT_NEAR(after_walk(0.15, 0.15, false).x(), 0.1, 1e-9);  // beside the lane: passed
}

TEST(LocalMap, ABallHeldAtTheChestIsNotForgottenUntilTheBodyLeavesIt) {
  LocalMapParams p;
  p.ball_forget_s = 1.0;
  LocalMap m(p);
  VisionFrame v = test::see(p, point_head({0, -0.6}, 0), {0.3, 0.02, -0.07});
  v.frame = 1;
  m.observe(v);
  v.ball_seen = false;
  v.frame = 2;
  m.observe(v);
  m.propagate({0.1, 0, 0}, 0.1);  // 0.2 m ahead: not yet reached
  EXPECT_FALSE(m.ball_held());
  m.propagate({0.1, 0, 0}, 0.1);  // walked into
  EXPECT_TRUE(m.ball_held());
  for (int s = 0; s < 20; ++s)
    m.propagate({0.02, 0, 0}, 0.1);  // 2 s pushing, unseen
  EXPECT_TRUE(m.ball().known);
  EXPECT_TRUE(m.ball_held());
  EXPECT_NEAR(m.ball().age_s, 2.2, 1e-9);
  m.propagate({}, 0.1);  // standing: still against the chest
  EXPECT_TRUE(m.ball_held());
  m.propagate({-0.02, 0, 0}, 0.1);  // a step back leaves it, long unseen: forgotten
  EXPECT_FALSE(m.ball_held());
  EXPECT_FALSE(m.ball().known);
  // Seen again: not held.
  LocalMap seen(p);
  v = test::see(p, point_head({0, -0.6}, 0), {0.3, 0.02, -0.07});
  v.frame = 1;
  seen.observe(v);
  v.ball_seen = false;
  v.frame = 2;
  seen.observe(v);
  seen.propagate({0.2, 0, 0}, 0.1);
  ASSERT_TRUE(seen.ball_held());
  v = test::see(p, point_head({0, -0.6}, 0), {0.3, 0.02, -0.07});
  v.frame = 3;
  seen.observe(v);
  EXPECT_FALSE(seen.ball_held());
}

TEST(LocalMap, ForgetsAfterItsTimeAndRejectsBadFrames) {
  LocalMapParams p;
  p.ball_forget_s = 1.0;
  LocalMap m(p);
  m.observe(test::see(p, point_head({0, -0.5}, 0), {1.0, 0.0, -0.07}));
  VisionFrame bad = test::see(p, {}, {1.0, 0.3, -0.07});
  bad.ball_px = NAN;
  m.observe(bad);
  EXPECT_EQ(m.rejected_frames(), 1u);
  EXPECT_NEAR(m.ball().y_m, 0.0, 1e-9);  // unchanged
  m.propagate({}, 0.9);
  EXPECT_TRUE(m.ball().known);
  m.propagate({}, 0.2);
  EXPECT_FALSE(m.ball().known);
  EXPECT_EQ(m.ball_px(), 0);
}

TEST(LocalMap, FramesOutOfSequenceAreCountedAndIgnoredARestartIsTaken) {
  const LocalMapParams p;
  LocalMap m(p);
  const HeadAngles h = point_head({0, -0.5}, 0);
  auto frame = [&](int32_t n, double y) {
    VisionFrame v = test::see(p, h, {1.0, y, -0.07});
    v.frame = n;
    return v;
  };
  EXPECT_TRUE(m.observe(frame(100, 0.0)));
  EXPECT_FALSE(m.observe(frame(100, 0.4)));  // delivered twice
  EXPECT_TRUE(m.observe(frame(102, 0.0)));
  EXPECT_FALSE(m.observe(frame(101, 0.4)));  // late behind its successor
  EXPECT_EQ(m.stale_frames(), 2u);
  EXPECT_EQ(m.rejected_frames(), 0u);
  EXPECT_NEAR(m.ball().y_m, 0.0, 1e-9);  // neither moved the map
  // A sender restarted (its numbers from 0 again) is a new sequence, taken at once.
  EXPECT_TRUE(m.observe(frame(0, 0.0)));
  EXPECT_TRUE(m.observe(frame(1, 0.0)));
  // A forged frame number far ahead does not lock the real frames out.
  EXPECT_TRUE(m.observe(frame(2000000000, 0.0)));
  EXPECT_TRUE(m.observe(frame(2, 0.0)));
  EXPECT_TRUE(m.observe(frame(3, 0.0)));
  // Within the restart window a frame behind is stale: 30 back (1 s at 30 frames/s).
  EXPECT_TRUE(m.observe(frame(3 + LocalMap::kRestartFrames, 0.0)));
  EXPECT_FALSE(m.observe(frame(3, 0.0)));
  EXPECT_TRUE(m.observe(frame(2, 0.0)));  // 31 back: a restart
  EXPECT_EQ(m.stale_frames(), 3u);
}

TEST(LocalMap, PredictedBallSizeMatchesTheObservedOne) {
  const LocalMapParams p;
  LocalMap m(p);
  const Eigen::Vector3d ball(0.7, 0.2, p.ball_z_m);
  const VisionFrame v = test::see(p, point_head({0.2, -0.3}, 0), ball);
  m.observe(v);
  EXPECT_NEAR(m.ball_px(), v.ball_px, 1e-9);
}

// A ball rolling over the ground at (vx, vy), world frame, seen at 30 frames/s by a body that
// walks and turns at (speed, turn); the exposures exact, the head on the ball.
struct Rolling {
  Eigen::Vector2d ball, v;  // world frame
  double body_speed = 0, body_turn = 0;
};
LocalMap watch(const LocalMapParams& p, const Rolling& r, int frames,
               Eigen::Vector2d* ball_now = nullptr, double* heading_now = nullptr) {
  LocalMap m(p);
  Eigen::Vector2d body(0, 0);
  double heading = 0;
  const double dt = 1.0 / 30;
  for (int i = 0; i < frames; ++i) {
    const Eigen::Vector2d b = r.ball + r.v * (i * dt);
    const Eigen::Vector2d rel = Eigen::Rotation2Dd(-heading) * (b - body);
    const Eigen::Vector3d ball(rel.x(), rel.y(), p.ball_z_m);
    const Eigen::Vector3d d = ball - test::camera_in_body(p.head, {});
    VisionFrame v = test::see(
        p, point_head({std::atan2(d.y(), d.x()), std::atan2(d.z(), d.head<2>().norm())}, 0), ball);
    v.frame = i;
    m.observe(v);
    // The body moves on: forward along its heading and turning; the map carried along.
    const Odometry o{r.body_speed * dt, 0, r.body_turn * dt};
    body += Eigen::Rotation2Dd(heading) * Eigen::Vector2d(o.dx_m, 0);
    heading += o.dtheta_rad;
    m.propagate(o, dt);
  }
  if (ball_now) *ball_now = Eigen::Rotation2Dd(-heading) * (r.ball + r.v * (frames * dt) - body);
  if (heading_now) *heading_now = heading;
  return m;
}

TEST(LocalMap, TheBallsVelocityFromItsSightingsTheBodysMotionTakenOut) {
  const LocalMapParams p;
  // Rolling at the robot from 2 m, slightly across; the robot standing.
  {
    Eigen::Vector2d now;
    const LocalMap m = watch(p, {{2.0, 0.5}, {-1.0, -0.2}}, 20, &now);
    const BallMotion b = m.ball_motion();
    ASSERT_TRUE(b.known);
    EXPECT_NEAR(b.vx_m_s, -1.0, 1e-6);
    EXPECT_NEAR(b.vy_m_s, -0.2, 1e-6);
    // The fit's line at now: where the ball is now (it rolled on 1/30 s since its last
    // sighting).
    EXPECT_NEAR(b.x_m, now.x(), 1e-6);
    EXPECT_NEAR(b.y_m, now.y(), 1e-6);
  }
  // A ball at rest seen by a robot walking and turning: no velocity over the ground.
  {
    const LocalMap m = watch(p, {{1.5, -0.3}, {0, 0}, 0.15, 0.5}, 20);
    const BallMotion b = m.ball_motion();
    ASSERT_TRUE(b.known);
    EXPECT_NEAR(b.vx_m_s, 0, 1e-6);
    EXPECT_NEAR(b.vy_m_s, 0, 1e-6);
  }
  // The same rolling ball seen by a turning robot: the velocity in the body frame of now.
  {
    double heading = 0;
    const LocalMap m = watch(p, {{2.0, 0.5}, {-1.0, -0.2}, 0, 0.8}, 15, nullptr, &heading);
    const Eigen::Vector2d v = Eigen::Rotation2Dd(-heading) * Eigen::Vector2d(-1.0, -0.2);
    const BallMotion b = m.ball_motion();
    ASSERT_TRUE(b.known);
    EXPECT_NEAR(b.vx_m_s, v.x(), 1e-6);
    EXPECT_NEAR(b.vy_m_s, v.y(), 1e-6);
  }
}

TEST(Intercept, TheMeetingPointIsWhereTheRollingBallWillBeWhenTheRobotCanBeThere) {
  const LocalMapParams p;
  // Rolling across at 0.6 m/s, 1.5 m ahead: 20 exact sightings from a robot standing.
  const LocalMap m = watch(p, {{1.5, -0.8}, {0, 0.6}}, 20);
  const BallMotion b = m.ball_motion();
  ASSERT_TRUE(b.known);
  EXPECT_LT(b.velocity_se_m_s, 1e-6);  // exact sightings: on the line
  InterceptParams ip;
  EXPECT_EQ(meeting_point(m, ip).y_m, m.ball().y_m);  // the default: no lead
  ip.max_lead_s = 4;
  // Too far to catch before it stops (1.5 m at 0.15 m/s): where it will stop, 0.6^2 / (2 a)
  // on along its path.
  const Landmark meet = meeting_point(m, ip);
  ASSERT_TRUE(meet.known);
  EXPECT_NEAR(meet.x_m, b.x_m, 1e-9);
  EXPECT_NEAR(meet.y_m - b.y_m, 0.36 / (2 * ip.ball_decel_m_s2), 1e-9);
  // A ball slower than the robot that does not slow down (no rolling resistance), 1.2 m off:
  // caught on its path, at the first lead time the robot could be there (to the search's step
  // of 0.1 s; t = 6.7 s here).
  InterceptParams free = ip;
  free.ball_decel_m_s2 = 0;
  free.max_lead_s = 10;
  const LocalMap near = watch(p, {{1.0, -0.6}, {0, 0.11}}, 20);
  const BallMotion nb = near.ball_motion();
  const Landmark catch_at = meeting_point(near, free);
  EXPECT_NEAR(catch_at.x_m, nb.x_m, 1e-9);
  const double t = (catch_at.y_m - nb.y_m) / 0.11;
  EXPECT_GT(t, 5);
  EXPECT_LT(t, 8);
  EXPECT_LE(std::hypot(catch_at.x_m, catch_at.y_m), ip.walk_speed_m_s * t + 1e-9);
  EXPECT_GT(std::hypot(catch_at.x_m, catch_at.y_m), ip.walk_speed_m_s * (t - 0.1 - 1e-6));
  // The FLC's inputs toward it: its bearing, the ball's size there.
  const FlcInputs in = flc_inputs_toward(m, meet);
  EXPECT_NEAR(in.theta_deg, std::atan2(meet.y_m, meet.x_m) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(in.ball_px, m.ball_px_at(meet.x_m, meet.y_m), 1e-12);
  // A ball at rest, or rolling slower than min_speed: met where it is.
  const LocalMap still = watch(p, {{1.5, -0.8}, {0, 0.05}}, 20);
  EXPECT_EQ(meeting_point(still, ip).y_m, still.ball().y_m);
}

TEST(LocalMap, TheBallsVelocityIsUnknownFromTooFewOrTooOldSightings) {
  LocalMapParams p;
  EXPECT_FALSE(LocalMap(p).ball_motion().known);
  // Five sightings (fewer than velocity_min_sightings = 6), then six within 0.17 s (shorter
  // than velocity_min_span_s = 0.25 s), then enough.
  EXPECT_FALSE(watch(p, {{2.0, 0.5}, {-1.0, 0}}, 5).ball_motion().known);
  EXPECT_FALSE(watch(p, {{2.0, 0.5}, {-1.0, 0}}, 6).ball_motion().known);
  EXPECT_TRUE(watch(p, {{2.0, 0.5}, {-1.0, 0}}, 9).ball_motion().known);
  // Sightings older than the window do not count: 20 frames, then 1 s unseen.
  LocalMap m = watch(p, {{2.0, 0.5}, {-1.0, 0}}, 20);
  ASSERT_TRUE(m.ball_motion().known);
  m.propagate({}, 1.0);
  EXPECT_FALSE(m.ball_motion().known);
  EXPECT_EQ(m.ball_motion().sightings, 0);
  m.reset();
  EXPECT_EQ(m.ball_motion().sightings, 0);
}

}  // namespace
}  // namespace quadfuzz::behaviors
