// The simulated robot: the URDF loads and agrees with the gait's kinematic model, hinge
// angles have the URDF's signs, the robot stands in the gait's stance for 30 s, runs are
// bit-identical, and broken URDFs are rejected naming the element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::sim {
namespace {

const std::string kUrdf = std::string(QF_SOURCE_DIR) + "/models/quadfuzz_ers7.urdf";

RobotDescription robot() {
  auto r = load_robot(kUrdf);
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];
  return *r.robot;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Urdf, LoadsWithThePlausibleMassAndTheFifteenJoints) {
  const RobotDescription r = robot();
  EXPECT_NEAR(r.total_mass_kg(), 1.6, 0.05);
  EXPECT_EQ(r.links.size(), 16u);  // body + 4 x (hip, thigh, shin) + neck, pan link, head
  for (size_t k = 0; k < r.joints.size(); ++k)
    EXPECT_EQ(r.joints[k].name, kJointNames[k]);
  ASSERT_NE(r.frame("camera"), nullptr);
  EXPECT_EQ(r.links[static_cast<size_t>(r.frame("camera")->link)].name, "head");
  // The joint limits are the gait model's (docs/architecture.md §7).
  const gait::RobotModel model;
  for (int k = 0; k < 15; ++k) {
    EXPECT_NEAR(r.joints[static_cast<size_t>(k)].lower_rad, model.limit(k).min_rad, 1e-6) << k;
    EXPECT_NEAR(r.joints[static_cast<size_t>(k)].upper_rad, model.limit(k).max_rad, 1e-6) << k;
  }
}

// Paw positions from the simulator's bodies (built from the URDF) equal the gait's FK.
TEST(Urdf, KinematicsAgreeWithTheGaitModel) {
  const RobotDescription r = robot();
  const gait::RobotModel model;
  const char* shins[] = {"lf_shin", "rf_shin", "lh_shin", "rh_shin"};
  const double poses[][3] = {{0.3, 0.2, 0.5}, {-0.4, 0.1, 1.0}, {0.0, 0.0, 0.0}, {1.2, 0.6, -0.2}};
  WorldSpec spec;
  spec.physics.gravity_m_s2 = 0;
  World w(r, spec);
  for (const auto& v : poses) {
    std::array<double, 15> q{};
    for (int leg = 0; leg < 4; ++leg)
      for (int j = 0; j < 3; ++j)
        q[static_cast<size_t>(leg * 3 + j)] = v[j];
    w.reset({0.5, -0.3, 0.7}, q, {2, 1, 0});
    const Pose body_inv = w.truth().body.inverse();
    for (int leg = 0; leg < 4; ++leg) {
      const gait::Leg l = static_cast<gait::Leg>(leg);
      const gait::Vec3 expected = gait::LegKinematics(model, l).forward({v[0], v[1], v[2]});
      const Vec3 paw = body_inv * w.frame_pose(shins[leg]) * Vec3(0, 0, -model.leg(l).lower_m);
      EXPECT_LT((paw - expected).norm(), 1e-9) << "leg " << leg;
    }
    // The hinges report the angles the robot was placed at, with the URDF's signs.
    const JointState js = w.joints();
    for (int k = 0; k < 12; ++k)
      EXPECT_NEAR(js.position_rad[static_cast<size_t>(k)], q[static_cast<size_t>(k)], 1e-9) << k;
  }
}

