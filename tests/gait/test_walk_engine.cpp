// The walk engine's tick: trot timing, stride length, smooth command changes, rejected
// plans, head clipping, and no heap allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "walk_input.hpp"

namespace quadfuzz::gait {
namespace {

using test::cmd;

// A command's mirror image walks the mirror image of its velocity (forward the same, sideways
// and turning the other way), mirrors back to itself, and swaps the kicks' paws.
TEST(StepCommands, TheMirrorImageWalksTheMirroredVelocity) {
  const GaitParams p;
  for (int k = 0; k < kNumStepCommands; ++k) {
    const StepCommand c = static_cast<StepCommand>(k);
    const BodyVelocity v = command_velocity(p, c), m = command_velocity(p, mirror(c));
    EXPECT_EQ(mirror(mirror(c)), c) << to_string(c);
    EXPECT_DOUBLE_EQ(m.vx_m_s, v.vx_m_s) << to_string(c);
    EXPECT_DOUBLE_EQ(m.vy_m_s, -v.vy_m_s) << to_string(c);
    EXPECT_DOUBLE_EQ(m.yaw_rad_s, -v.yaw_rad_s) << to_string(c);
  }
  EXPECT_EQ(mirror(StepCommand::kKickLeft), StepCommand::kKickRight);
  EXPECT_EQ(mirror(StepCommand::kKickRight), StepCommand::kKickLeft);
}

// SPRINT walks MF's direction and trim at the sprint speed, MF's speed when that is 0, within
// the velocity limits (the stroke limit scales it), and is its own mirror image.
TEST(StepCommands, TheSprintIsMfAtTheSprintSpeed) {
  GaitParams p;
  p.forward_trim_rad_s = 0.02;
  EXPECT_STREQ(to_string(StepCommand::kSprint), "SPRINT");
  EXPECT_EQ(mirror(StepCommand::kSprint), StepCommand::kSprint);
  EXPECT_TRUE(is_valid(StepCommand::kSprint));
  EXPECT_FALSE(is_walk(StepCommand::kSprint));  // not among the FLCs' nine
  EXPECT_EQ(walks_as(StepCommand::kSprint),
            StepCommand::kMoveForward);  // where only they are known
  EXPECT_EQ(walks_as(StepCommand::kSideLeft), StepCommand::kSideLeft);
  const BodyVelocity s = command_velocity(p, StepCommand::kSprint);
  EXPECT_DOUBLE_EQ(s.vx_m_s, p.sprint_m_s);
  EXPECT_GT(s.vx_m_s, command_velocity(p, StepCommand::kMoveForward).vx_m_s);
  EXPECT_DOUBLE_EQ(s.vy_m_s, 0);
  EXPECT_DOUBLE_EQ(s.yaw_rad_s, p.forward_trim_rad_s);
  p.sprint_m_s = 0;
  EXPECT_EQ(command_velocity(p, StepCommand::kSprint),
            command_velocity(p, StepCommand::kMoveForward));
  p.sprint_m_s = 1.0;  // beyond max_vx_m_s: the limits cut it to what the strokes allow
  const WalkEngine engine(RobotModel{}, p);
  const BodyVelocity cut =
      limit_velocity(p, command_velocity(p, StepCommand::kSprint), engine.homes());
  EXPECT_LE(cut.vx_m_s, p.max_vx_m_s + 1e-12);
  EXPECT_GT(cut.vx_m_s, command_velocity(p, StepCommand::kMoveForward).vx_m_s);
}

TEST(PatternGenerator, TrotDiagonalsInPhasePairsInAntiphase) {
  PatternGenerator pg(60, GaitPattern::kTrot);
  for (int t = 0; t < 200; ++t, pg.advance()) {
    EXPECT_EQ(pg.leg_tick(Leg::kLeftFront), pg.leg_tick(Leg::kRightHind));
    EXPECT_EQ(pg.leg_tick(Leg::kRightFront), pg.leg_tick(Leg::kLeftHind));
    EXPECT_EQ((pg.leg_tick(Leg::kLeftFront) + 30) % 60, pg.leg_tick(Leg::kRightFront));
  }
}

TEST(PatternGenerator, WalkIsAQuarterCycleApartInLateralSequence) {
  PatternGenerator pg(60, GaitPattern::kWalk);
  // Stance starts (leg tick 0) in the order LH, LF, RH, RF, 15 ticks apart.
  int start[4] = {-1, -1, -1, -1};
  for (int t = 0; t < 60; ++t, pg.advance())
    for (Leg l : kAllLegs)
      if (pg.leg_tick(l) == 0) start[index(l)] = t;
  EXPECT_EQ(start[index(Leg::kLeftHind)], 0);
  EXPECT_EQ(start[index(Leg::kLeftFront)], 15);
  EXPECT_EQ(start[index(Leg::kRightHind)], 30);
  EXPECT_EQ(start[index(Leg::kRightFront)], 45);
}

TEST(Blend, MovesAlongTheStraightLineWithinThePerCycleLimits) {
  GaitParams p;  // with the hand-tuned trot's blending and arcs (config/gait.toml)
  p.max_dv_m_s = 0.12;
  p.max_dyaw_rad_s = 1.0;
  p.arc_forward_m_s = 0.14;
  p.arc_turn_rad_s = 0.6;
  const BodyVelocity mf{0.20, 0, 0}, lt{0, 0, 1.2};
  const BodyVelocity v = blend_toward(p, mf, lt);
  // The binding limit is the speed change (0.12 of 0.20): 60 % of the way, every component.
  const double f = p.max_dv_m_s / 0.20;
  EXPECT_NEAR(v.vx_m_s, 0.20 * (1 - f), 1e-12);
  EXPECT_NEAR(v.yaw_rad_s, 1.2 * f, 1e-12);
  EXPECT_LE(std::fabs(v.yaw_rad_s - mf.yaw_rad_s), p.max_dyaw_rad_s + 1e-12);
  // Never a mix faster than both ends (with max_dyaw 0.3 the per-component step made
  // (0.2, 0, 0.3) on MF -> LF: full speed and half the turn, and the clipper had to act).
  const BodyVelocity lf{p.arc_forward_m_s, 0, p.arc_turn_rad_s};
  BodyVelocity w = mf;
  for (int i = 0; i < 5; ++i) {
    w = blend_toward(p, w, lf);
    EXPECT_LE(w.vx_m_s, mf.vx_m_s + 1e-12);
    // On the segment: the turn is the same fraction of the way as the speed.
    EXPECT_NEAR((w.vx_m_s - mf.vx_m_s) / (lf.vx_m_s - mf.vx_m_s), w.yaw_rad_s / lf.yaw_rad_s,
                1e-12);
  }
  EXPECT_EQ(w, lf);
  EXPECT_EQ(blend_toward(p, lf, lf), lf);
}

TEST(WalkEngine, StandsInTheStanceWithoutClipping) {
  WalkEngine w(RobotModel{}, GaitParams{});
  const JointArray stance = w.stance_pose();
  for (int t = 0; t < 200; ++t) {
    const WalkOutput o = w.step(cmd(StepCommand::kStop));
    ASSERT_FALSE(o.plan_rejected);
    for (int j = 0; j < kNumLegJoints; ++j)
      ASSERT_NEAR(o.joints[j], stance[j], 1e-12);
    ASSERT_EQ(o.clipped, 0);
  }
}

// Stride (paw displacement over one stance) equals commanded speed x stance time, once the
// velocity has blended up to the command.
TEST(WalkEngine, StrideEqualsSpeedTimesStanceTime) {
  const GaitParams p;
  WalkEngine w(RobotModel{}, p);
  for (int t = 0; t < 10 * p.cycle_ticks; ++t)
    w.step(cmd(StepCommand::kMoveForward));
  EXPECT_NEAR(w.step(cmd(StepCommand::kMoveForward)).velocity.vx_m_s, p.forward_m_s, 1e-12);
  // Follow the left-front paw through one whole stance (leg tick 0 .. liftoff).
  while (w.pattern().leg_tick(Leg::kLeftFront) != 0)
    w.step(cmd(StepCommand::kMoveForward));
  const Vec3 start = w.paw(Leg::kLeftFront).position;
  double x_prev = start.x();
  const int stance_ticks = static_cast<int>(std::lround(p.duty * p.cycle_ticks));
  for (int t = 0; t < stance_ticks; ++t) {
    const PawState s = w.paw(Leg::kLeftFront);
    ASSERT_TRUE(s.on_ground);
    ASSERT_LE(s.position.x(), x_prev + 1e-15);  // moving backward relative to the body
    x_prev = s.position.x();
    w.step(cmd(StepCommand::kMoveForward));
  }
  const Vec3 end = w.paw(Leg::kLeftFront).position;  // first tick of the swing = stance end
  EXPECT_NEAR(start.x() - end.x(), p.forward_m_s * p.stance_s(), 1e-12);
  EXPECT_NEAR(start.y() - end.y(), 0, 1e-12);
}

// The odometry the engine reports is what its paws on the ground do: at every tick the mean
// over the stance legs of the body velocity their strokes carry (a paw in stance moves at
// -v relative to the body when the body does not turn), in the trot and in the walk, while
// the commands change every cycle; and a trot's new velocity reaches the ground half a
// cycle after it is blended.
TEST(WalkEngine, TheStanceVelocityIsWhatThePawsOnTheGroundDo) {
  const StepCommand straight[] = {StepCommand::kMoveForward, StepCommand::kBackward,
                                  StepCommand::kSideLeft, StepCommand::kSideRight,
                                  StepCommand::kStop};
  for (GaitPattern pattern : {GaitPattern::kTrot, GaitPattern::kWalk}) {
    GaitParams p;
    p.pattern = pattern;
    if (pattern == GaitPattern::kWalk) p.duty = 0.75;
    WalkEngine w(RobotModel{}, p);
    const int liftoff = static_cast<int>(std::lround(p.duty * p.cycle_ticks));
    std::mt19937 rng(7);
    StepCommand c = StepCommand::kStop;
    int moving_ticks = 0;
    for (int t = 0; t < 40 * p.cycle_ticks; ++t) {
      if (t % p.cycle_ticks == 0) c = straight[rng() % 5];
      double sx = 0, sy = 0;
      int n = 0;
      std::array<int, kNumLegs> lt{};
      for (Leg l : kAllLegs) {
        lt[static_cast<size_t>(index(l))] = w.pattern().leg_tick(l);
        const int k = lt[static_cast<size_t>(index(l))];
        if (k > 0 && k < liftoff) {  // in stance: its stroke as of before this tick
          const Vec3 v = w.paw(l).velocity / p.cycle_s();
          sx -= v.x();
          sy -= v.y();
          ++n;
        }
      }
      const WalkOutput o = w.step(cmd(c));
      for (Leg l : kAllLegs)
        if (lt[static_cast<size_t>(index(l))] == 0) {  // touched down this tick
          const Vec3 v = w.paw(l).velocity / p.cycle_s();
          sx -= v.x();
          sy -= v.y();
          ++n;
        }
      ASSERT_GT(n, 0);
      ASSERT_NEAR(o.stance_velocity.vx_m_s, sx / n, 1e-12) << "tick " << t;
      ASSERT_NEAR(o.stance_velocity.vy_m_s, sy / n, 1e-12) << "tick " << t;
      ASSERT_EQ(o.stance_velocity.yaw_rad_s, 0.0);
      moving_ticks += std::fabs(o.stance_velocity.vx_m_s) + std::fabs(o.stance_velocity.vy_m_s) > 0;
    }
    EXPECT_GT(moving_ticks, 10 * p.cycle_ticks);  // the commands did move it
  }
  // From standing, MF in a trot: the blend at the cycle's start, the ground half a cycle on.
  const GaitParams p;
  WalkEngine w(RobotModel{}, p);
  for (int t = 0; t < p.cycle_ticks; ++t) {
    const WalkOutput o = w.step(cmd(StepCommand::kMoveForward));
    EXPECT_GT(o.velocity.vx_m_s, 0);
    EXPECT_EQ(o.stance_velocity.vx_m_s, t < p.cycle_ticks / 2 ? 0.0 : o.velocity.vx_m_s)
        << "tick " << t;
  }
}

// A tilted body (nose down) stands its paws on the ground it sees rising toward the front,
// front and hind paws at their own neutral points, and strokes along that ground.
TEST(WalkEngine, ATiltedBodyStandsAndStrokesAlongTheGround) {
  GaitParams p;
  p.body_tilt_rad = 0.05;
  p.home_dx_front_m = 0.02;
  p.home_dx_hind_m = -0.01;
  ASSERT_TRUE(WalkEngine::check(RobotModel{}, p).empty());
  WalkEngine w(RobotModel{}, p);
  const RobotModel m;
  const Vec3 lf = w.homes()[index(Leg::kLeftFront)], lh = w.homes()[index(Leg::kLeftHind)];
  EXPECT_NEAR(lf.x(), m.shoulder_x_m + 0.02, 1e-12);
  EXPECT_NEAR(lh.x(), -m.shoulder_x_m - 0.01, 1e-12);
  EXPECT_NEAR(lf.z(), -p.stance_height_m + lf.x() * std::tan(0.05), 1e-12);
  EXPECT_NEAR(lh.z(), -p.stance_height_m + lh.x() * std::tan(0.05), 1e-12);
  for (int t = 0; t < 10 * p.cycle_ticks; ++t)
    w.step(cmd(StepCommand::kMoveForward));
  while (w.pattern().leg_tick(Leg::kLeftFront) != 0)
    w.step(cmd(StepCommand::kMoveForward));
  const Vec3 a = w.paw(Leg::kLeftFront).position;
  w.step(cmd(StepCommand::kMoveForward));
  const Vec3 b = w.paw(Leg::kLeftFront).position;
  EXPECT_LT(b.x(), a.x());                                               // backward under the body
  EXPECT_NEAR((b.z() - a.z()) / (b.x() - a.x()), std::tan(0.05), 1e-9);  // along the ground
}

// Turning on the spot, each paw's stance path (from the engine, tick by tick) is a chord
// perpendicular to its position about the body centre, swept clockwise relative to the body
// (the body turns counter-clockwise over it).
TEST(WalkEngine, TurningStrokesAreTangentialAboutTheBodyCentre) {
  const GaitParams p;
  WalkEngine w(RobotModel{}, p);
  for (int t = 0; t < 10 * p.cycle_ticks; ++t)
    w.step(cmd(StepCommand::kTurnLeft));
  for (Leg l : kAllLegs) {
    while (w.pattern().leg_tick(l) != 0)
      w.step(cmd(StepCommand::kTurnLeft));
    const Vec3 start = w.paw(l).position;
    const int stance_ticks = static_cast<int>(std::lround(p.duty * p.cycle_ticks));
    for (int t = 0; t < stance_ticks; ++t)
      w.step(cmd(StepCommand::kTurnLeft));
    const Vec3 end = w.paw(l).position;
    const Vec3 chord = end - start, mid = 0.5 * (start + end);
    ASSERT_GT(chord.norm(), 0.01) << index(l);
    EXPECT_NEAR(chord.dot(Vec3(mid.x(), mid.y(), 0)) / (chord.norm() * mid.head<2>().norm()), 0,
                1e-9)
        << index(l);
    EXPECT_LT(mid.x() * chord.y() - mid.y() * chord.x(), 0) << index(l);
  }
}

// Any sequence of command changes: no joint target moves more than the rate limit per tick,
// and the gait itself is smooth enough that the rate limiter rarely has to act.
TEST(WalkEngine, CommandChangesNeverJumpTheJoints) {
  const RobotModel model;
  const GaitParams p;
  WalkEngine w(model, p);
  JointClipper ref(model, p.tick_s);  // for the per-joint step limits
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, kNumStepCommands - 1);
  std::uniform_int_distribution<int> hold(1, 80);
  JointArray prev = w.stance_pose();
  double worst_ratio = 0;
  int ticks = 0;
  while (ticks < 20000) {
    const auto c = static_cast<StepCommand>(pick(rng));
    for (int k = hold(rng); k > 0; --k, ++ticks) {
      const WalkOutput o = w.step(cmd(c));
      ASSERT_FALSE(o.plan_rejected) << "unreachable under " << to_string(c);
      for (int j = 0; j < kNumJoints; ++j) {
        // The output as the servos get it: within the rate limit (the clipper's job, checked
        // end to end so that a walk engine bypassing its clipper fails here).
        const double d = std::fabs(o.joints[j] - prev[j]);
        ASSERT_LE(d, ref.max_step_rad(j) + 1e-12) << "joint " << j << " at tick " << ticks;
        worst_ratio = std::max(worst_ratio, d / ref.max_step_rad(j));
        ASSERT_TRUE(std::isfinite(o.joints[j]));
      }
      prev = o.joints;
    }
  }
  // The gait itself stays within the servo limits: the clipper never had to act.
  EXPECT_EQ(w.clip_stats().limit_clips, 0u);
  EXPECT_EQ(w.clip_stats().rate_clips, 0u);
  EXPECT_GT(worst_ratio, 0.5);  // and it did move, at more than half the speed limit
}

// Every one-step command, held: no joint reaches its limits or its speed limit.
TEST(WalkEngine, EveryCommandWalksWithinTheServoLimits) {
  for (int c = 0; c < kNumStepCommands; ++c) {
    WalkEngine w(RobotModel{}, GaitParams{});
    for (int t = 0; t < 2000; ++t)
      ASSERT_FALSE(w.step(cmd(static_cast<StepCommand>(c))).plan_rejected);
    EXPECT_EQ(w.clip_stats().rate_clips + w.clip_stats().limit_clips, 0u)
        << to_string(static_cast<StepCommand>(c));
  }
}

TEST(WalkEngine, UnreachablePlanIsRejectedAndTheLastSafeTargetsHeld) {
  GaitParams p;
  WalkEngine w(RobotModel{}, p);
  // A body the legs cannot reach: the stance is higher than the legs are long.
  GaitParams tall = p;
  tall.stance_height_m = 0.20;
  EXPECT_TRUE(WalkEngine::check(RobotModel{}, p).empty());
  const auto errors = WalkEngine::check(RobotModel{}, tall);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0],
            "gait: the stance of leg 0 (stance_height_m, body_tilt_rad, home_dx_*_m, home_dy_m) is "
            "unreachable: out of reach");
  WalkEngine t(RobotModel{}, tall);
  const WalkOutput o = t.step(cmd(StepCommand::kStop));
  EXPECT_TRUE(o.plan_rejected);
  EXPECT_EQ(o.ik_status, IkStatus::kTooFar);
  EXPECT_EQ(t.unreachable_ticks(), 1u);
  // The held targets are the start-up pose (the clipper's last output), not NaN.
  for (double q : o.joints)
    EXPECT_TRUE(std::isfinite(q));
  const WalkOutput o2 = t.step(cmd(StepCommand::kMoveForward));
  EXPECT_TRUE(o2.plan_rejected);
  EXPECT_EQ(o2.joints, o.joints);
  EXPECT_EQ(t.unreachable_ticks(), 2u);
  // A reachable gait is never rejected.
  WalkEngine ok(RobotModel{}, p);
  EXPECT_FALSE(ok.step(cmd(StepCommand::kMoveForward)).plan_rejected);
}

