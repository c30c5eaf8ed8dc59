// Several robots in one world (a match): each its own body and servos, robots collide with
// each other but not with themselves, the ball remembers who touched it last, a robot can be
// stood up alone, and cameras see the other robots, which hide what is behind them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::sim {
namespace {

RobotDescription urdf_robot() {
  auto r = load_robot(std::string(QF_SOURCE_DIR) + "/models/quadfuzz_ers7.urdf");
  EXPECT_TRUE(r.errors.empty());
  return *r.robot;
}

const gait::JointArray& stance() {
  static const gait::JointArray s =
      gait::WalkEngine(gait::RobotModel{}, gait::GaitParams{}).stance_pose();
  return s;
}

// Robot 0 walks forward (MF) for `seconds`; the others stand.
std::vector<Truth> walk_first(World& w, double seconds) {
  gait::WalkEngine engine(gait::RobotModel{}, gait::GaitParams{});
  const int per_tick =
      static_cast<int>(std::lround(engine.params().tick_s / w.spec().physics.step_s));
  const int total = static_cast<int>(std::lround(seconds / w.spec().physics.step_s));
  for (int k = 0; k < total; ++k) {
    if (k % per_tick == 0) {
      gait::WalkInput in;
      in.command = gait::StepCommand::kMoveForward;
      w.set_targets(0, engine.step(in).joints);
    }
    w.step();
  }
  std::vector<Truth> out;
  for (int i = 0; i < w.robot_count(); ++i)
    out.push_back(w.truth(i));
  return out;
}

TEST(Robots, EachStandsOnItsOwnPlaceAndTheCountIsChecked) {
  const RobotDescription r = urdf_robot();
  WorldSpec spec;
  EXPECT_THROW(World(r, spec, 0), std::invalid_argument);
  EXPECT_THROW(World(r, spec, World::kMaxRobots + 1), std::invalid_argument);
  World w(r, spec, 3);
  EXPECT_EQ(w.robot_count(), 3);
  const std::vector<RobotPose2D> starts = {{-1, 0, 0}, {0, 1, M_PI / 2}, {1, -1, M_PI}};
  w.reset(starts, stance(), Vec3(0, 0, 0));
  const std::vector<RobotPose2D> two = {{-1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(w.reset(two, stance(), Vec3(0, 0, 0)), std::invalid_argument);
  for (int k = 0; k < 250; ++k)
    w.step();  // 2 s
  for (int i = 0; i < 3; ++i) {
    const Truth t = w.truth(i);
    EXPECT_FALSE(t.fell) << i;
    EXPECT_NEAR(t.body.translation().x(), starts[static_cast<size_t>(i)].x_m, 0.01) << i;
    EXPECT_NEAR(t.body.translation().y(), starts[static_cast<size_t>(i)].y_m, 0.01) << i;
    EXPECT_NEAR(
        std::remainder(t.heading_rad - starts[static_cast<size_t>(i)].heading_rad, 2 * M_PI), 0,
        0.02)
        << i;
  }
  EXPECT_LT(std::fabs(w.frame_pose(2, "camera").translation().x() - 1), 0.2);
  EXPECT_FALSE(w.touching(0, 1));
}

// A robot walking into another pushes it (they collide) and the walker stops short of
// walking through it; the same start walked alone goes further.
TEST(Robots, ARobotWalkingIntoAnotherIsStoppedByIt) {
  const RobotDescription r = urdf_robot();
  WorldSpec spec;
  World alone(r, spec, 1);
  alone.reset(RobotPose2D{-0.5, 0, 0}, stance(), Vec3(5, 5, 0));
  const double free_x = walk_first(alone, 6)[0].body.translation().x();
  World w(r, spec, 2);
  const std::vector<RobotPose2D> starts = {{-0.5, 0, 0}, {0, 0, M_PI / 2}};
  w.reset(starts, stance(), Vec3(5, 5, 0));
  bool touched = false;
  gait::WalkEngine engine(gait::RobotModel{}, gait::GaitParams{});
  for (int k = 0; k < 750; ++k) {  // 6 s, the same walk as walk_first
    gait::WalkInput in;
    in.command = gait::StepCommand::kMoveForward;
    w.set_targets(0, engine.step(in).joints);
    w.step();
    touched = touched || w.touching(0, 1);
    EXPECT_EQ(w.touching(0, 1), w.touching(1, 0));
  }
  EXPECT_TRUE(touched);
  const double walker_x = w.truth(0).body.translation().x();
  EXPECT_GT(free_x, 0.3);  // alone it walked past where the other robot stands
  EXPECT_LT(walker_x, free_x - 0.1);
  EXPECT_FALSE(w.touching(0, 0));
}

TEST(Robots, TheBallRemembersWhoTouchedItLast) {
  const RobotDescription r = urdf_robot();
  WorldSpec spec;
  World w(r, spec, 2);
  const std::vector<RobotPose2D> starts = {{2, 1, 0}, {-0.3, 0, 0}};
  w.reset(starts, stance(), Vec3(0, 0, 0));
  EXPECT_EQ(w.ball_last_touched_by(), -1);
  w.kick_ball(Vec3(-1.0, 0, 0));  // rolls into robot 1
  for (int k = 0; k < 200 && w.ball_last_touched_by() < 0; ++k)
    w.step();
  EXPECT_EQ(w.ball_last_touched_by(), 1);
  ASSERT_TRUE(w.place_ball(Vec3(1, -1, 0)));
  EXPECT_EQ(w.ball_last_touched_by(), -1);
  // place_ball refuses a spot within 0.3 m of any robot, not only robot 0.
  EXPECT_FALSE(w.place_ball(Vec3(-0.2, 0.1, 0)));
}

TEST(Robots, AFallenRobotIsStoodUpAloneAndTheRunsStayIdentical) {
  const RobotDescription r = urdf_robot();
  WorldSpec spec;
  auto run = [&] {
    World w(r, spec, 2);
    const std::vector<RobotPose2D> starts = {{-1, 0, 0}, {1, 0, M_PI}};
    w.reset(starts, stance(), Vec3(0, 0, 0));
    walk_first(w, 1.0);
    w.stand_robot(1, {1.5, 0.5, 0.3}, stance());
    return walk_first(w, 1.0);
  };
  const std::vector<Truth> a = run(), b = run();
  EXPECT_NEAR(a[1].body.translation().x(), 1.5, 0.01);
  EXPECT_NEAR(a[1].body.translation().y(), 0.5, 0.01);
  EXPECT_NEAR(a[1].heading_rad, 0.3, 0.02);
  EXPECT_FALSE(a[1].fell);
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::memcmp(a[i].body.data(), b[i].body.data(), sizeof(double) * 16), 0) << i;
}

// The referee stands a robot up wherever the ball is -- even pressed against a post (a ball
// in contact with a post is, by the start check, "inside" it: that once ended a match).
TEST(Robots, ARobotIsStoodUpWhileTheBallPressesIntoAPost) {
  const RobotDescription r = urdf_robot();
  WorldSpec spec;
  World w(r, spec, 1);
  const FieldSpec& f = spec.field;
  const double post_x = -(f.length_m / 2 + f.post_radius_m), post_y = f.goal_width_m / 2;
  const double rb = spec.ball.radius_m;
  w.reset(RobotPose2D{-1, 0, 0}, stance(), Vec3(post_x + f.post_radius_m + rb + 0.01, post_y, 0));
  w.kick_ball(Vec3(-1.0, 0, 0));  // into the post
  double nearest = 1;
  for (int k = 0; k < 10; ++k) {
    w.step();
    const Vec3 b = w.truth().ball;
    nearest = std::min(nearest, std::hypot(b.x() - post_x, b.y() - post_y) - f.post_radius_m);
  }
  EXPECT_LT(nearest, rb);  // it touched (pressed into) the post
  EXPECT_NO_THROW(w.stand_robot(0, {-1.5, 0.5, 0}, stance()));
  EXPECT_THROW(w.stand_robot(0, {NAN, 0, 0}, stance()), std::runtime_error);
}

// The camera: a robot between it and the ball hides the ball; beside the line it does not,
// and it is reported with its team and its direction.
TEST(Robots, AnotherRobotHidesTheBallAndIsSeenWithItsTeam) {
  CameraSpec cam;
  FieldSpec field;
  Pose camera = Pose::Identity();
  camera.translation() = Vec3(-1, 0, 0.2);
  const Vec3 ball(0, 0, 0.042);
  const RobotObstacle between{-0.5, 0, 1};
  const VisionReading hidden = observe_exact(cam, camera, ball, 0.042, field, {&between, 1});
  EXPECT_FALSE(hidden.ball_seen);
  ASSERT_EQ(hidden.num_robots, 1);
  EXPECT_EQ(hidden.robots[0].team, 1);
  EXPECT_NEAR(hidden.robots[0].bearing_rad, 0, 1e-9);
  EXPECT_NEAR(hidden.robots[0].size_px, cam.focal_px * 0.2 / 0.5, 1e-6);
  const RobotObstacle beside{-0.5, 0.2, 0};
  const VisionReading seen = observe_exact(cam, camera, ball, 0.042, field, {&beside, 1});
  EXPECT_TRUE(seen.ball_seen);
  ASSERT_EQ(seen.num_robots, 1);
  EXPECT_NEAR(seen.robots[0].bearing_rad, std::atan2(0.2, 0.5), 1e-3);
  // Without robots the reading is what it always was; a robot behind the camera is not seen.
  const RobotObstacle behind{-1.5, 0, 0};
  const VisionReading none = observe_exact(cam, camera, ball, 0.042, field, {&behind, 1});
  EXPECT_TRUE(none.ball_seen);
  EXPECT_EQ(none.num_robots, 0);
  // A nearer robot hides a farther one behind it; the nearest comes first.
  const std::vector<RobotObstacle> row = {{0.5, 0, 1}, {-0.5, 0, 0}};
  const VisionReading r = observe_exact(cam, camera, ball, 0.042, field, row);
  ASSERT_EQ(r.num_robots, 1);
  EXPECT_EQ(r.robots[0].team, 0);
}

}  // namespace
}  // namespace quadfuzz::sim