TEST(Urdf, CheckUrdfAcceptsTheModel) {
  const std::string cmd = "check_urdf '" + kUrdf + "' > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

struct StandRun {
  std::vector<Truth> truth;
  bool diverged = false;
  int64_t end_utime = 0;
};

// The gait's stance held for `seconds` of sim time, sampled every 100 ms.
StandRun stand(double seconds, uint64_t seed) {
  const RobotDescription r = robot();
  WorldSpec spec;
  spec.seed = seed;
  World w(r, spec);
  const gait::WalkEngine walk(gait::RobotModel{}, gait::GaitParams{});
  const gait::JointArray stance = walk.stance_pose();
  w.reset({-1.0, 0.5, 0.3}, stance, {1.0, -0.5, 0});
  w.set_targets(stance);
  StandRun run;
  const int steps = static_cast<int>(std::lround(seconds / spec.physics.step_s));
  const int every = static_cast<int>(std::lround(0.1 / spec.physics.step_s));
  for (int k = 0; k < steps; ++k) {
    w.step();
    if (k % every == 0) run.truth.push_back(w.truth());
    if (w.diverged()) {
      run.diverged = true;
      break;
    }
  }
  run.end_utime = w.utime();
  return run;
}

TEST(World, StandsUprightInTheGaitStanceFor30Seconds) {
  const StandRun run = stand(30.0, 1);
  ASSERT_FALSE(run.diverged);
  const gait::GaitParams p;
  for (const Truth& t : run.truth) {
    ASSERT_FALSE(t.fell) << "at " << t.utime * 1e-6 << " s";
    // Body at the stance height (paw centre stance_height below the shoulders, paw radius
    // 10 mm), level, not drifting, and nothing below the ground.
    ASSERT_NEAR(t.body.translation().z(), p.stance_height_m + 0.010, 0.005) << t.utime;
    ASSERT_LT(std::fabs(t.roll_rad), 0.02);
    ASSERT_LT(std::fabs(t.pitch_rad), 0.02);
    ASSERT_NEAR(t.ball.z(), 0.042, 0.001);  // the ball rests on the ground
  }
  // Standing still, the body must not creep (QuickStep at 40 iterations crept 0.18 mm/s:
  // its friction was not converged). Bound it.
  const Vec3 drift = run.truth.back().body.translation() - run.truth.front().body.translation();
  EXPECT_LT(drift.head<2>().norm() / 30.0, 0.25e-3) << "creep, m/s";
  EXPECT_EQ(run.end_utime, 30'000'000);  // the clock: whole steps of whole microseconds
}

// The gait driving the simulated robot in lockstep: one walk-engine tick per 8 physics
// steps. Measures over `seconds` after a 2 s start (standing 1 s, then the command).
struct Walked {
  double forward_mm_s = 0, lateral_mm_s = 0, yaw_deg_s = 0, max_tilt_rad = 0;
  double min_height_m = 1, max_heading_dev_deg = 0;
  bool fell = false, diverged = false;
};

Walked walk(gait::StepCommand c, double seconds) {
  const RobotDescription r = robot();
  WorldSpec spec;
  World w(r, spec);
  gait::WalkEngine engine(gait::RobotModel{}, gait::GaitParams{});
  w.reset({0, 0, 0}, engine.stance_pose(), {2.0, 1.5, 0});
  const int per_tick = static_cast<int>(std::lround(engine.params().tick_s / spec.physics.step_s));
  const int settle = static_cast<int>(std::lround(2.0 / spec.physics.step_s));
  const int total = settle + static_cast<int>(std::lround(seconds / spec.physics.step_s));
  const int stand_steps = settle / 2;
  Walked out;
  Truth start;
  double heading = 0, last_raw = 0;  // unwrapped heading
  for (int k = 0; k < total; ++k) {
    if (k % per_tick == 0) {
      gait::WalkInput in;
      in.command = k < stand_steps ? gait::StepCommand::kStop : c;
      w.set_targets(engine.step(in).joints);
    }
    w.step();
    const Truth t = w.truth();
    double d = t.heading_rad - last_raw;
    d -= 2 * M_PI * std::round(d / (2 * M_PI));
    heading += d;
    last_raw = t.heading_rad;
    if (w.diverged()) {
      out.diverged = true;
      return out;
    }
    out.fell = out.fell || t.fell;
    if (k == settle) start = t;
    if (k >= settle) {
      out.max_tilt_rad =
          std::max({out.max_tilt_rad, std::fabs(t.roll_rad), std::fabs(t.pitch_rad)});
      out.min_height_m = std::min(out.min_height_m, t.body.translation().z());
      if (c != gait::StepCommand::kTurnLeft && c != gait::StepCommand::kTurnRight)
        out.max_heading_dev_deg =
            std::max(out.max_heading_dev_deg, std::fabs(heading) * 180 / M_PI);
    }
    if (k == settle) heading = 0;
  }
  const Truth t = w.truth();
  const Vec3 d = t.body.translation() - start.body.translation();
  out.forward_mm_s = d.x() / seconds * 1000;
  out.lateral_mm_s = d.y() / seconds * 1000;
  out.yaw_deg_s = heading * 180 / M_PI / seconds;
  return out;
}

TEST(Walking, ForwardAtLeast150MillimetresPerSecondWithASteadyHeading) {
  const Walked m = walk(gait::StepCommand::kMoveForward, 8.0);
  ASSERT_FALSE(m.diverged);
  EXPECT_FALSE(m.fell);
  EXPECT_GE(m.forward_mm_s, 150.0);
  EXPECT_LT(std::fabs(m.lateral_mm_s), 30.0);
  EXPECT_LT(m.max_heading_dev_deg, 10.0);  // over 8 s, about 1.4 m
  EXPECT_LT(m.max_tilt_rad, 0.15);
  EXPECT_GT(m.min_height_m, 0.08);  // nothing sinks into the ground
}

TEST(Walking, TurnsTheCommandedWay) {
  const Walked l = walk(gait::StepCommand::kTurnLeft, 4.0);
  const Walked r = walk(gait::StepCommand::kTurnRight, 4.0);
  ASSERT_FALSE(l.diverged || r.diverged);
  EXPECT_FALSE(l.fell || r.fell);
  EXPECT_GT(l.yaw_deg_s, 20.0);  // counter-clockwise
  EXPECT_LT(r.yaw_deg_s, -20.0);
  EXPECT_LT(std::fabs(l.forward_mm_s), 40.0);  // on the spot
}

TEST(Walking, BackwardWalksBackAndStopStops) {
  const Walked b = walk(gait::StepCommand::kBackward, 4.0);
  ASSERT_FALSE(b.diverged);
  EXPECT_FALSE(b.fell);
  EXPECT_LT(b.forward_mm_s, -50.0);
  const Walked s = walk(gait::StepCommand::kStop, 4.0);
  ASSERT_FALSE(s.diverged);
  EXPECT_FALSE(s.fell);
  EXPECT_LT(std::fabs(s.forward_mm_s), 1.0);
  EXPECT_LT(std::fabs(s.lateral_mm_s), 1.0);
  EXPECT_LT(std::fabs(s.yaw_deg_s), 0.5);
}

// The paw kick (gait::KickParams) in ODE: a ball at rest against the chest, in front of the
// kicking paw, goes well over a metre nearly straight ahead, and the robot stays up. With the
// joints' speed limits of the URDF: about 1.2 m/s off the paw, where the trot's push moves
// the ball at walking speed (0.16 m/s).
struct Kicked {
  double forward_m = 0, left_m = 0, top_speed_m_s = 0;
  bool fell = false;
  uint32_t kicks = 0;
};
Kicked paw_kick(gait::StepCommand kick, double ball_y_m) {
  const RobotDescription r = robot();
  WorldSpec spec;
  World w(r, spec);
  gait::WalkEngine engine(gait::RobotModel{}, gait::GaitParams{});
  w.reset({0, 0, 0}, engine.stance_pose(), {0.155, ball_y_m, spec.ball.radius_m});
  const int per_tick = physics_steps_per_tick(spec.physics.step_s, 0.008);
  Kicked out;
  for (int tick = 0; tick < 125 * 5; ++tick) {
    gait::WalkInput in;
    in.command = tick < 50 ? gait::StepCommand::kStop : kick;
    in.head_rad = {-0.5, 0, 0.3};  // looking down at the ball
    w.set_targets(engine.step(in).joints);
    for (int i = 0; i < per_tick; ++i) {
      w.step();
      const Truth t = w.truth();
      out.fell = out.fell || t.fell;
      out.top_speed_m_s = std::max(out.top_speed_m_s, t.ball_velocity.head<2>().norm());
    }
  }
  const Truth t = w.truth();
  out.forward_m = t.ball.x() - 0.155;  // the robot stands where it was, facing +x
  out.left_m = t.ball.y() - ball_y_m;
  out.kicks = engine.kicks();
  return out;
}

TEST(PawKick, SendsABallInFrontOfThePawOverAMetreNearlyStraight) {
  for (const double side : {1.0, -1.0}) {
    const Kicked k = paw_kick(
        side > 0 ? gait::StepCommand::kKickLeft : gait::StepCommand::kKickRight, side * 0.04);
    EXPECT_EQ(k.kicks, 1u);
    EXPECT_FALSE(k.fell);
    EXPECT_GT(k.forward_m, 1.2) << side;
    EXPECT_GT(k.top_speed_m_s, 1.0) << side;
    EXPECT_LT(std::fabs(std::atan2(k.left_m, k.forward_m)), 10.0 * M_PI / 180) << side;
  }
}

TEST(World, RunsAreBitIdenticalForTheSameSeed) {
  const StandRun a = stand(3.0, 7), b = stand(3.0, 7);
  ASSERT_EQ(a.truth.size(), b.truth.size());
  for (size_t i = 0; i < a.truth.size(); ++i) {
    ASSERT_EQ(std::memcmp(a.truth[i].body.data(), b.truth[i].body.data(), sizeof(double) * 16), 0)
        << i;
    ASSERT_EQ(a.truth[i].ball, b.truth[i].ball);
  }
}

// A goal is the whole ball over the goal line, between the posts, in front of the back wall
// and under the crossbar.
TEST(GoalTest, InsideOnTheLineAtThePostBesideBehindAndAbove) {
  for (const char* preset : {"legged2005", "legged2004"}) {
    const FieldSpec f = *FieldSpec::preset_named(preset);
    const double r = BallSpec{}.radius_m, line = f.length_m / 2, half_w = f.goal_width_m / 2;
    auto in = [&](double x, double y, double z = 0.042) { return ball_in_goal(f, r, {x, y, z}); };
    EXPECT_TRUE(in(line + r + 0.01, 0.0)) << preset;                   // just wholly over
    EXPECT_TRUE(in(line + f.goal_depth_m - r, half_w - r)) << preset;  // deep in a corner
    EXPECT_FALSE(in(line + r - 0.001, 0.0)) << preset;                 // touching the line
    EXPECT_FALSE(in(line, 0.0)) << preset;                             // on it
    // Against a post from inside (centre within the posts) and from outside.
    EXPECT_TRUE(in(line + r + 0.01, half_w - f.post_radius_m - r)) << preset;
    EXPECT_FALSE(in(line + r + 0.01, half_w + f.post_radius_m + r)) << preset;
    EXPECT_FALSE(in(line + 0.1, -(half_w + 0.1))) << preset;  // beside the goal
    // Behind the back wall: the ball of `sim --seed 6` went round the post to (3085.6,
    // 399.95) mm, within the posts' y but behind the goal.
    EXPECT_FALSE(in(line + f.goal_depth_m + r, 0.0)) << preset;
    EXPECT_FALSE(in(3.0856, 0.39995)) << preset;
    EXPECT_FALSE(in(line + 0.1, 0.0, f.goal_height_m + r)) << preset;  // on the roof
    EXPECT_FALSE(in(-(line + r + 0.01), 0.0)) << preset;               // the own goal
  }
}

// Out of play: wholly over a touch line, or over a goal line but into the opponent goal.
TEST(GoalTest, OutOfPlayOverATouchOrGoalLineButNotIntoAGoal) {
  const FieldSpec f = *FieldSpec::preset_named("legged2005");
  const double r = BallSpec{}.radius_m, line = f.length_m / 2, side = f.width_m / 2;
  auto out = [&](double x, double y) { return ball_out_of_play(f, r, {x, y, r}); };
  EXPECT_FALSE(out(0, 0));
  EXPECT_FALSE(out(0, side + r - 0.001));  // on the touch line
  EXPECT_TRUE(out(0, -(side + r + 0.001)));
  EXPECT_FALSE(out(line + r - 0.001, 1.0));  // on the goal line beside the goal
  EXPECT_TRUE(out(line + r + 0.001, 1.0));
  EXPECT_TRUE(out(-(line + r + 0.001), -1.0));
  EXPECT_FALSE(out(line + 0.1, 0.0));                       // in the goal: a goal, not an out
  EXPECT_TRUE(out(-(line + 0.1), 0.0));                     // in the own goal: out
  EXPECT_TRUE(out(line + f.goal_depth_m + r, 0.0));         // behind the back wall
  EXPECT_TRUE(out(line + 0.1, f.goal_width_m / 2 + 0.05));  // beside the goal
}

// A kick-off: the ball back on a spot, the robot and the clock as they were, the goal flag
// cleared; a spot under the robot waits.
TEST(World, PlaceBallPutsItAtRestOnItsSpotButNotUnderTheRobot) {
  const RobotDescription r = robot();
  World w(r, WorldSpec{});
  const gait::WalkEngine walk(gait::RobotModel{}, gait::GaitParams{});
  w.reset({0, 0, 0}, walk.stance_pose(), Vec3(1.0, 0, 0));
  for (int i = 0; i < 50; ++i)
    w.step();
  const int64_t t = w.utime();
  const Vec3 body = w.truth().body.translation();
  w.kick_ball(Vec3(1, 0, 0));
  EXPECT_FALSE(w.place_ball(Vec3(0.1, 0.05, 0)));  // under the body
  EXPECT_GT(w.truth().ball_velocity.norm(), 0.5);  // nothing done
  EXPECT_TRUE(w.place_ball(Vec3(-1.0, 0.5, 0)));
  EXPECT_EQ(w.utime(), t);
  EXPECT_NEAR(w.truth().ball.x(), -1.0, 1e-9);
  EXPECT_NEAR(w.truth().ball.y(), 0.5, 1e-9);
  EXPECT_EQ(w.truth().ball_velocity.norm(), 0.0);
  EXPECT_FALSE(w.truth().scored);
  EXPECT_EQ(w.truth().body.translation(), body);
  EXPECT_THROW(w.place_ball(Vec3(NAN, 0, 0)), std::runtime_error);
}

TEST(World, ScoringNeedsTheBallWhollyOverTheLineBetweenThePosts) {
  const RobotDescription r = robot();
  World w(r, WorldSpec{});
  const gait::WalkEngine walk(gait::RobotModel{}, gait::GaitParams{});
  const double half = w.spec().field.length_m / 2, rad = w.spec().ball.radius_m;
  w.reset({0, 0, 0}, walk.stance_pose(), {half + rad + 0.01, 0.1, 0});
  EXPECT_TRUE(w.truth().scored);
  w.reset({0, 0, 0}, walk.stance_pose(), {half + rad - 0.01, 0.1, 0});  // on the line
  EXPECT_FALSE(w.truth().scored);
  w.reset({0, 0, 0}, walk.stance_pose(), {half + 0.1, 0.5, 0});  // beside the post
  EXPECT_FALSE(w.truth().scored);
  w.reset({0, 0, 0}, walk.stance_pose(), {half + w.spec().field.goal_depth_m + 0.1, 0.0, 0});
  EXPECT_FALSE(w.truth().scored);  // behind the goal
}

// A ball that was in the goal stays a goal when it rolls out again (off the back wall, or
// kicked out here); reset() starts afresh.
TEST(World, AGoalStandsWhenTheBallLeavesTheGoalAgain) {
  const RobotDescription r = robot();
  World w(r, WorldSpec{});
  const gait::WalkEngine walk(gait::RobotModel{}, gait::GaitParams{});
  const FieldSpec& f = w.spec().field;
  w.reset({0, 0, 0}, walk.stance_pose(), {f.length_m / 2 + 0.15, 0.0, 0});
  w.set_targets(walk.stance_pose());
  w.step();
  ASSERT_TRUE(w.truth().scored);
  w.kick_ball(Vec3(-1.5, 0, 0));
  for (int k = 0; k < 100; ++k)
    w.step();
  const Truth t = w.truth();
  EXPECT_LT(t.ball.x(), f.length_m / 2 - 0.1);  // back on the field
  EXPECT_TRUE(t.scored);
  w.reset({0, 0, 0}, walk.stance_pose(), t.ball);
  EXPECT_FALSE(w.truth().scored);
}

// A kicked ball rolls out against the rolling resistance rho N: a rolling sphere decelerates
// at 5/7 g rho / r, so from v it stops after v^2 / (2 a). Both solvers, and neither reports
// a solver problem on the way (ODE's own rolling rows made the exact solver's LCP degenerate
// at rest).
TEST(World, AKickedBallRollsOutAgainstItsRollingResistance) {
  for (const auto solver : {PhysicsSpec::Solver::kDantzig, PhysicsSpec::Solver::kQuickStep}) {
    const RobotDescription r = robot();
    WorldSpec spec;
    spec.physics.solver = solver;
    if (solver == PhysicsSpec::Solver::kQuickStep) spec.physics.step_s = 0.001;
    World w(r, spec);
    const gait::WalkEngine walk(gait::RobotModel{}, gait::GaitParams{});
    const Vec3 start(-1.0, 0.5, 0);
    w.reset({1.5, -1.0, 0}, walk.stance_pose(), start);
    w.set_targets(walk.stance_pose());
    for (int k = 0; k < 50; ++k)
      w.step();  // settle on the ground
    const uint64_t messages = World::solver_messages();
    const double v = 1.0;
    w.kick_ball(Vec3(v * 0.8, v * 0.6, 0));
    const BallSpec& b = spec.ball;
    const double a = 5.0 / 7.0 * spec.physics.gravity_m_s2 * b.rolling_friction / b.radius_m;
    const double t_stop = v / a;
    const int steps = static_cast<int>((t_stop + 2.0) / spec.physics.step_s);
    for (int k = 0; k < steps; ++k)
      w.step();
    const Truth t = w.truth();
    const Vec3 d = t.ball - start;
    const double rolled = std::hypot(d.x(), d.y());
    EXPECT_NEAR(rolled, v * v / (2 * a), 0.05 * v * v / (2 * a)) << static_cast<int>(solver);
    EXPECT_NEAR(std::atan2(d.y(), d.x()), std::atan2(0.6, 0.8), 0.01);  // straight on
    EXPECT_LT(t.ball_velocity.norm(), 1e-3);                            // at rest
    EXPECT_EQ(World::solver_messages(), messages) << World::last_solver_message();
  }
}

// Starts ODE cannot take, or that lie off the pitch, are named; a world refuses the first
// kind with an exception instead of aborting in ODE's assertions.
TEST(World, StartsOffThePitchOrInsideAPostAreNamed) {
  WorldSpec spec;  // legged2005: lines at 2700 / 1800 mm, carpet 300 mm beyond
  const RobotPose2D home{-1.0, 0, 0};
  EXPECT_TRUE(start_problems(spec, home, Vec3(0.5, 0, 0)).empty());
  EXPECT_TRUE(start_problems(spec, {2.99, 2.09, 0}, Vec3(-2.99, -2.09, 0)).empty());
  auto first = [&](const RobotPose2D& r, const Vec3& b) {
    const auto p = start_problems(spec, r, b);
    return p.empty() ? std::string() : p.front();
  };
  EXPECT_EQ(first({3.01, 0, 0}, Vec3(0.5, 0, 0)),
            "robot: start (3010.0, 0.0) mm is off the pitch (the carpet is |x| <= 3000 mm, |y| "
            "<= 2100 mm)");
  EXPECT_EQ(first({std::nan(""), 0, 0}, Vec3(0.5, 0, 0)),
            "robot: the start pose must be finite and within 1 km");
  EXPECT_EQ(first({0, 0, 7}, Vec3(0.5, 0, 0)), "robot: the start heading must be within +-360 deg");
  EXPECT_EQ(
      first(home, Vec3(0.5, 50, 0)),
      "ball: start (500.0, 50000.0) mm is off the pitch (the carpet is |x| <= 3000 mm, |y| <= "
      "2100 mm)");
  // The post at (2720, 400) mm, radius 20 mm; the ball's radius 42 mm.
  EXPECT_EQ(first(home, Vec3(2.72, 0.4, 0)),
            "ball: start (2720.0, 400.0) mm overlaps a goal post at (2720.0, 400.0) mm (the ball's "
            "radius is 42 mm)");
  EXPECT_NE(first(home, Vec3(2.72, 0.4 - 0.061, 0)), "");
  EXPECT_EQ(first(home, Vec3(2.72, 0.4 - 0.063, 0)), "");  // just clear of it
  EXPECT_EQ(first(home, Vec3(2.85, 0.0, 0)), "");          // inside the goal, clear of its walls
  EXPECT_NE(first(home, Vec3(2.85, 0.39, 0)).find("overlaps a goal wall"), std::string::npos);
  // legged2004: inside the walls, the ball clear of them by its radius.
  spec.field = *FieldSpec::preset_named("legged2004");
  const double hy = spec.field.width_m / 2 + spec.field.wall_margin_m;
  EXPECT_EQ(first(home, Vec3(0, hy - 0.05, 0)), "");
  EXPECT_NE(first(home, Vec3(0, hy - 0.03, 0)).find("off the pitch"), std::string::npos);

  // The world: a ball parked far off (walks without a ball) is fine; a post is not.
  const RobotDescription r = robot();
  World w(r, WorldSpec{});
  JointArray stance{};
  EXPECT_NO_THROW(w.reset(home, stance, Vec3(50, 50, 0)));
  try {
    w.reset(home, stance, Vec3(2.72, 0.4, 0));
    ADD_FAILURE() << "a ball inside a post was placed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps a goal post"), std::string::npos) << e.what();
  }
  EXPECT_THROW(w.reset({std::nan(""), 0, 0}, stance, Vec3(0.5, 0, 0)), std::runtime_error);
}