TEST(WalkEngine, HeadTargetsAreClipped) {
  const RobotModel model;
  WalkEngine w(model, GaitParams{});
  WalkInput in = cmd(StepCommand::kStop);
  in.head_rad = {deg(20), deg(200), std::nan("")};  // tilt above +3, pan beyond 93, NaN nod
  JointArray last{};
  for (int t = 0; t < 400; ++t)
    last = w.step(in).joints;
  EXPECT_DOUBLE_EQ(last[kHeadTilt], model.head_tilt.max_rad);
  EXPECT_DOUBLE_EQ(last[kHeadPan], model.head_pan.max_rad);
  EXPECT_DOUBLE_EQ(last[kHeadNod], 0.0);  // held where it was
  EXPECT_GT(w.clip_stats().non_finite, 0u);
  EXPECT_GT(w.clip_stats().limit_clips, 0u);
}

TEST(WalkEngine, OmnidirectionalVelocityIsLimited) {
  const GaitParams p;
  WalkEngine w(RobotModel{}, p);
  WalkInput in;
  in.velocity = BodyVelocity{5.0, -3.0, 9.0};
  BodyVelocity v;
  for (int t = 0; t < 40 * p.cycle_ticks; ++t)
    v = w.step(in).velocity;
  EXPECT_LE(std::fabs(v.vx_m_s), p.max_vx_m_s + 1e-12);
  EXPECT_LE(std::fabs(v.vy_m_s), p.max_vy_m_s + 1e-12);
  EXPECT_LE(std::fabs(v.yaw_rad_s), p.max_yaw_rad_s + 1e-12);
  for (Leg l : kAllLegs)
    EXPECT_LE(stroke_for(v, w.homes()[index(l)], p.stance_s()).norm(), p.max_stroke_m + 1e-12);
  in.velocity = BodyVelocity{std::nan(""), 0, 0};
  EXPECT_FALSE(w.step(in).plan_rejected);
}

