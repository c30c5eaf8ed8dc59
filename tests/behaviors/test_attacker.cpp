#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "synthetic.hpp"

namespace quadfuzz::behaviors {
namespace {

using gait::StepCommand;

ApproachBall shipped_flc(const char* file = QF_SOURCE_DIR "/config/approach_ball.fll") {
  auto r = fuzzy::read_fll_file(file);
  EXPECT_TRUE(r.spec.has_value());
  auto a = ApproachBall::build(*r.spec, nullptr);
  EXPECT_TRUE(a.has_value());
  return *a;
}

// The paper's aim: the attack at the goal the map remembers (shoot_by_pose off), for the tests
// of the map's goal.
AttackerParams aim_by_map() {
  AttackerParams p;
  p.shoot_by_pose = false;
  return p;
}

// Drives an attacker tick by tick: the ball (and the goal) fixed in the body frame, an
// exact camera at the head's current targets, one exposure every 4 ticks (~31 Hz).
struct Rig {
  AttackerParams params;
  Attacker attacker;
  int64_t utime = 0;
  int64_t tick = 0;
  explicit Rig(AttackerParams p = {}, const ApproachBall& flc = shipped_flc())
      : params(p), attacker(p, flc) {}

  std::optional<Odometry> pending;  // given with every decision (the controller's delay)