TEST(World, FieldPresets) {
  const auto f4 = FieldSpec::preset_named("legged2004");
  ASSERT_TRUE(f4);
  EXPECT_TRUE(f4->walls);
  EXPECT_DOUBLE_EQ(f4->length_m, 4.2);
  const auto f5 = FieldSpec::preset_named("legged2005");
  ASSERT_TRUE(f5);
  EXPECT_FALSE(f5->walls);
  EXPECT_DOUBLE_EQ(f5->goal_width_m, 0.8);
  EXPECT_FALSE(FieldSpec::preset_named("legged1999"));
}

// The shipped URDF with its first `from` replaced by `to`, loaded as "broken.urdf".
RobotLoad broken_urdf(const std::string& from, const std::string& to) {
  std::string s = read(kUrdf);
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return load_robot_from_string(s, "broken.urdf");
}

// Whether one of the load's errors contains `text`.
bool has_error(const RobotLoad& r, const std::string& text) {
  for (const auto& e : r.errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

// Each broken URDF is rejected with an error naming the file and the element.
TEST(Urdf, BrokenFilesNameTheElement) {
  RobotLoad r = broken_urdf("<sphere radius=\"0.01\"/>", "<mesh filename=\"paw.stl\"/>");
  EXPECT_FALSE(r.robot);
  EXPECT_TRUE(has_error(
      r, "broken.urdf: link 'lf_shin': collision geometry must be a box, sphere or cylinder"));
  r = broken_urdf("<joint name=\"head_nod\" type=\"revolute\">",
                  "<joint name=\"head_nod\" type=\"continuous\">");
  EXPECT_TRUE(has_error(r, "joint 'head_nod': only revolute and fixed joints are simulated"));
  EXPECT_TRUE(has_error(r, "joint 'head_nod' is missing"));
  r = broken_urdf("<joint name=\"rh_j3\"", "<joint name=\"rh_knee\"");
  EXPECT_TRUE(has_error(r, "joint 'rh_knee': not one of the robot's 15 joints"));
  r = broken_urdf("<robot name=\"quadfuzz_ers7\">",
                  "<robot name=\"quadfuzz_ers7\"><link name=\"x\">");
  EXPECT_FALSE(r.robot);
  EXPECT_TRUE(has_error(r, "broken.urdf: not a valid URDF"));
  EXPECT_TRUE(
      has_error(load_robot("/nonexistent.urdf"), "/nonexistent.urdf: cannot open for reading"));
}

// Numbers ODE would abort on (dMassCheck, dxNormalize4) are errors naming the element.
TEST(Urdf, InertiasAndOriginsOdeCannotTakeAreErrors) {
  auto says = [](const RobotLoad& r, const std::string& text) {
    EXPECT_FALSE(r.robot);
    return has_error(r, text);
  };
  const std::string body_inertia =
      "<inertia ixx=\"1.156e-03\" ixy=\"0\" ixz=\"0\" iyy=\"2.900e-03\" iyz=\"0\" "
      "izz=\"3.256e-03\"/>";
  const std::string pd = "broken.urdf: link 'body': inertia must be positive definite";
  for (const char* bad : {"<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>",
                          "<inertia ixx=\"-1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"2.9e-3\" iyz=\"0\" "
                          "izz=\"3.2e-3\"/>",
                          // symmetric with positive diagonal, yet indefinite
                          "<inertia ixx=\"1e-3\" ixy=\"5e-3\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" "
                          "izz=\"1e-3\"/>",
                          // positive definite, but one moment exceeds the sum of the other two
                          "<inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" "
                          "izz=\"3e-3\"/>",
                          "<inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" "
                          "izz=\"1e-3\"/>"})
    EXPECT_TRUE(says(broken_urdf(body_inertia, bad), pd)) << bad;
  EXPECT_TRUE(says(broken_urdf("<origin xyz=\"0.065 0.0625 0\" rpy=\"0 0 0\"/>",
                               "<origin xyz=\"1e300 0.0625 0\" rpy=\"0 0 0\"/>"),
                   "broken.urdf: joint 'lf_j1': origin must be finite and within 10 m"));
  EXPECT_TRUE(says(broken_urdf("<origin xyz=\"0.065 0.0625 0\" rpy=\"0 0 0\"/>",
                               "<origin xyz=\"0.065 0.0625 0\" rpy=\"inf 0 0\"/>"),
                   "broken.urdf: not a valid URDF"));  // urdfdom's own check
  EXPECT_TRUE(says(broken_urdf("<mass value=\"0.7500\"/>", "<mass value=\"1e300\"/>"),
                   "link 'body': mass must be >= 0 and <= 1000 kg"));
}

}  // namespace
}  // namespace quadfuzz::sim