TEST(WalkEngine, TickAllocatesNothing) {
  WalkEngine w(RobotModel{}, GaitParams{});
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> pick(0, kNumStepCommands - 1);
  quadfuzz::test::AllocCounter::start();
  for (int t = 0; t < 5000; ++t)
    w.step(cmd(static_cast<StepCommand>(pick(rng))));
  EXPECT_EQ(quadfuzz::test::AllocCounter::stop(), 0u);
}

TEST(GaitParams, TheWalkNeedsThreeLegsOnTheGround) {
  GaitParams p;
  p.pattern = GaitPattern::kWalk;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0],
            "gait.duty: the walk pattern needs duty >= 0.75 (three legs on the ground)");
  p.duty = 0.75;
  EXPECT_TRUE(WalkEngine::check(RobotModel{}, p).empty());
  // With that duty at least three paws are on the ground at every tick of a walk.
  WalkEngine w(RobotModel{}, p);
  for (int t = 0; t < 4 * p.cycle_ticks; ++t) {
    const WalkOutput o = w.step(cmd(StepCommand::kMoveForward));
    int down = 0;
    for (bool g : o.on_ground)
      down += g;
    ASSERT_GE(down, 3) << "tick " << t;
  }
}

TEST(RobotModel, InvalidModelIsReportedAndReplacedByTheDefaults) {
  RobotModel m;
  m.j3 = {deg(10), deg(-10), deg(400)};  // inverted
  m.front.lower_m = -1;
  const auto e = WalkEngine::check(m, GaitParams{});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "robot.front.lower_m: expected a finite length > 0 m");
  EXPECT_EQ(e[1], "robot.j3: expected finite limits min < max (rad)");
  WalkEngine w(m, GaitParams{});  // falls back to the default model: still walks
  EXPECT_FALSE(w.step(cmd(StepCommand::kMoveForward)).plan_rejected);
  EXPECT_EQ(w.stance_pose(), WalkEngine(RobotModel{}, GaitParams{}).stance_pose());
}

TEST(GaitParams, ValidationNamesTheField) {
  GaitParams p;
  p.duty = 1.2;
  p.step_height_m = -1;
  const auto e = p.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "gait.duty: expected 0 < duty < 1");
  EXPECT_EQ(e[1], "gait.step_height_m: expected a finite value >= 0 m");
}

}  // namespace
}  // namespace quadfuzz::gait