  AttackerOutput tick_once(const std::optional<Eigen::Vector3d>& ball,
                           const std::optional<Eigen::Vector3d>& goal, bool decide) {
    AttackerInput in;
    in.utime = utime;
    in.decide = decide;
    if (decide) in.pending = pending;
    if (tick % 4 == 0) {
      const HeadAngles h = attacker.head_targets();
      VisionFrame v = ball ? test::see(params.map, h, *ball, goal.has_value(),
                                       goal.value_or(Eigen::Vector3d::Zero()), utime)
                           : VisionFrame{};
      v.utime = utime;
      v.frame = static_cast<int32_t>(tick / 4);  // numbered as a camera numbers them
      v.head = h;
      in.vision = v;
    }
    ++tick;
    utime += 8000;
    return attacker.step(in);
  }
  /// One step (48 ticks), deciding on its first tick; returns the decision.
  AttackerOutput step(const std::optional<Eigen::Vector3d>& ball,
                      const std::optional<Eigen::Vector3d>& goal = std::nullopt) {
    const AttackerOutput d = tick_once(ball, goal, true);
    for (int i = 1; i < 48; ++i)
      tick_once(ball, goal, false);
    return d;
  }
};

const Eigen::Vector3d kFarBall(1.5, 0.0, -0.07), kNearBall(0.33, 0.0, -0.07);
const Eigen::Vector3d kGoalBehindBall(3.0, 0.0, 0), kGoalLeft(1.0, 2.0, 0);

TEST(Attacker, LooksForTheBallByScanningThenTurning) {
  Rig r;
  double min_pan = 0, max_pan = 0;
  AttackerOutput first = r.step(std::nullopt);
  EXPECT_EQ(r.attacker.state(), State::kLookForBall);
  EXPECT_EQ(first.command, StepCommand::kStop);  // one sweep first
  for (int s = 0; s < 16; ++s) {
    for (int i = 0; i < 48; ++i) {
      const AttackerOutput o = r.tick_once(std::nullopt, std::nullopt, i == 0);
      min_pan = std::min(min_pan, o.head.pan_rad);
      max_pan = std::max(max_pan, o.head.pan_rad);
      if (i == 0 && s > 11) {  // after the first sweep (4 s)
        EXPECT_EQ(o.command, StepCommand::kTurnLeft) << s;
      }
    }
  }
  EXPECT_LT(min_pan, -1.3);
  EXPECT_GT(max_pan, 1.3);
  EXPECT_EQ(r.attacker.num_transitions(), 0);
}

// A ball seen in one frame while the head sweeps (a glimpse: gone before the decision) is
// looked at where the map carries it for glimpse_look_s, not swept past; without the key
// the sweep goes on.
TEST(Attacker, ABallGlimpsedDuringTheSearchIsLookedAtNotSweptPast) {
  const Eigen::Vector3d ball(1.2, 0.9, -0.07);  // 37 deg to the left
  auto after_glimpse = [&](double glimpse_look_s, int steps) {
    AttackerParams p;
    p.look.glimpse_look_s = glimpse_look_s;
    Rig r(p);
    r.step(std::nullopt);
    for (int i = 0; i < 48; ++i)  // one exposure with the ball, 4 ticks into the step
      r.tick_once(i == 4 ? std::optional<Eigen::Vector3d>(ball) : std::nullopt, std::nullopt,
                  i == 0);
    for (int s = 0; s < steps; ++s)
      r.step(std::nullopt);
    EXPECT_EQ(r.attacker.state(), State::kLookForBall);  // not seen lately enough to approach
    return std::make_pair(r.attacker.head_mode(), r.attacker.head_targets());
  };
  const auto [looking, at] = after_glimpse(1.0, 2);
  EXPECT_EQ(looking, HeadMode::kTrackBall);
  EXPECT_NEAR(at.pan_rad, std::atan2(ball.y(), ball.x()), 0.1);  // there at the slew limit
  EXPECT_EQ(after_glimpse(1.0, 3).first, HeadMode::kScan);       // not found again within 1 s
  EXPECT_EQ(after_glimpse(0.0, 1).first, HeadMode::kScan);       // the key's default: sweep on
}

// With near_search_within_m a ball never seen, or lost far away, is searched for with far
// sweeps only; one lost near with the near and far sweeps; one lost under the chin (within
// too_close_m) with the close sweep while the robot backs off. A kick-off forgets both.
TEST(Attacker, TheSearchSweepsFarUnlessTheBallWasLostNear) {
  AttackerParams p;
  p.look.near_search_within_m = 0.6;
  auto lost_at = [&](std::optional<Eigen::Vector3d> ball, bool kick_off = false) {
    Rig r(p);
    if (ball) {
      r.step(*ball);
      r.step(*ball);
      EXPECT_NE(r.attacker.state(), State::kLookForBall);
      for (int s = 0; s < 6 && r.attacker.state() != State::kLookForBall; ++s)
        r.step(std::nullopt);  // lost: after ball_lost_s (1.5 s)
    }
    if (kick_off) r.attacker.restart(0, 0, 0, r.utime);  // the map reset: never seen again
    r.step(std::nullopt);
    EXPECT_EQ(r.attacker.state(), State::kLookForBall);
    return std::make_pair(r.attacker.head_mode(), r.attacker.head_targets());
  };
  const HeadParams h;
  const auto [never, never_head] = lost_at(std::nullopt);
  EXPECT_EQ(never, HeadMode::kScanFar);
  EXPECT_NEAR(never_head.tilt_rad, h.scan_tilt_far_rad, 1e-9);
  EXPECT_EQ(lost_at(kFarBall).first, HeadMode::kScanFar);
  const Eigen::Vector3d near_ball(0.5, 0.0, -0.07);  // within 0.6 m, beyond too_close_m
  EXPECT_EQ(lost_at(near_ball).first, HeadMode::kScan);
  EXPECT_EQ(lost_at(near_ball, true).first, HeadMode::kScanFar);
  EXPECT_EQ(lost_at(kNearBall).first, HeadMode::kScanClose);  // under the chin: backing off
  EXPECT_EQ(lost_at(kNearBall, true).first, HeadMode::kScanFar);
  p.look.near_search_within_m = 0;  // the default: near and far sweeps always
  EXPECT_EQ(lost_at(std::nullopt).first, HeadMode::kScan);
}

// A ball lost under the chin is backed off from; with back_off_close_scan the head sweeps
// the close arc meanwhile (low, narrow), the search's sweeps once the back-off is over.
TEST(Attacker, BackingOffFromABallLostCloseTheHeadSweepsClose) {
  auto lost_close = [](bool close_scan, int steps_after) {
    AttackerParams p;
    p.look.back_off_close_scan = close_scan;
    Rig r(p);
    const Eigen::Vector3d ball(0.25, 0.0, -0.07);
    r.step(ball);
    r.step(ball);
    for (int s = 0; s < 6 && r.attacker.state() != State::kLookForBall; ++s)
      r.step(std::nullopt);  // lost: after ball_lost_s (1.5 s)
    EXPECT_EQ(r.attacker.state(), State::kLookForBall);
    AttackerOutput o;
    for (int s = 0; s < steps_after; ++s)
      o = r.step(std::nullopt);
    return std::make_tuple(o.command, r.attacker.head_mode(), r.attacker.head_targets());
  };
  const HeadParams h;
  const auto [command, mode, head] = lost_close(true, 5);  // 1.9 s into the 6 s back-off
  EXPECT_EQ(command, StepCommand::kBackward);
  EXPECT_EQ(mode, HeadMode::kScanClose);
  EXPECT_NEAR(head.tilt_rad, h.scan_tilt_close_rad, 1e-9);
  EXPECT_LE(std::fabs(head.pan_rad), h.scan_close_pan_rad + 1e-9);
  EXPECT_EQ(std::get<1>(lost_close(true, 18)), HeadMode::kScan);  // 6.9 s: backed off
  EXPECT_EQ(std::get<0>(lost_close(false, 5)), StepCommand::kBackward);
  EXPECT_EQ(std::get<1>(lost_close(false, 5)), HeadMode::kScan);  // the key's default
}

TEST(Attacker, FindsTheBallThenApproachesItWithTheFlc) {
  Rig r;
  r.step(std::nullopt);
  r.step(kFarBall);  // seen during this step
  const AttackerOutput d = r.step(kFarBall);
  EXPECT_EQ(r.attacker.state(), State::kApproachBall);
  ASSERT_EQ(r.attacker.num_transitions(), 1);
  EXPECT_EQ(r.attacker.recent_transition(0).from, State::kLookForBall);
  EXPECT_EQ(r.attacker.recent_transition(0).to, State::kApproachBall);
  // The decision is the FLC's on the map's inputs: ball straight ahead and far: MF.
  const DecisionRecord& rec = r.attacker.record();
  EXPECT_TRUE(rec.flc_used);
  EXPECT_NEAR(rec.flc.theta_deg, 0, 0.5);
  EXPECT_NEAR(rec.flc.ball_px, 192 * 0.084 / 1.5, 1.5);
  EXPECT_EQ(d.command, StepCommand::kMoveForward);
  // A ball to the left, far: LF (the FLC's rule theta Left, size Small).
  r.step(Eigen::Vector3d(1.0, 0.8, -0.07));
  const AttackerOutput left = r.step(Eigen::Vector3d(1.0, 0.8, -0.07));
  EXPECT_GT(r.attacker.record().flc.theta_deg, 30);
  EXPECT_EQ(left.command, StepCommand::kLeftForward);
}

// A structure learner stands in for the rule table: it sees the inputs and firing
// strengths of every FLC decision, and its choice is executed; out of range, the FLC's own.
TEST(Attacker, AChooserPicksTheApproachCommandFromTheFiringStrengths) {
  struct Fixed : ApproachBall::Chooser {
    int answer = 0, calls = 0;
    double strength_sum = 0, ball_px = 0;
    int choose(const FlcInputs& in, const ApproachBall::Flc::Result& firing,
               const ApproachBall::Flc&) noexcept override {
      ++calls;
      strength_sum = firing.strength_sum;
      ball_px = in.ball_px;
      return answer;
    }
  } chooser;
  ApproachBall flc = shipped_flc();
  flc.set_chooser(&chooser);
  AttackerParams p;
  Attacker a(p, flc);
  int64_t utime = 0;
  auto step = [&](int chosen) {
    chooser.answer = chosen;
    gait::StepCommand c = StepCommand::kStop;
    for (int i = 0; i < 48; ++i, utime += 8000) {
      AttackerInput in;
      in.utime = utime;
      in.decide = i == 0;
      if (i % 4 == 0) {
        const HeadAngles h = a.head_targets();
        in.vision = test::see(p.map, h, kFarBall, false, Eigen::Vector3d::Zero(), utime);
        in.vision->head = h;
        in.vision->frame = static_cast<int32_t>(utime / 32000);
      }
      const AttackerOutput o = a.step(in);
      if (o.decided) c = o.command;
    }
    return c;
  };
  step(0);
  step(0);
  ASSERT_EQ(a.state(), State::kApproachBall);
  const int before = chooser.calls;
  // The shipped FLC's singletons: MF LF RF LT RT BACKWARD STOP.
  EXPECT_EQ(step(3), StepCommand::kTurnLeft);
  EXPECT_EQ(chooser.calls, before + 1);
  EXPECT_GT(chooser.strength_sum, 0);
  EXPECT_NEAR(chooser.ball_px, 192 * 0.084 / 1.5, 1.5);
  EXPECT_EQ(step(5), StepCommand::kBackward);
  EXPECT_EQ(step(99), StepCommand::kMoveForward);  // out of range: the FLC's MF
}

TEST(Attacker, ShortDropoutsKeepTheStateAndALostBallSendsItBackToLooking) {
  Rig r;
  r.step(kFarBall);
  r.step(kFarBall);
  ASSERT_EQ(r.attacker.state(), State::kApproachBall);
  // One step (0.38 s) without the ball: the local map carries it.
  r.step(std::nullopt);
  EXPECT_EQ(r.attacker.state(), State::kApproachBall);
  EXPECT_TRUE(r.attacker.map().ball().known);
  // Longer than ball_lost_s (1.5 s): back to LookForBall.
  for (int i = 0; i < 5; ++i)
    r.step(std::nullopt);
  EXPECT_EQ(r.attacker.state(), State::kLookForBall);
  // And recovery when it is seen again.
  r.step(kFarBall);
  r.step(kFarBall);
  EXPECT_EQ(r.attacker.state(), State::kApproachBall);
  EXPECT_EQ(r.attacker.recent_transition(0).from, State::kLookForBall);
  EXPECT_EQ(r.attacker.recent_transition(1).to, State::kLookForBall);
}

// The map carries the ball along the odometry its parameters choose: the commanded walk
// (the default: what the learned FLCs were made with) or the paws on the ground.
TEST(Attacker, TheMapCarriesTheBallAlongTheChosenOdometry) {
  for (MapOdometry which : {MapOdometry::kCommanded, MapOdometry::kStance}) {
    AttackerParams p;
    p.map.odometry = which;
    Rig r(p);
    r.step(kFarBall);
    ASSERT_TRUE(r.attacker.map().ball().known);
    const double x0 = r.attacker.map().ball().x_m;
    // Ten ticks without a frame: the paws say 10 mm forward a tick, the command 4 mm.
    for (int i = 0; i < 10; ++i) {
      AttackerInput in;
      in.utime = r.utime;
      in.odometry = {0.010, 0, 0};
      in.commanded = {0.004, 0, 0};
      r.utime += 8000;
      r.attacker.step(in);
    }
    EXPECT_NEAR(x0 - r.attacker.map().ball().x_m, which == MapOdometry::kStance ? 0.10 : 0.04,
                1e-9);
  }
}

TEST(Attacker, NearTheBallFacingTheGoalItKicksThenApproachesAgain) {
  Rig r;
  int kick_steps = 0;
  for (int s = 0; s < 12; ++s) {
    const AttackerOutput o = r.step(kNearBall, kGoalBehindBall);
    if (r.attacker.record().state == State::kKick) {
      EXPECT_EQ(o.command, StepCommand::kMoveForward);
      ++kick_steps;
    } else if (kick_steps > 0) {
      break;
    }
  }
  EXPECT_EQ(kick_steps, r.params.kick_steps);
  EXPECT_EQ(r.attacker.state(), State::kApproachBall);
}

// Looking through the actuation delay (predict_pending): a decision is taken on the map
// moved ahead by the motion still to execute. Kicking, a ball 16 deg to the right steers the
// walk kick right (RF) -- unless a turn to the right is pending, which brings it ahead: then
// the kick walks on (MF). Without the key, or with nothing pending, RF; the map itself stays
// as it is either way.
TEST(Attacker, LookingThroughTheDelayTheKickSteersWhereThePendingTurnBringsTheBall) {
  const double b = -16 * M_PI / 180;
  const Eigen::Vector3d right(0.33 * std::cos(b), 0.33 * std::sin(b), -0.07);
  auto kick = [&](bool predict, std::optional<Odometry> pending) {
    AttackerParams p = aim_by_map();
    p.predict_pending = predict;
    Rig r(p);
    for (int s = 0; s < 6 && r.attacker.state() != State::kKick; ++s)
      r.step(kNearBall, kGoalBehindBall);
    EXPECT_EQ(r.attacker.state(), State::kKick);
    r.step(right, kGoalBehindBall);  // the map's ball moves to the right
    r.pending = pending;
    const AttackerOutput o = r.step(right, kGoalBehindBall);
    EXPECT_EQ(r.attacker.state(), State::kKick);
    EXPECT_NEAR(r.attacker.map().ball().bearing_rad(), b, 0.02);
    return o.command;
  };
  const Odometry turning_right{0.0, 0.0, -0.4};
  EXPECT_EQ(kick(true, turning_right), StepCommand::kMoveForward);
  EXPECT_EQ(kick(true, std::nullopt), StepCommand::kRightForward);
  EXPECT_EQ(kick(false, turning_right), StepCommand::kRightForward);
}

TEST(Attacker, NearTheBallWithTheGoalOffToOneSideItOrbits) {
  Rig r(aim_by_map());
  r.step(kNearBall, kGoalLeft);
  r.step(kNearBall, kGoalLeft);
  const AttackerOutput o = r.step(kNearBall, kGoalLeft);
  EXPECT_EQ(r.attacker.state(), State::kAlignToGoal);
  EXPECT_GT(r.attacker.record().flc.alpha_deg, r.params.aligned_deg);
  // The goal left of the ball: step right, counter-clockwise about it seen from above.
  EXPECT_EQ(o.command, StepCommand::kSideRight);
  // Once ball and goal line up (the map needs a few exposures to move the goal): kick.
  for (int s = 0; s < 4 && r.attacker.state() != State::kKick; ++s)
    r.step(kNearBall, kGoalBehindBall);
  EXPECT_EQ(r.attacker.state(), State::kKick);
}

// A pass (the team layer's aim_at): the attack aims at a point on the pitch by the pose, not
// at the goal it sees -- the goal straight behind the ball, a mate 37 deg to the left: the
// approach's alpha is the mate's, so the robot orbits instead of kicking; aim_at_goal() and
// the goal's alpha again, and it kicks. The approach task never aims at a point.
TEST(Attacker, AimedAtAMateTheAttackOrbitsToItInsteadOfKickingAtTheGoal) {
  Rig r(aim_by_map());
  r.attacker.restart(0, 0, 0, 0);  // at the centre spot facing +x: the ball 0.33 m ahead
  const double ball_x = kNearBall.x();
  r.attacker.aim_at(ball_x + 1.0, 1.0);
  EXPECT_TRUE(r.attacker.aims_at_point());
  for (int s = 0; s < 3; ++s)
    r.step(kNearBall, kGoalBehindBall);
  // The mate's bearing by the pose (restarted within 0.1 m and 0.1 rad), the ball ahead.
  EXPECT_NEAR(r.attacker.record().flc.alpha_deg, std::atan2(1.0, ball_x + 1.0) * 180 / M_PI, 3);
  EXPECT_EQ(r.attacker.state(), State::kAlignToGoal);
  r.attacker.aim_at_goal();
  EXPECT_FALSE(r.attacker.aims_at_point());
  for (int s = 0; s < 3 && r.attacker.state() != State::kKick; ++s)
    r.step(kNearBall, kGoalBehindBall);
  EXPECT_NEAR(r.attacker.record().flc.alpha_deg, 0, 3);
  EXPECT_EQ(r.attacker.state(), State::kKick);
  AttackerParams approach;
  approach.task = Task::kApproach;
  Rig q(approach);
  q.attacker.aim_at(1.0, 1.0);
  EXPECT_FALSE(q.attacker.aims_at_point());
}

// Shoot by the pose: the attack aims at the opponent goal's centre where the pose puts it,
// not at the goal the map remembers -- the robot at the centre spot facing it, the map's goal
// 63 deg to the left (kGoalLeft): by the pose it is lined up and kicks; by the map it orbits.
TEST(Attacker, ShootingByThePoseAimsAtTheGoalWhereThePosePutsIt) {
  auto after = [](bool by_pose) {
    AttackerParams p;
    p.shoot_by_pose = by_pose;
    Rig r(p);
    r.attacker.restart(0, 0, 0, 0);
    for (int s = 0; s < 3; ++s)
      r.step(kNearBall, kGoalLeft);
    return std::make_pair(r.attacker.state(), r.attacker.record().flc.alpha_deg);
  };
  const auto [state, alpha] = after(true);
  EXPECT_EQ(state, State::kKick);
  EXPECT_NEAR(alpha, 0, 6);  // the pose within 0.1 rad
  const auto [map_state, map_alpha] = after(false);
  EXPECT_EQ(map_state, State::kAlignToGoal);
  EXPECT_GT(map_alpha, 40);
}

// Shooting by the pose, with corner_depth_m a ball beside the goal near its line is played
// back to the goal's front: the ball at (2.55, 0.6) m, the robot 0.33 m behind it facing +x;
// the goal's centre is 51 deg right of the ball, the point 0.6 m before the line 101 deg.
TEST(Attacker, ShootingByThePoseABallBesideTheGoalNearItsLineIsPlayedBackToTheFront) {
  auto alpha = [](double corner_depth_m, double ball_y) {
    AttackerParams p;
    p.corner_depth_m = corner_depth_m;
    Rig r(p);
    r.attacker.restart(2.55 - kNearBall.x(), ball_y, 0, 0);
    r.step(kNearBall, kGoalLeft);
    return r.attacker.record().flc.alpha_deg;
  };
  EXPECT_NEAR(alpha(0, 0.6), -51.3, 6);     // off: the goal's centre
  EXPECT_NEAR(alpha(0.3, 0.6), -101.3, 6);  // the goal's front
  EXPECT_NEAR(alpha(0.3, 0.3), -32.0, 6);   // before the goal's mouth: the goal
}

// Aiming by the pose with orbit_off_line_m, a ball that near the opponent goal line is orbited
// the way round that keeps the robot off the line: the ball 0.38 m before the line and 0.5 m
// left of the goal's axis, the robot on its goal-line side 20 deg right of +x from it, facing
// it. The goal's centre is 120 deg left of the ball (step right, the short way, through the
// line's side); with the rule it steps left, the long way round on the pitch. 1.5 m before
// the line (the ball 1 m left of the axis, the goal 160 deg left of it) the rule leaves
// alpha's side.
TEST(Attacker, NearTheGoalLineTheOrbitGoesRoundTheBallOnThePitchsSide) {
  auto command = [](double off_line_m, double ball_x, double ball_y) {
    AttackerParams p;
    p.orbit_off_line_m = off_line_m;
    Rig r(p);
    const double side = -20 * M_PI / 180, d = kNearBall.x();
    r.attacker.restart(ball_x + d * std::cos(side), ball_y + d * std::sin(side), side + M_PI, 0);
    AttackerOutput o;
    for (int s = 0; s < 3; ++s)
      o = r.step(kNearBall, kGoalLeft);
    EXPECT_EQ(r.attacker.state(), State::kAlignToGoal);
    EXPECT_GT(r.attacker.record().flc.alpha_deg, 100);
    return o.command;
  };
  EXPECT_EQ(command(0, 2.32, 0.5), StepCommand::kSideRight);   // off: alpha's side
  EXPECT_EQ(command(0.5, 2.32, 0.5), StepCommand::kSideLeft);  // not between ball and line
  EXPECT_EQ(command(0.5, 1.2, 1.0), StepCommand::kSideRight);  // far from the line
}

// kick_leaves_corner: a walk kick begun at a ball before the goal (lined up, the pose 0.65 m
// before the line) ends once the ball is beside the goal near its line (0.45 m left, 0.25 m
// from the line: the corner, whose aim is the goal's front, 45 deg off the kick); off, the
// kick runs on its steps.
TEST(Attacker, AWalkKickEndsWhenTheBallIsInTheCornerIfKickLeavesCorner) {
  for (const bool leave : {true, false}) {
    SCOPED_TRACE(testing::Message() << "kick_leaves_corner " << leave);
    AttackerParams p;
    p.kick_leaves_corner = leave;
    Rig r(p);
    r.attacker.restart(2.05, 0, 0, 0);
    for (int s = 0; s < 4 && r.attacker.state() != State::kKick; ++s)
      r.step(kNearBall, kGoalLeft);
    ASSERT_EQ(r.attacker.state(), State::kKick);
    const Eigen::Vector3d corner(0.40, 0.45, -0.07);
    for (int s = 0; s < 3; ++s)
      r.step(corner, kGoalLeft);
    if (leave)
      EXPECT_NE(r.attacker.state(), State::kKick);
    else
      EXPECT_EQ(r.attacker.state(), State::kKick);
  }
}

// With aim_margin_m the kick waits until the ball's path from it to the goal passes within
// the goal's opening less the margin: the goal 10 deg off the ball's line is inside 25 deg
// (aligned_deg) but, 2.7 m from the ball, outside the 6.4 deg of a 0.8 m goal less 0.1 m a
// side; 1 m from the ball the same 10 deg are within its 16.7.
TEST(Attacker, AimingAtTheGoalsOpeningTheKickWaitsForTheAngleTheGoalLeaves) {
  auto state_after = [](double margin_m, double goal_from_ball_m) {
    AttackerParams p = aim_by_map();
    p.aim_margin_m = margin_m;
    Rig r(p);
    const double a = 10 * M_PI / 180;
    const Eigen::Vector3d goal =
        kNearBall + goal_from_ball_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    for (int s = 0; s < 3; ++s)
      r.step(kNearBall, goal);
    return r.attacker.state();
  };
  EXPECT_EQ(state_after(-1, 2.7), State::kKick);  // the default: aligned_deg
  EXPECT_EQ(state_after(0.1, 2.7), State::kAlignToGoal);
  EXPECT_EQ(state_after(0.1, 1.0), State::kKick);
}

// Shooting by the pose, aim_margin_m looks at the opening between the posts from the ball
// where the pose puts it: the goal's centre 10 deg off the ball's line (the robot turned
// -10 deg from it, the ball 0.33 m ahead) is outside the opening 2.4 m out (0.3 m a side:
// 7.1 deg) and inside it 0.9 m out (18.4 deg); from the side, at 60 deg to the goal's axis and
// 0.9 m out, the opening is narrower than in front (10.3 deg): 5 deg fit, 15, within the
// frontal 18.4, do not.
TEST(Attacker, ShootingByThePoseTheKickWaitsForTheOpeningTheBallSeesBetweenThePosts) {
  auto state_after = [](double margin_m, double ball_to_goal_m, double side_deg, double off_deg) {
    AttackerParams p;
    p.aim_margin_m = margin_m;
    Rig r(p);
    const double side = side_deg * M_PI / 180, off = off_deg * M_PI / 180;
    const double bx = 2.7 - ball_to_goal_m * std::cos(side), by = ball_to_goal_m * std::sin(side);
    const double line = std::atan2(-by, 2.7 - bx) - off;  // the robot's heading, on the ball
    r.attacker.restart(bx - kNearBall.x() * std::cos(line), by - kNearBall.x() * std::sin(line),
                       line, 0);
    for (int s = 0; s < 3; ++s)
      r.step(kNearBall, kGoalLeft);
    return r.attacker.state();
  };
  EXPECT_EQ(state_after(-1, 2.4, 0, 10), State::kKick);  // the default: aligned_deg
  EXPECT_EQ(state_after(0.1, 2.4, 0, 10), State::kAlignToGoal);
  EXPECT_EQ(state_after(0.1, 0.9, 0, 10), State::kKick);
  EXPECT_EQ(state_after(0.1, 0.9, 60, 5), State::kKick);
  EXPECT_EQ(state_after(0.1, 0.9, 60, 15), State::kAlignToGoal);
}

// With the paw kick, shoot_within_m: the Kick state sets up a shot (it stands first) only
// where the pose puts the ball within that distance of the opponent goal's centre; further
// out it dribbles (the walk kick, straight on at a ball ahead). 0: it shoots from anywhere.
TEST(Attacker, TheAttackShootsOnlyWithinShootWithinOfTheGoalAndDribblesElsewhere) {
  auto kick_command = [](double shoot_within_m, double ball_to_goal_m) {
    AttackerParams p;
    p.kick.paw = true;
    p.shoot_within_m = shoot_within_m;
    Rig r(p);
    const double bx = 2.7 - ball_to_goal_m;  // on the goal's axis, the robot facing it
    r.attacker.restart(bx - kNearBall.x(), 0, 0, 0);
    for (int s = 0; s < 6 && r.attacker.record().state != State::kKick; ++s)
      r.step(kNearBall, kGoalLeft);
    EXPECT_EQ(r.attacker.record().state, State::kKick);
    return r.attacker.record().command;
  };
  EXPECT_EQ(kick_command(0, 2.4), StepCommand::kStop);  // setting up a shot from afar
  EXPECT_EQ(kick_command(1.2, 0.9), StepCommand::kStop);
  EXPECT_EQ(kick_command(1.2, 2.4), StepCommand::kMoveForward);  // dribbling it on
}

// The learned FLC fires no rule for a ball under the chin (its Large set ends before the
// size's range does), so it stands; 22 deg off the axis is not "facing" (20), so without
// the hand-over the FSM waited there for ever (seen in ODE: 70 s standing at the ball).
TEST(Attacker, AnApproachThatStandsNearTheBallOffTheAxisHandsOverToAlignToGoal) {
  const ApproachBall learned = shipped_flc(QF_SOURCE_DIR "/config/approach_learned.fll");
  const Eigen::Vector3d ball(0.2, 0.08, -0.07);
  for (const bool hands_over : {true, false}) {
    AttackerParams p;
    p.stand_hand_over_steps = hands_over ? 8 : 0;
    Rig r(p, learned);
    for (int s = 0; s < 12; ++s) {
      r.step(ball, kGoalLeft);
      if (s < 8) {
        EXPECT_NE(r.attacker.state(), State::kAlignToGoal) << s;  // it waits 8 steps
      }
    }
    EXPECT_GT(r.attacker.record().flc.theta_deg, p.facing_ball_deg);
    EXPECT_LT(r.attacker.map().ball().distance_m(), p.near_m);
    if (hands_over) {
      EXPECT_EQ(r.attacker.state(), State::kAlignToGoal);
      EXPECT_EQ(r.attacker.record().command, StepCommand::kTurnLeft);  // to the ball first
    } else {
      EXPECT_EQ(r.attacker.state(), State::kApproachBall);
      EXPECT_EQ(r.attacker.record().command, StepCommand::kStop);
      EXPECT_FALSE(r.attacker.record().rule_fired);
    }
  }
}

// A ball 1 m away at the robot's left side: the head pans to it, beyond where the learned
// FLC's Left set for theta ends (88.6 deg; its Right set reaches -90), so no rule fires and
// the approach stands (seen in matches for 10-14 s). With far_stand_turn_steps the robot
// turns toward it after that many such decisions; without, it stands.
TEST(Attacker, AnApproachThatStandsFarFromTheBallTurnsToIt) {
  const ApproachBall learned = shipped_flc(QF_SOURCE_DIR "/config/approach_learned.fll");
  const double side = 1.0;  // left
  for (const int turn_after : {2, 0}) {
    SCOPED_TRACE(testing::Message() << "turn after " << turn_after);
    AttackerParams p;
    p.far_stand_turn_steps = turn_after;
    Rig r(p, learned);
    const Eigen::Vector3d ball(-0.05, side * 1.0, -0.07);  // 93 deg to the side
    std::vector<StepCommand> commands;
    for (int s = 0; s < 6; ++s)
      commands.push_back(r.step(ball).command);
    ASSERT_EQ(r.attacker.state(), State::kApproachBall);
    EXPECT_GT(std::fabs(r.attacker.record().flc.theta_deg), 85);  // past the sets' ends
    EXPECT_FALSE(r.attacker.record().rule_fired);
    if (turn_after > 0) {
      EXPECT_EQ(commands.back(), side > 0 ? StepCommand::kTurnLeft : StepCommand::kTurnRight);
      EXPECT_GT(r.attacker.far_stand_turns(), 0);
    } else {
      EXPECT_EQ(commands.back(), StepCommand::kStop);
      EXPECT_EQ(r.attacker.far_stand_turns(), 0);
    }
  }
}

// The goal straight behind the robot as it faces a ball 1 m ahead (alpha -170 deg, the pose
// turned 170 deg from the goal): the learned FLC's alpha sets end at -163 deg, no rule fires.
// With far_stand_walk_deg the stand is answered by walking at the ball ahead; with 0, by a
// turn (theta's sign), which on the pitch swung the robot about the ball step after step.
TEST(Attacker, AnApproachThatStandsFarFromABallAheadWalksAtIt) {
  const ApproachBall learned = shipped_flc(QF_SOURCE_DIR "/config/approach_learned.fll");
  for (const double walk_deg : {20.0, 0.0}) {
    SCOPED_TRACE(testing::Message() << "walk within " << walk_deg);
    AttackerParams p;
    p.far_stand_walk_deg = walk_deg;
    Rig r(p, learned);
    r.attacker.restart(0, 0, 170 * M_PI / 180, 0);
    const Eigen::Vector3d ball(1.0, 0.0, -0.07);
    StepCommand last = StepCommand::kStop;
    for (int s = 0; s < 5; ++s)
      last = r.step(ball).command;
    ASSERT_EQ(r.attacker.state(), State::kApproachBall);
    EXPECT_LT(r.attacker.record().flc.alpha_deg, -163);
    EXPECT_FALSE(r.attacker.record().rule_fired);
    EXPECT_GT(r.attacker.far_stand_turns(), 0);
    EXPECT_EQ(last, walk_deg > 0 ? StepCommand::kMoveForward : StepCommand::kTurnLeft);
  }
}

// ApproachBall's MF is a SPRINT while the ball lies beyond sprint_beyond_m and within
// sprint_within_deg of straight ahead; nearer, further off the axis, or with the key at 0 it
// stays MF (the FLC's own command).
TEST(Attacker, TheWalkToAFarBallAheadIsASprint) {
  struct Case {
    double beyond_m, within_deg;
    Eigen::Vector3d ball;
    StepCommand expected;
  };
  const double a = 6 * M_PI / 180;  // 6 deg to the left
  const Eigen::Vector3d far_ahead(2.5, 0.0, -0.07), near_ahead(1.2, 0.0, -0.07),
      far_aside(2.5 * std::cos(a), 2.5 * std::sin(a), -0.07);
  for (const Case& c : {Case{1.5, 15, far_ahead, StepCommand::kSprint},
                        Case{1.5, 15, near_ahead, StepCommand::kMoveForward},
                        Case{0.0, 15, far_ahead, StepCommand::kMoveForward},
                        Case{1.5, 15, far_aside, StepCommand::kSprint},
                        Case{1.5, 3, far_aside, StepCommand::kMoveForward}}) {
    SCOPED_TRACE(testing::Message() << "beyond " << c.beyond_m << " within " << c.within_deg
                                    << " ball " << c.ball.transpose());
    AttackerParams p;
    p.sprint_beyond_m = c.beyond_m;
    p.sprint_within_deg = c.within_deg;
    Rig r(p);
    r.step(std::nullopt);
    r.step(c.ball);
    const AttackerOutput d = r.step(c.ball);
    ASSERT_EQ(r.attacker.state(), State::kApproachBall);
    EXPECT_EQ(r.attacker.record().command, c.expected);
    EXPECT_EQ(d.command, c.expected);
  }
}

TEST(Attacker, ApproachTaskEndsWhenTheFlcStopsAtTheBall) {
  AttackerParams p;
  p.task = Task::kApproach;
  Rig r(p);
  r.step(kNearBall, kGoalBehindBall);
  r.step(kNearBall, kGoalBehindBall);
  const AttackerOutput o = r.step(kNearBall, kGoalBehindBall);
  EXPECT_EQ(r.attacker.state(), State::kApproachBall);  // never aligns or kicks
  EXPECT_EQ(o.command, StepCommand::kStop);             // theta Zero, size Large, alpha Zero
  EXPECT_TRUE(r.attacker.record().done);
}

// Before the goal has been seen, the FLC's alpha is the configured one: 0 in the paper's
// form, where the hand FLC stops at the ball facing who knows where; 180 ("behind") keeps
// it from stopping until the goal is seen.
TEST(Attacker, AnUnseenGoalsAlphaIsTheConfiguredOne) {
  EXPECT_EQ(flc_inputs(LocalMap{}).alpha_deg, 0.0);
  EXPECT_EQ(flc_inputs(LocalMap{}, 180).alpha_deg, 180.0);
  for (const double unknown : {0.0, 180.0}) {
    AttackerParams p;
    p.task = Task::kApproach;
    p.unknown_goal_alpha_deg = unknown;
    Rig r(p);
    r.step(kNearBall);  // no goal in view, ever
    r.step(kNearBall);
    const AttackerOutput o = r.step(kNearBall);
    ASSERT_EQ(r.attacker.state(), State::kApproachBall) << unknown;
    EXPECT_FALSE(r.attacker.map().goal().known) << unknown;
    EXPECT_EQ(r.attacker.record().flc.alpha_deg, unknown);
    if (unknown == 0) {
      EXPECT_EQ(o.command, StepCommand::kStop);  // "aligned": done, with no goal seen
      EXPECT_TRUE(r.attacker.record().done);
    } else {
      EXPECT_NE(o.command, StepCommand::kStop);  // alpha Left (180): not done yet
      EXPECT_FALSE(r.attacker.record().done);
    }
  }
}

TEST(Attacker, GlancesAtTheGoalNearTheBallAndReturns) {
  Rig r;
  bool looked_up = false, back_on_ball = false;
  r.step(Eigen::Vector3d(0.5, 0, -0.07));
  double min_pan = 0, max_pan = 0;
  for (int i = 0; i < 48 * 14; ++i) {  // the goal is unknown: a sweep of up to 4 s
    const AttackerOutput o = r.tick_once(Eigen::Vector3d(0.5, 0, -0.07), std::nullopt, i % 48 == 0);
    if (o.head.tilt_rad > -0.05) looked_up = true;
    if (looked_up && !back_on_ball) {
      min_pan = std::min(min_pan, o.head.pan_rad);
      max_pan = std::max(max_pan, o.head.pan_rad);
    }
    if (looked_up && o.head.tilt_rad < -0.4) back_on_ball = true;  // the ball: -0.5
  }
  EXPECT_TRUE(looked_up);
  EXPECT_TRUE(back_on_ball);
  EXPECT_LT(min_pan, -1.0);  // it swept the horizon for the goal
  EXPECT_GT(max_pan, 1.0);
}

// Landmark glances: tracking a far ball with no landmark reaching the filter, the head
// looks up along the bearing the pose gives a landmark, for at most landmark_glance_max_s,
// no sooner again than landmark_glance_after_s after the last; a sighting ends one early;
// never near the ball, never when switched off (landmark_glance_after_s = 0).
struct GlanceLog {
  int glances = 0, ticks_looking = 0, longest_ticks = 0;
  double max_tilt_looking = -10;
};

GlanceLog run_glances(const AttackerParams& p, const Eigen::Vector3d& ball, bool sightings,
                      int steps, bool goal_in_view = false) {
  Rig r(p);
  GlanceLog g;
  int run = 0;
  for (int i = 0; i < 48 * steps; ++i) {
    AttackerInput in;
    in.utime = r.utime;
    in.decide = i % 48 == 0;
    if (i % 4 == 0) {
      VisionFrame v = test::see(p.map, r.attacker.head_targets(), ball, false,
                                Eigen::Vector3d::Zero(), r.utime);
      v.frame = i / 4;
      if (sightings && r.attacker.head_mode() == HeadMode::kLookAtLandmark) {
        LandmarkSighting& s = v.landmarks[0];  // the pink-over-sky-blue beacon, 1 m off
        s.kind = 0;
        s.top = static_cast<int8_t>(localisation::Colour::kPink);
        s.bottom = static_cast<int8_t>(localisation::Colour::kSkyBlue);
        s.direction = {0.1, 0.05};
        s.size_px = 0.2 * p.map.focal_px / 1.0;
        v.num_landmarks = 1;
      }
      if (goal_in_view && v.num_landmarks < VisionFrame::kMaxLandmarks) {
        LandmarkSighting& s = v.landmarks[static_cast<size_t>(v.num_landmarks++)];
        s.kind = 1;  // the sky-blue goal, 2.7 m off, in every frame
        s.top = s.bottom = static_cast<int8_t>(localisation::Colour::kSkyBlue);
        s.direction = {0.3, 0.0};
        s.size_px = 0.8 * p.map.focal_px / 2.7;
      }
      in.vision = v;
    }
    r.utime += 8000;
    r.attacker.step(in);
    if (r.attacker.head_mode() == HeadMode::kLookAtLandmark) {
      ++g.ticks_looking;
      g.longest_ticks = std::max(g.longest_ticks, ++run);
      g.max_tilt_looking = std::max(g.max_tilt_looking, r.attacker.head_targets().tilt_rad);
    } else {
      run = 0;
    }
    EXPECT_EQ(r.attacker.state(), State::kApproachBall) << i;
  }
  g.glances = r.attacker.landmark_glances();
  return g;
}

TEST(Attacker, GlancesAtALandmarkForThePoseWhenNoneHasBeenSeenForAWhile) {
  AttackerParams p;
  p.landmark_glance_after_s = 1.0;
  p.landmark_glance_beacons = false;
  // 20 steps (7.7 s), never a landmark: a glance of 0.6 s (75 ticks) every 1.6 s or so.
  const GlanceLog blind = run_glances(p, kFarBall, false, 20);
  EXPECT_GE(blind.glances, 4);
  EXPECT_LE(blind.glances, 6);
  EXPECT_EQ(blind.longest_ticks, 75);
  EXPECT_GT(blind.max_tilt_looking, -0.1);  // up to the horizon (the far ball is below it)
  // A landmark in view ends a glance once it has lasted glance_min_s (0.25 s: 32 ticks).
  const GlanceLog seen = run_glances(p, kFarBall, true, 20);
  EXPECT_GE(seen.glances, 1);
  EXPECT_LE(seen.longest_ticks, 33);
  // Not near the ball, and not when switched off.
  EXPECT_EQ(run_glances(p, Eigen::Vector3d(0.7, 0, -0.07), false, 20).glances, 0);
  AttackerParams off;
  off.landmark_glance_after_s = 0;
  EXPECT_EQ(run_glances(off, kFarBall, false, 20).glances, 0);
}

// With landmark_glance_beacons a goal in every frame does not stop the glances (a goal and
// its posts can fit a wrong pose); it does without. The spread's trigger is set out of reach.
TEST(Attacker, GlancesForABeaconWhenOnlyAGoalHasBeenSeen) {
  AttackerParams p;
  p.landmark_glance_after_s = 1.0;
  p.landmark_glance_sigma_m = 100;
  p.landmark_glance_beacons = false;
  EXPECT_EQ(run_glances(p, kFarBall, false, 20, /*goal_in_view=*/true).glances, 0);
  p.landmark_glance_beacons = true;
  const GlanceLog g = run_glances(p, kFarBall, false, 20, /*goal_in_view=*/true);
  EXPECT_GE(g.glances, 1);         // (then the pose puts every beacon beyond the pan's reach)
  EXPECT_EQ(g.longest_ticks, 75);  // no beacon comes, so a glance lasts its longest
}

// The block task (the goalie): the ball rolls in the body frame (the robot standing still)
// from `ball` at `v`, an exact camera at the head's targets every 4 ticks; the decisions.
std::vector<AttackerOutput> block_run(const Eigen::Vector2d& ball, const Eigen::Vector2d& v,
                                      int steps, State* state = nullptr,
                                      FlcInputs* last_inputs = nullptr) {
  AttackerParams p;
  p.task = Task::kBlock;
  p.head.scan_far_first = true;
  Attacker a(p, shipped_flc(QF_SOURCE_DIR "/config/block.fll"));
  std::vector<AttackerOutput> out;
  for (int64_t tick = 0; tick < 48 * steps; ++tick) {
    const double t = static_cast<double>(tick) * 0.008;
    const Eigen::Vector2d b = ball + v * t;
    AttackerInput in;
    in.utime = tick * 8000;
    in.decide = tick % 48 == 0;
    if (tick % 4 == 0) {
      const HeadAngles h = a.head_targets();
      VisionFrame f = test::see(p.map, h, {b.x(), b.y(), p.map.ball_z_m});
      // What the camera's field of view (57 x 45 deg) would show.
      f.ball_seen = std::fabs(f.ball.bearing_rad) < 0.5 && std::fabs(f.ball.elevation_rad) < 0.39;
      f.frame = static_cast<int32_t>(tick / 4);
      in.vision = f;
    }
    const AttackerOutput o = a.step(in);
    if (o.decided) out.push_back(o);
  }
  if (state) *state = a.state();
  if (last_inputs) *last_inputs = a.record().flc;
  return out;
}

TEST(HeadController, AFarFirstScanBeginsWithTheFarSweepFromTheCentreLeftward) {
  const LocalMap map;
  auto after = [&](bool far_first, double seconds) {
    HeadParams p;
    p.scan_far_first = far_first;
    HeadController h(p);
    HeadAngles a;
    for (int i = 0; i * 0.008 < seconds; ++i)
      a = h.step(HeadMode::kScan, i * 0.008, map, 0.008);
    return a;
  };
  const HeadParams p;
  const HeadAngles far = after(true, 0.5);
  EXPECT_NEAR(far.tilt_rad, p.scan_tilt_far_rad, 1e-9);  // there within the slew limit
  EXPECT_GT(far.pan_rad, 0.5);                           // sweeping out to the left
  EXPECT_LT(far.pan_rad, 0.8);                           // from the centre (wave at 0.5 s: 0.725)
  const HeadAngles near = after(false, 0.5);             // the attacker's: near, from the right
  EXPECT_NEAR(near.tilt_rad, p.scan_tilt_near_rad, 1e-9);
  EXPECT_LT(near.pan_rad, -0.5);
}

TEST(HeadController, ACloseScanSweepsTheNarrowArcAtTheCloseTiltAtTheScansPanRate) {
  const LocalMap map;
  HeadParams p;
  p.scan_close_pan_rad = 0.9;
  p.scan_tilt_close_rad = -1.1;
  HeadController h(p);
  double min_pan = 0, max_pan = 0, max_rate = 0, last_pan = 0;
  for (int i = 0; i * 0.008 < 8; ++i) {
    const HeadAngles a = h.step(HeadMode::kScanClose, i * 0.008, map, 0.008);
    if (i * 0.008 > 1.0) {  // there at the slew limit
      EXPECT_NEAR(a.tilt_rad, -1.1, 1e-9) << i;
    }
    if (i == 62) {  // 0.5 s: on the way out to the left from the centre
      EXPECT_GT(a.pan_rad, 0.4);
      EXPECT_LT(a.pan_rad, 0.9);
    }
    if (i > 0) max_rate = std::max(max_rate, std::fabs(a.pan_rad - last_pan) / 0.008);
    last_pan = a.pan_rad;
    min_pan = std::min(min_pan, a.pan_rad);
    max_pan = std::max(max_pan, a.pan_rad);
  }
  EXPECT_LT(min_pan, -0.85);
  EXPECT_GT(min_pan, -0.9 - 1e-9);
  EXPECT_GT(max_pan, 0.85);
  EXPECT_LT(max_pan, 0.9 + 1e-9);
  // The wave's rate: 4 x 0.9 rad over 4 s x 0.9 / 1.45, the scan's 1.45 rad/s, within the
  // slew limit (1.5).
  EXPECT_NEAR(max_rate, 4 * 1.45 / 4.0, 0.02);
}

TEST(HeadController, AFarScanSweepsFromTheCentreLeftwardAtTheFarTiltOnly) {
  const LocalMap map;
  const HeadParams p;
  HeadController h(p);
  double min_tilt = 0, max_tilt = -10, min_pan = 0, max_pan = 0;
  for (int i = 0; i * 0.008 < 12; ++i) {  // three periods
    const HeadAngles a = h.step(HeadMode::kScanFar, i * 0.008, map, 0.008);
    if (i * 0.008 > 0.8) {  // the tilt there from the start within the slew limit
      min_tilt = std::min(min_tilt, a.tilt_rad);
      max_tilt = std::max(max_tilt, a.tilt_rad);
    }
    min_pan = std::min(min_pan, a.pan_rad);
    max_pan = std::max(max_pan, a.pan_rad);
    if (i == 62) {  // 0.5 s: on the way out to the left from the centre (the wave: 0.725)
      EXPECT_GT(a.pan_rad, 0.5);
      EXPECT_LT(a.pan_rad, 0.8);
    }
  }
  EXPECT_NEAR(min_tilt, p.scan_tilt_far_rad, 1e-9);
  EXPECT_NEAR(max_tilt, p.scan_tilt_far_rad, 1e-9);
  EXPECT_LT(min_pan, -1.3);
  EXPECT_GT(max_pan, 1.3);
}

TEST(Attacker, TheGoalieStepsIntoTheBallsPathAndStandsWhileItLooks) {
  // Rolling at 1 m/s from 3 m out, to pass 0.3 m to the robot's left: once the velocity is
  // known, side steps to the left.
  State state{};
  FlcInputs in;
  std::vector<AttackerOutput> d = block_run({3.0, 0.4}, {-1.0, -0.033}, 5, &state, &in);
  EXPECT_EQ(state, State::kBlock);
  EXPECT_EQ(d.back().command, StepCommand::kSideLeft);
  EXPECT_NEAR(in.theta_deg, 300, 30);                            // cross, mm: where it will pass
  EXPECT_NEAR(in.ball_px, (3.0 - 1.0 * 4 * 0.384) / 1.0, 0.15);  // time to the robot's line, s
  // The mirror image: to the right.
  d = block_run({3.0, -0.4}, {-1.0, 0.033}, 5, &state);
  EXPECT_EQ(d.back().command, StepCommand::kSideRight);
  // Straight at it: it stays.
  d = block_run({3.0, 0.0}, {-1.0, 0.0}, 5, &state);
  EXPECT_EQ(d.back().command, StepCommand::kStop);
  // A ball lying still in the middle distance, off to the left: line up with it; right in
  // front, close (found by the near sweep, after the far one's 3 s; at 0.35-0.45 m a still
  // ball lies between the two sweeps' views): clear it.
  d = block_run({1.0, 0.5}, {0, 0}, 4, &state, &in);
  EXPECT_EQ(in.ball_px, BlockParams{}.never_s);
  EXPECT_EQ(d.back().command, StepCommand::kSideLeft);
  d = block_run({0.28, 0.0}, {0, 0}, 14);
  EXPECT_EQ(d.back().command, StepCommand::kMoveForward);
  // Never a ball in view: it scans, standing where it is (the attacker would turn after 4 s).
  d = block_run({-3.0, 0.0}, {0, 0}, 16, &state);
  EXPECT_EQ(state, State::kLookForBall);
  for (const AttackerOutput& o : d)
    EXPECT_EQ(o.command, StepCommand::kStop);
}

TEST(Attacker, HeadTargetsMoveAtABoundedRate) {
  Rig r;
  HeadAngles prev = r.attacker.head_targets();
  for (int i = 0; i < 48 * 10; ++i) {
    const AttackerOutput o =
        r.tick_once(i < 200 ? std::nullopt : std::optional(kFarBall), std::nullopt, i % 48 == 0);
    const double m = r.params.head.max_rate_rad_s * 0.008 + 1e-12;
    EXPECT_LE(std::fabs(o.head.pan_rad - prev.pan_rad), m);
    EXPECT_LE(std::fabs(o.head.tilt_rad - prev.tilt_rad), m);
    prev = o.head;
  }
}

TEST(Attacker, NanFramesAreCountedAndIgnored) {
  Rig r;
  r.step(kFarBall);
  AttackerInput in;
  in.utime = r.utime;
  VisionFrame v = test::see(r.params.map, {}, kFarBall);
  v.ball_px = NAN;
  in.vision = v;
  in.decide = true;
  const AttackerOutput o = r.attacker.step(in);
  EXPECT_EQ(r.attacker.record().rejected_frames, 1);
  EXPECT_TRUE(std::isfinite(r.attacker.record().flc.ball_px));
  EXPECT_TRUE(gait::is_valid(o.command));
}

TEST(Attacker, TicksDoNotAllocate) {
  Rig r;
  r.step(kFarBall);
  test::AllocCounter::start();
  for (int s = 0; s < 20; ++s)
    r.step(s % 5 == 4 ? std::nullopt : std::optional(s < 10 ? kFarBall : kNearBall), kGoalLeft);
  EXPECT_EQ(test::AllocCounter::stop(), 0u);
}

TEST(ApproachBall, RejectsOutputsThatAreNotCommands) {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  ASSERT_TRUE(r.spec);
  fuzzy::FlcSpec spec = *r.spec;
  spec.outputs[2].name = "JUMP";
  std::vector<std::string> errors;
  EXPECT_FALSE(ApproachBall::build(spec, &errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("'JUMP'"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace quadfuzz::behaviors

namespace quadfuzz::behaviors {
namespace {

// A map with the ball at (x, y) in the body frame and the goal `goal_bearing_deg` off the
// body's axis, 2.5 m away, each from one exact exposure.
LocalMap map_with_ball(double x, double y, double goal_bearing_deg = 0) {
  const LocalMapParams p;
  LocalMap m(p);
  const Eigen::Vector3d ball(x, y, -0.07);
  const Eigen::Vector3d d = ball - test::camera_in_body(p.head, {});
  const HeadAngles h =
      point_head({std::atan2(d.y(), d.x()), std::atan2(d.z(), d.head<2>().norm())}, 0);
  const double g = goal_bearing_deg * M_PI / 180;
  m.observe(test::see(p, h, ball, true, {2.5 * std::cos(g), 2.5 * std::sin(g), 0}));
  return m;
}

// A ball lost close (under the camera, or beside the body) is backed off from for back_off_s
// before the turn toward it (the first sweep's length when 0); one lost far is turned to
// after the sweep with no back-off.
TEST(LookForBall, ABallLostCloseIsBackedOffFromForBackOffSecondsThenTurnedTo) {
  const LocalMap lost;
  auto commands = [&](double ball_x, double ball_y, double back_off_s) {
    LookForBallParams p;
    p.back_off_s = back_off_s;
    LookForBall look(p);
    look.decide(map_with_ball(ball_x, ball_y), 0);  // last seen there
    std::vector<StepCommand> c;
    for (double t = 0; t < 8; t += 0.5)
      c.push_back(look.decide(lost, t).command);
    return c;  // at 0, 0.5, ..., 7.5 s
  };
  const LookForBallParams p;
  ASSERT_EQ(p.scan_before_turn_s, 4.0);
  // Beside the left flank: backs off for 4 s, then turns left.
  auto c = commands(0.02, 0.12, 0);
  EXPECT_EQ(c[0], StepCommand::kBackward);
  EXPECT_EQ(c[7], StepCommand::kBackward);  // 3.5 s
  EXPECT_EQ(c[8], StepCommand::kTurnLeft);  // 4 s
  // With back_off_s = 6: backs off until 6 s, then turns.
  c = commands(0.02, 0.12, 6);
  EXPECT_EQ(c[8], StepCommand::kBackward);
  EXPECT_EQ(c[11], StepCommand::kBackward);  // 5.5 s
  EXPECT_EQ(c[12], StepCommand::kTurnLeft);  // 6 s
  // Shorter than the sweep: backs off, stands, turns after the sweep.
  c = commands(0.02, -0.12, 2);
  EXPECT_EQ(c[3], StepCommand::kBackward);
  EXPECT_EQ(c[4], StepCommand::kStop);
  EXPECT_EQ(c[8], StepCommand::kTurnRight);
  // Lost far: no back-off, the turn after the sweep.
  c = commands(0.8, 0.3, 6);
  EXPECT_EQ(c[0], StepCommand::kStop);
  EXPECT_EQ(c[8], StepCommand::kTurnLeft);
}

// Blocked (a goal post, a wall): alpha stays put however long the orbit side-steps, so after
// reverse_after_s it circles the other way, and keeps that way through alpha's wrap at 180
// deg; an orbit that turns alpha, or the paper's (0), never reverses; begin() starts afresh.
TEST(AlignToGoal, AnOrbitBlockedForReverseAfterSecondsCirclesTheOtherWay) {
  AlignToGoalParams p;
  p.reverse_after_s = 3.0;
  const LocalMap m = map_with_ball(0.38, 0.0);
  FlcInputs in;
  in.alpha_deg = 40;  // the goal left of the ball: stepping right, counter-clockwise
  AlignToGoal a(p);
  a.begin();
  double t = 0;
  for (; t < 2.9; t += 0.4)
    EXPECT_EQ(a.decide(m, in, true, t).command, StepCommand::kSideRight);
  for (; t < 3.4; t += 0.4)
    a.decide(m, in, true, t);
  EXPECT_EQ(a.reversals(), 1);
  EXPECT_EQ(a.decide(m, in, true, t).command, StepCommand::kSideLeft);
  // Moving now, the long way round: through 180 deg to the other side, still stepping left.
  for (const double alpha : {55.0, 80.0, 120.0, 170.0, -160.0, -120.0}) {
    in.alpha_deg = alpha;
    t += 1.0;
    EXPECT_EQ(a.decide(m, in, true, t).command, StepCommand::kSideLeft) << alpha;
  }
  EXPECT_EQ(a.reversals(), 1);
  // Blocked again: back to stepping right.
  for (int s = 0; s < 10; ++s)
    a.decide(m, in, true, t += 0.4);
  EXPECT_EQ(a.reversals(), 2);
  EXPECT_EQ(a.decide(m, in, true, t).command, StepCommand::kSideRight);
  // A new orbit: alpha's side again (alpha < 0: stepping left, clockwise).
  a.begin();
  EXPECT_EQ(a.decide(m, in, true, 0).command, StepCommand::kSideLeft);
  // Alpha turning 12 deg every 2 s: never blocked.
  AlignToGoal moving(p);
  in.alpha_deg = 150;
  for (t = 0; t < 20; t += 2, in.alpha_deg -= 12)
    EXPECT_EQ(moving.decide(m, in, true, t).command, StepCommand::kSideRight) << t;
  EXPECT_EQ(moving.reversals(), 0);
  // The paper's orbit (reverse_after_s = 0): stepping right however long.
  AlignToGoalParams papers;
  papers.reverse_after_s = 0;
  AlignToGoal paper(papers);
  in.alpha_deg = 40;
  for (t = 0; t < 20; t += 0.4)
    EXPECT_EQ(paper.decide(m, in, true, t).command, StepCommand::kSideRight) << t;
  EXPECT_EQ(paper.reversals(), 0);
}

TEST(Kick, ThePawKickStandsThenKicksWithThePawInFrontOfTheBallThenWaits) {
  KickParams p;
  p.paw = true;
  for (const double side : {1.0, -1.0}) {
    Kick k(p);
    const LocalMap m = map_with_ball(0.15, side * 0.04);
    for (int s = 0; s < p.paw_stand_steps; ++s)
      EXPECT_EQ(k.decide(m).command, StepCommand::kStop) << s;
    EXPECT_EQ(k.decide(m).command, side > 0 ? StepCommand::kKickLeft : StepCommand::kKickRight);
    EXPECT_EQ(k.paw_kicks(), 1u);
    for (int s = 0; s < p.paw_wait_steps; ++s) {
      EXPECT_TRUE(k.busy());
      EXPECT_EQ(k.decide(m).command, StepCommand::kStop) << s;
    }
    EXPECT_FALSE(k.busy());
    // One paw kick a state: then the walk kick, steering to the ball 15 degrees off.
    EXPECT_EQ(k.decide(m).command,
              side > 0 ? StepCommand::kLeftForward : StepCommand::kRightForward);
    k.begin();  // the next Kick state
    EXPECT_EQ(k.decide(m).command, StepCommand::kStop);
  }
}

TEST(Kick, ABallOutsideThePawsBoxIsSteppedToThenTheWalkKickAfterTheSetUpSteps) {
  KickParams p;
  p.paw = true;
  auto after_stand = [&](double x, double y) {
    Kick k(p);
    const LocalMap m = map_with_ball(x, y);
    for (int s = 0; s < p.paw_stand_steps; ++s)
      k.decide(m);
    return k.decide(m).command;
  };
  EXPECT_EQ(after_stand(0.25, 0.04), StepCommand::kMoveForward);  // too far
  EXPECT_EQ(after_stand(0.11, 0.04), StepCommand::kBackward);     // too near
  EXPECT_EQ(after_stand(0.15, 0.01), StepCommand::kSideRight);    // too central, on the left
  EXPECT_EQ(after_stand(0.15, -0.01), StepCommand::kSideLeft);
  EXPECT_EQ(after_stand(0.15, 0.09), StepCommand::kSideLeft);  // too far out: toward it
  EXPECT_EQ(after_stand(0.15, -0.09), StepCommand::kSideRight);
  // A ball the steps never bring into the box: paw_setup_steps decisions, then the walk.
  Kick k(p);
  const LocalMap m = map_with_ball(0.25, 0.0);
  for (int s = 0; s < p.paw_setup_steps; ++s) {
    EXPECT_TRUE(s == 0 || k.busy()) << s;
    k.decide(m);
  }
  EXPECT_FALSE(k.busy());
  EXPECT_EQ(k.decide(m).command, StepCommand::kMoveForward);
  EXPECT_EQ(k.paw_kicks(), 0u);
}

TEST(Kick, OffOrWithTheGoalAsideOrTheBallFarOrNotToShootItIsThePapersWalkKick) {
  KickParams p;
  Kick off(p);  // the default: the paper's
  EXPECT_EQ(off.decide(map_with_ball(0.15, 0.04)).command, StepCommand::kLeftForward);
  p.paw = true;
  Kick aside(p);
  EXPECT_EQ(aside.decide(map_with_ball(0.15, 0.04, 40)).command, StepCommand::kLeftForward);
  Kick far(p);
  EXPECT_EQ(far.decide(map_with_ball(0.5, 0.0)).command, StepCommand::kMoveForward);
  // Aiming at another target (a pass): its bearing, not the map's goal's, gates the kick.
  Kick pass(p);
  const LocalMap m = map_with_ball(0.15, 0.04, 40);  // the goal 40 deg off
  const double mate = 5 * M_PI / 180;                // the mate 5 deg off
  EXPECT_EQ(pass.decide(m, true, mate).command, StepCommand::kStop);
  EXPECT_EQ(pass.decide(m, true, mate).command, StepCommand::kKickLeft);
  Kick unknown(p);
  EXPECT_EQ(unknown.decide(map_with_ball(0.15, 0.04), false, 0.0).command,
            StepCommand::kLeftForward);
  // Not to shoot from here (the attacker's shoot_within_m): the walk kick walks it on, aimed.
  Kick dribble(p);
  EXPECT_EQ(dribble.decide(map_with_ball(0.15, 0.04), true, 0.0, nullptr, false).command,
            StepCommand::kLeftForward);
  EXPECT_FALSE(dribble.busy());
  EXPECT_EQ(aside.paw_kicks() + far.paw_kicks() + dribble.paw_kicks(), 0u);
}

// The hand-crafted Shoot FLC (config/shoot.fll: its sets' crossovers at the crisp set-up's
// box and aim) decides as the crisp set-up does -- standing, stepping, kicking with the paw
// on the ball's side, or the walk kick when not aimed -- over a grid of balls both sides of
// the axis and aims both ways (the crossovers themselves left out: a tie there goes to the
// FLC's first set). Its commands need the kicks: without them it does not build.
TEST(Kick, TheShootFlcDecidesAsTheCrispSetUpOnBothSides) {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/shoot.fll");
  ASSERT_TRUE(r.spec.has_value());
  std::vector<std::string> errors;
  EXPECT_FALSE(ApproachBall::build(*r.spec, &errors).has_value());
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("KICK_LEFT"), std::string::npos) << errors.front();
  const auto built = ApproachBall::build(*r.spec, nullptr, /*kicks=*/true);
  ASSERT_TRUE(built.has_value());
  KickParams p;
  p.paw = true;
  auto near = [](double v, double edge) { return std::fabs(v - edge) < 0.002; };
  int cases = 0, kicks = 0, steps = 0, walks = 0;
  for (double x = 0.100; x <= 0.200; x += 0.0065)
    for (double y = -0.100; y <= 0.100; y += 0.0085)
      for (double aim_deg = -34; aim_deg <= 34; aim_deg += 6.5) {
        const LocalMap m = map_with_ball(x, y);
        const Landmark& b = m.ball();
        const double ay = std::fabs(b.y_m);
        if (near(b.x_m, p.paw_x_min_m) || near(b.x_m, p.paw_x_max_m) || near(ay, p.paw_y_min_m) ||
            near(ay, p.paw_y_max_m) || ay < 0.002)
          continue;
        ApproachBall shoot = *built;
        Kick crisp(p), fuzzy(p);
        const double aim = aim_deg * M_PI / 180;
        for (int d = 0; d < 3; ++d) {
          const StepCommand want = crisp.decide(m, true, aim).command;
          const StepCommand got = fuzzy.decide(m, true, aim, &shoot).command;
          ASSERT_EQ(got, want) << "ball " << b.x_m << ", " << b.y_m << " aim " << aim_deg
                               << " decision " << d;
          if (d == 1) {
            kicks += gait::is_kick(want);
            steps += want == StepCommand::kSideLeft || want == StepCommand::kSideRight ||
                     want == StepCommand::kBackward;
            walks += want == StepCommand::kLeftForward || want == StepCommand::kRightForward;
          }
        }
        EXPECT_EQ(crisp.paw_kicks(), fuzzy.paw_kicks());
        ++cases;
      }
  EXPECT_GT(cases, 1000);
  // Every kind of answer came up (the grid is not all one cell).
  EXPECT_GT(kicks, 50);
  EXPECT_GT(steps, 50);
  EXPECT_GT(walks, 50);
}

}  // namespace
}  // namespace quadfuzz::behaviors
