// The team layer: the team model takes its own team's messages and counts the rest, ages
// mates out; roles come from the costs with the goalie fixed, the attacker's hysteresis and
// the defender nearest the own goal; every robot computes the same roles from the same
// messages; alone a robot falls back to its number's role; no heap in the decision.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/behaviors/team.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "synthetic.hpp"

namespace quadfuzz::behaviors {
namespace {

ApproachBall hand_flc() {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  EXPECT_TRUE(r.spec.has_value());
  return *ApproachBall::build(*r.spec, nullptr);
}

TeamMessage from(int8_t team, int8_t robot, int32_t seq, int64_t utime = 0) {
  TeamMessage m;
  m.team = team;
  m.robot = robot;
  m.seq = seq;
  m.utime = utime;
  m.cost_to_ball_s = 5;
  return m;
}

TEST(TeamModel, TakesItsTeamsMatesAndCountsTheRest) {
  TeamParams p;
  p.team = 1;
  p.number = 2;
  TeamModel t(p);
  EXPECT_EQ(t.hear(from(1, 3, 0), 0), Rejection::kNone);
  EXPECT_EQ(t.hear(from(0, 3, 1), 0), Rejection::kOtherTeam);
  EXPECT_EQ(t.hear(from(1, 7, 0), 0), Rejection::kUnknownRobot);  // no robot 7 in a team of 4
  EXPECT_EQ(t.hear(from(1, 0, 0), 0), Rejection::kUnknownRobot);
  EXPECT_EQ(t.hear(from(1, 2, 0), 0), Rejection::kOwnNumber);
  EXPECT_EQ(t.hear(from(1, 3, 0), 0), Rejection::kStale);  // the same again
  TeamMessage nan = from(1, 4, 0);
  nan.pose.x_m = NAN;
  EXPECT_EQ(t.hear(nan, 0), Rejection::kBad);
  TeamMessage role = from(1, 4, 0);
  role.role = static_cast<Role>(9);
  EXPECT_EQ(t.hear(role, 0), Rejection::kBad);
  EXPECT_EQ(t.heard(), 1);
  EXPECT_EQ(t.rejected(), 7);
  ASSERT_NE(t.mate(3, 0), nullptr);
  EXPECT_EQ(t.mate(4, 0), nullptr);
  EXPECT_EQ(t.fresh_mates(0), 1);
  // Aged out after mate_timeout_s; a newer message brings it back; a restarted robot's
  // sequence (far behind) is taken.
  EXPECT_EQ(t.mate(3, static_cast<int64_t>(p.mate_timeout_s * 1e6) + 1), nullptr);
  EXPECT_EQ(t.hear(from(1, 3, 200), 10'000'000), Rejection::kNone);
  EXPECT_NE(t.mate(3, 10'000'000), nullptr);
  EXPECT_EQ(t.hear(from(1, 3, 0), 10'000'000), Rejection::kNone);
}

TEST(Roles, GoalieFixedCheapestAttacksNearestOwnGoalDefends) {
  TeamParams p;
  RoleInputs in;
  in.cost_s = {-1, 1.0, 8.0, 3.0, 6.0, -1};  // number 1 is cheapest but keeps goal
  in.x_m = {0, -2.4, 0.5, 0.0, -1.0, 0};
  auto r = assign_roles(in, p);
  EXPECT_EQ(r[1], Role::kGoalie);
  EXPECT_EQ(r[3], Role::kAttacker);
  EXPECT_EQ(r[4], Role::kDefender);  // x -1.0 behind number 2's 0.5
  EXPECT_EQ(r[2], Role::kSupporter);
  // Hysteresis: the current attacker keeps the role unless another is cheaper by more than
  // the bonus.
  in.current_attacker = 2;
  in.cost_s[2] = 3.0 + p.attacker_bonus_s - 0.5;
  EXPECT_EQ(assign_roles(in, p)[2], Role::kAttacker);
  in.cost_s[2] = 3.0 + p.attacker_bonus_s + 0.5;
  EXPECT_EQ(assign_roles(in, p)[3], Role::kAttacker);
  // Ties go to the smaller number; an absent robot gets no role that matters.
  in.current_attacker = 0;
  in.cost_s = {-1, -1, 4.0, 4.0, -1, -1};
  r = assign_roles(in, p);
  EXPECT_EQ(r[2], Role::kAttacker);
  EXPECT_EQ(r[3], Role::kDefender);
}

// The agreement: three robots, each with the others' messages, compute one attacker.
TEST(Roles, EveryRobotComputesTheSameRolesFromTheSameCosts) {
  TeamParams p;
  for (int trial = 0; trial < 200; ++trial) {
    RoleInputs in;
    in.cost_s.fill(-1);
    for (int i = 1; i <= 4; ++i) {
      in.cost_s[static_cast<size_t>(i)] = std::fmod(trial * 7.3 + i * 3.1, 11.0);
      in.x_m[static_cast<size_t>(i)] = std::fmod(trial * 1.7 + i * 0.9, 5.0) - 2.5;
    }
    in.current_attacker = 2 + trial % 3;
    const auto r = assign_roles(in, p);
    int attackers = 0, defenders = 0;
    for (int i = 1; i <= 4; ++i) {
      attackers += r[static_cast<size_t>(i)] == Role::kAttacker;
      defenders += r[static_cast<size_t>(i)] == Role::kDefender;
    }
    EXPECT_EQ(attackers, 1) << trial;
    EXPECT_EQ(defenders, 1) << trial;
    EXPECT_EQ(r[1], Role::kGoalie);
  }
}

TEST(TeamPlayer, AloneItPlaysItsNumbersRoleAndItsDecisionsDoNotAllocate) {
  const Attacker a(AttackerParams{}, hand_flc());  // it has seen nothing
  for (int number = 1; number <= 4; ++number) {
    TeamParams p;
    p.number = static_cast<int8_t>(number);
    TeamPlayer t(p);
    test::AllocCounter::start();
    t.decide(a, gait::StepCommand::kMoveForward, 0);
    EXPECT_EQ(test::AllocCounter::stop(), 0u);
    const Role want[] = {Role::kGoalie, Role::kAttacker, Role::kDefender, Role::kSupporter};
    EXPECT_EQ(t.role(), want[number - 1]) << number;
  }
  // Not coordinated: always the attacker, whose command it keeps.
  TeamParams p;
  p.number = 1;
  p.coordinated = false;
  TeamPlayer t(p);
  EXPECT_EQ(t.decide(a, gait::StepCommand::kLeftForward, 0), gait::StepCommand::kLeftForward);
  EXPECT_EQ(t.role(), Role::kAttacker);
}

TEST(TeamPlayer, MessagesAreDueAtItsRateAndCarryItsNumberAndRole) {
  const Attacker a(AttackerParams{}, hand_flc());
  TeamParams p;
  p.team = 1;
  p.number = 3;
  TeamPlayer t(p);
  t.decide(a, gait::StepCommand::kStop, 0);
  ASSERT_TRUE(t.message_due(0));
  const TeamMessage m = t.message(a, 0);
  EXPECT_EQ(m.team, 1);
  EXPECT_EQ(m.robot, 3);
  EXPECT_EQ(m.seq, 0);
  EXPECT_EQ(m.role, Role::kDefender);
  EXPECT_FALSE(m.ball_known);
  EXPECT_FALSE(t.message_due(100'000));
  EXPECT_TRUE(t.message_due(static_cast<int64_t>(p.send_every_s * 1e6)));
  EXPECT_EQ(t.message(a, 200'000).seq, 1);
}

// With team-mates heard, the roles come from their messages: a mate with a cheaper way to
// the ball attacks and this robot (no ball seen) takes the place its x gives it; when the
// mates fall silent it goes back to its number's role.
TEST(TeamPlayer, HeardMatesDecideTheRolesAndSilenceEndsIt) {
  const Attacker a(AttackerParams{}, hand_flc());
  TeamParams p;
  p.number = 2;
  TeamPlayer t(p);
  TeamMessage m3 = from(0, 3, 0), m4 = from(0, 4, 0);
  m3.cost_to_ball_s = 4;
  m3.pose.x_m = 1.0f;
  m4.cost_to_ball_s = 9;
  m4.pose.x_m = 2.6f;  // ahead of this robot (its pose is yet the whole pitch): it defends
  ASSERT_EQ(t.hear(m3, 0), Rejection::kNone);
  ASSERT_EQ(t.hear(m4, 0), Rejection::kNone);
  const gait::StepCommand c = t.decide(a, gait::StepCommand::kMoveForward, 0);
  EXPECT_EQ(t.role(), Role::kDefender);
  EXPECT_EQ(t.intention(), Intention::kPosition);  // walking to its place, not the attacker's MF
  EXPECT_TRUE(c == gait::StepCommand::kTurnLeft || c == gait::StepCommand::kTurnRight ||
              c == gait::StepCommand::kMoveForward || c == gait::StepCommand::kLeftForward ||
              c == gait::StepCommand::kRightForward);
  t.decide(a, gait::StepCommand::kMoveForward, static_cast<int64_t>(p.mate_timeout_s * 1e6) + 1);
  EXPECT_EQ(t.role(), Role::kAttacker);  // number 2 alone
  EXPECT_EQ(t.role_switches(), 1);
}

// A robot walking straight to a place further than sprint_to_place_m sprints; with the key
// at 0 (the default) or the place near, it walks MF.
TEST(TeamPlayer, AFarPlaceStraightAheadIsSprintedToWhenAsked) {
  for (const double sprint_m : {1.0, 0.0, 6.0}) {
    SCOPED_TRACE(testing::Message() << "sprint to a place beyond " << sprint_m << " m");
    Attacker a(AttackerParams{}, hand_flc());
    a.restart(1.5, 0, M_PI, 0);  // facing its own goal, far from the defender's place
    TeamParams p;
    p.number = 3;  // alone: the defender, its place before its goal
    p.sprint_to_place_m = sprint_m;
    TeamPlayer t(p);
    const gait::StepCommand c = t.decide(a, gait::StepCommand::kStop, 0);
    ASSERT_EQ(t.role(), Role::kDefender);
    EXPECT_EQ(t.intention(), Intention::kPosition);
    EXPECT_EQ(c, sprint_m > 0 && sprint_m < 3 ? gait::StepCommand::kSprint
                                              : gait::StepCommand::kMoveForward);
  }
}

// On the way to a place the robot passes beside a ball that lies in its path, on the side
// away from the ball, and keeps its line when the ball is off it, beyond the place, behind
// it, old or avoidance is off.
// The defender's place: 35 % of the way from its goal to the ball; marking (defender_mark_m), that
// far from the ball on the line to its goal's centre, in the way of a push toward it, still never
// past its bound; no ball: waiting before its goal.
TEST(Roles, TheDefendersPlaceIsBetweenItsGoalAndTheBallOrMarksTheBall) {
  TeamParams p;  // the own goal's centre at (-2.7, 0)
  double x = 0, y = 0;
  role_place(Role::kDefender, p, true, -0.7, 1.0, x, y);
  EXPECT_NEAR(x, -2.7 + 0.35 * 2.0, 1e-9);
  EXPECT_NEAR(y, 0.35, 1e-9);
  role_place(Role::kDefender, p, true, 2.5, 0.0, x, y);  // the far end of the field
  EXPECT_NEAR(x, -2.7 + 0.35 * 5.2, 1e-9);
  p.defender_mark_m = 0.5;
  role_place(Role::kDefender, p, true, -1.5, 0.9, x, y);  // 1.5 m from the goal's centre
  EXPECT_NEAR(std::hypot(x + 1.5, y - 0.9), 0.5, 1e-9);
  EXPECT_NEAR(std::atan2(y - 0.9, x + 1.5), std::atan2(-0.9, -1.2), 1e-9);  // goal-side
  p.defender_max_x_m = 0;
  role_place(Role::kDefender, p, true, 1.0, 0.0, x, y);
  EXPECT_DOUBLE_EQ(x, 0.0);  // 0.5 m goal-side of the ball would be 0.5: its bound
  role_place(Role::kDefender, p, true, -0.5, 0.0, x, y);
  EXPECT_NEAR(x, -1.0, 1e-9);
  role_place(Role::kDefender, p, true, -2.5, 0.2, x, y);  // at the goal: kept 0.6 m out
  EXPECT_NEAR(x, -2.1, 1e-9);
  role_place(Role::kDefender, p, false, 0, 0, x, y);
  EXPECT_DOUBLE_EQ(x, -1.5);
  EXPECT_DOUBLE_EQ(y, 0.0);
}

TEST(TeamPlayer, OnTheWayToItsPlaceItWalksRoundABallInItsPath) {
  TeamParams p;
  auto ball = [](double x, double y, double age = 0) {
    Landmark b;
    b.known = true;
    b.x_m = x;
    b.y_m = y;
    b.age_s = age;
    return b;
  };
  // The ball 0.6 m ahead, 5 cm left of the line to a place 2 m ahead: pass it on the right.
  const double right = path_bearing(ball(0.6, 0.05), 0.0, 2.0, p);
  EXPECT_LT(right, -0.2);
  // The new line keeps the ball avoid_ball_m away, give or take the ball's own offset.
  const double miss = std::fabs(std::cos(right) * 0.05 - std::sin(right) * 0.6);
  EXPECT_GT(miss, p.avoid_ball_m * 0.9);
  EXPECT_GT(path_bearing(ball(0.6, -0.05), 0.0, 2.0, p), 0.2);  // right of the line: left
  // The same about a line at 90 deg (the place to the robot's left).
  EXPECT_GT(path_bearing(ball(0.05, 0.6), M_PI / 2, 2.0, p), M_PI / 2 + 0.2);
  EXPECT_DOUBLE_EQ(path_bearing(ball(0.6, 0.5), 0.0, 2.0, p), 0.0);       // off the line
  EXPECT_DOUBLE_EQ(path_bearing(ball(2.5, 0.0), 0.0, 2.0, p), 0.0);       // beyond the place
  EXPECT_DOUBLE_EQ(path_bearing(ball(-0.5, 0.0), 0.0, 2.0, p), 0.0);      // behind the robot
  EXPECT_DOUBLE_EQ(path_bearing(ball(1.5, 0.0), 0.0, 3.0, p), 0.0);       // far: not yet
  EXPECT_DOUBLE_EQ(path_bearing(ball(0.6, 0.0, 2.0), 0.0, 2.0, p), 0.0);  // old
  Landmark unknown = ball(0.6, 0.0);
  unknown.known = false;
  EXPECT_DOUBLE_EQ(path_bearing(unknown, 0.0, 2.0, p), 0.0);
  p.avoid_ball_m = 0;
  EXPECT_DOUBLE_EQ(path_bearing(ball(0.6, 0.0), 0.0, 2.0, p), 0.0);  // off
}

// The defender plays a ball near it that it faces with its own goal behind it, and keeps
// to its place when the ball near it is on its goal's side (playing it would push it home)
// or clearing is off.
TEST(TeamPlayer, TheDefenderPlaysANearBallOnlyFromItsGoalsSide) {
  const ApproachBall flc = hand_flc();
  auto defender_decides = [&](double heading_rad, double clear_m) {
    Attacker a(AttackerParams{}, flc);
    a.restart(-1.5, 0, heading_rad, 0);  // in front of its own goal (x = -2.7 m)
    const AttackerParams ap;
    for (int k = 0; k < 8; ++k) {  // a ball 0.33 m in front of it
      AttackerInput in;
      in.utime = k * 8000;
      VisionFrame v = test::see(ap.map, a.head_targets(), Eigen::Vector3d(0.33, 0.0, -0.07));
      v.utime = in.utime;
      v.frame = k;
      in.vision = v;
      a.step(in);
    }
    EXPECT_TRUE(a.map().ball().known);
    TeamParams p;
    p.number = 2;
    p.defender_clear_m = clear_m;
    TeamPlayer t(p);
    TeamMessage m3 = from(0, 3, 0), m4 = from(0, 4, 0);
    m3.cost_to_ball_s = 0.5;  // robot 3 attacks
    m3.pose.x_m = 0.0f;
    m4.cost_to_ball_s = 9;
    m4.pose.x_m = 1.0f;  // robot 2 is the nearer its goal: it defends
    t.hear(m3, 0);
    t.hear(m4, 0);
    const gait::StepCommand c = t.decide(a, gait::StepCommand::kLeftForward, 64000);
    EXPECT_EQ(t.role(), Role::kDefender);
    return std::make_pair(c, t.intention());
  };
  // Facing the goal it attacks, the ball ahead: it plays the attacker's command.
  const auto [c, i] = defender_decides(0.0, 0.5);
  EXPECT_EQ(c, gait::StepCommand::kLeftForward);
  EXPECT_NE(i, Intention::kPosition);
  // Facing its own goal, the ball between it and the goal: it keeps to its place.
  EXPECT_EQ(defender_decides(M_PI, 0.5).second, Intention::kPosition);
  EXPECT_EQ(defender_decides(0.0, 0.0).second, Intention::kPosition);  // clearing off
}

// The attacker at the ball passes to the mate ahead of it: nearer the goal it attacks than the
// ball, within reach of a kick, both poses sure enough; not to a mate behind the ball, out of
// reach, too near or lost, not through an opponent, not near the goal (it shoots), not with
// passing off or not coordinated; of two mates ahead the one nearer the goal; a mate chosen is kept
// a little past the reach.
TEST(TeamPlayer, TheAttackerPassesToAMateAheadOfTheBallAndShootsNearTheGoal) {
  const ApproachBall flc = hand_flc();
  struct Mate {
    int8_t number;
    float x, y, sigma;  // x from the robot's own
  };
  auto pass_from = [&](double x0, std::initializer_list<Mate> mates, const TeamParams& tp,
                       int keep_to = 0, int blocker_team = -1) {
    Attacker a(AttackerParams{}, flc);
    a.restart(x0, 0, 0, 0);  // facing the goal it attacks (+x), the ball 0.33 m ahead
    const AttackerParams ap;
    for (int k = 0; k < 8; ++k) {
      AttackerInput in;
      in.utime = k * 8000;
      VisionFrame v = test::see(ap.map, a.head_targets(), Eigen::Vector3d(0.33, 0.0, -0.07));
      v.utime = in.utime;
      v.frame = k;
      if (blocker_team >= 0)  // a robot on the way to the mate ahead (1.3, 0.5 from the robot)
        test::see_robot(ap.map, v, {0.9, 0.28, 0.02}, static_cast<int8_t>(blocker_team));
      in.vision = v;
      a.step(in);
    }
    EXPECT_TRUE(a.map().ball().known);
    TeamParams p = tp;
    p.number = 2;
    TeamPlayer t(p);
    int32_t seq = 0;
    auto hear_all = [&](float dx) {
      for (const Mate& m : mates) {
        TeamMessage msg = from(0, m.number, seq++);
        msg.cost_to_ball_s = 9;  // robot 2, 0.33 m from the ball, attacks
        msg.pose.x_m = static_cast<float>(x0) + m.x + (m.number == keep_to ? dx : 0.0f);
        msg.pose.y_m = m.y;
        msg.pose.sigma_m = m.sigma;
        t.hear(msg, 0);
      }
    };
    hear_all(0);
    t.decide(a, gait::StepCommand::kStop, 64000);
    EXPECT_EQ(t.role(), Role::kAttacker);
    if (keep_to != 0) {  // the mate chosen moves on to 0.1 m past the reach
      EXPECT_EQ(t.pass_to(), keep_to);
      const float reach_x = std::sqrt(static_cast<float>(p.pass_max_m * p.pass_max_m) - 0.25f);
      hear_all(reach_x + 0.33f + 0.1f - 1.3f);
      t.decide(a, gait::StepCommand::kStop, 72000);
    }
    return std::make_tuple(t.pass_to(), t.pass_x_m(), t.pass_y_m());
  };
  TeamParams p;
  p.pass = true;
  const Mate ahead{3, 1.3f, 0.5f, 0.1f}, behind{4, -1.0f, -0.8f, 0.1f};
  const auto [to, x, y] = pass_from(-1.0, {ahead, behind}, p);
  EXPECT_EQ(to, 3);
  EXPECT_FLOAT_EQ(static_cast<float>(x), -1.0f + 1.3f);
  EXPECT_FLOAT_EQ(static_cast<float>(y), 0.5f);
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {behind}, p)), 0);                         // behind
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {{3, 2.6f, 0.0f, 0.1f}, behind}, p)), 0);  // out of reach
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {{3, 0.8f, 0.1f, 0.1f}, behind}, p)), 0);  // too near
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {{3, 1.3f, 0.5f, 0.6f}, behind}, p)), 0);  // lost
  EXPECT_EQ(std::get<0>(pass_from(1.3, {ahead, behind}, p)), 0);                   // near the goal
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, {4, 1.5f, -0.3f, 0.1f}}, p)), 4);  // nearer it
  // Kept 0.1 m past the reach (pass_keep_m 0.2); a new choice would not take it there.
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, p, 3)), 3);
  const float past =
      0.33f + std::sqrt(static_cast<float>(p.pass_max_m * p.pass_max_m) - 0.25f) + 0.1f;
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {{3, past, 0.5f, 0.1f}, behind}, p)), 0);
  // An opponent in the ball's way to it: no pass; a team-mate there, or the lane not looked
  // at: the pass.
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, p, 0, /*blue*/ 1)), 0);
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, p, 0, /*red*/ 0)), 3);
  TeamParams blind = p;
  blind.pass_lane_m = 0;
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, blind, 0, 1)), 3);
  TeamParams off = p;
  off.pass = false;
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, off)), 0);
  TeamParams alone = p;
  alone.coordinated = false;
  EXPECT_EQ(std::get<0>(pass_from(-1.0, {ahead, behind}, alone)), 0);
}

// An attacker that shoots by the pose aims at a point too (the goal), but it is kicking, not
// passing: its intention is KICK and no pass is counted.
TEST(TeamPlayer, ShootingByThePoseIsAKickNotAPass) {
  AttackerParams ap;
  ap.shoot_by_pose = true;
  Attacker a(ap, hand_flc());
  a.restart(0, 0, 0, 0);  // at the centre spot facing the goal it attacks
  TeamParams p;
  p.number = 2;
  p.pass = true;
  TeamPlayer t(p);
  int64_t utime = 0;
  for (int step = 0; step < 6 && a.state() != State::kKick; ++step)
    for (int tick = 0; tick < 48; ++tick, utime += 8000) {
      AttackerInput in;
      in.utime = utime;
      in.decide = tick == 0;
      if (tick % 4 == 0) {
        VisionFrame v = test::see(ap.map, a.head_targets(), Eigen::Vector3d(0.33, 0.0, -0.07));
        v.utime = utime;
        v.frame = static_cast<int32_t>(utime / 32000);
        in.vision = v;
      }
      a.step(in);
      if (in.decide) t.decide(a, gait::StepCommand::kMoveForward, utime);
    }
  ASSERT_EQ(a.state(), State::kKick);
  ASSERT_TRUE(a.aims_at_point());
  t.decide(a, gait::StepCommand::kMoveForward, utime);
  EXPECT_EQ(t.intention(), Intention::kKick);
  EXPECT_EQ(t.passes(), 0);
}

// A supporter that hears its attacker passing stops to meet the ball instead of walking on to
// its place; not when the attacker only kicks, nor with passing or the wait off.
TEST(TeamPlayer, ASupporterWaitsForAPassItHears) {
  const Attacker a(AttackerParams{}, hand_flc());
  auto intention_with = [&](Intention passer, bool pass, bool wait) {
    TeamParams p;
    p.number = 3;
    p.pass = pass;
    p.pass_receive_wait = wait;
    TeamPlayer t(p);
    TeamMessage m2 = from(0, 2, 0), m4 = from(0, 4, 0);
    m2.cost_to_ball_s = 1;  // attacks
    m2.intention = passer;
    m2.ball_known = true;
    m2.pose.x_m = 0.5f;
    m4.cost_to_ball_s = 9;
    m4.pose.x_m = -2.0f;  // defends
    t.hear(m2, 0);
    t.hear(m4, 0);
    const gait::StepCommand c = t.decide(a, gait::StepCommand::kMoveForward, 0);
    EXPECT_EQ(t.role(), Role::kSupporter);
    if (t.intention() == Intention::kWait) {
      EXPECT_TRUE(c == gait::StepCommand::kStop || c == gait::StepCommand::kTurnLeft ||
                  c == gait::StepCommand::kTurnRight);
    }
    return t.intention();
  };
  EXPECT_EQ(intention_with(Intention::kPass, true, true), Intention::kWait);
  EXPECT_EQ(intention_with(Intention::kKick, true, true), Intention::kPosition);
  EXPECT_EQ(intention_with(Intention::kPass, false, true), Intention::kPosition);
  EXPECT_EQ(intention_with(Intention::kPass, true, false), Intention::kPosition);
}

// The goalie with a Block FLC, standing on its place: a shot rolling at it, to pass on its
// left, is met with side steps (the FLC's command, not the walk to its place); the ball lying
// still, it keeps to its place as before. Without a Block FLC it never steps for a shot; nor
// before it knows it is on its place (its first decision).
TEST(TeamPlayer, TheGoalieWithABlockFlcStepsIntoAShotsPath) {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/block.fll");
  ASSERT_TRUE(r.spec.has_value());
  const ApproachBall block = *ApproachBall::build(*r.spec, nullptr);
  const ApproachBall flc = hand_flc();
  auto goalie_decides = [&](const Eigen::Vector2d& v, const ApproachBall* with) {
    Attacker a(AttackerParams{}, flc);
    a.restart(-2.45, 0, 0, 0);  // on its place, facing the field
    const AttackerParams ap;
    for (int k = 0; k < 40; ++k) {  // 40 frames at 30/s of a ball from 2.5 m ahead
      const double t = k / 30.0;
      AttackerInput in;
      in.utime = static_cast<int64_t>(t * 1e6);
      VisionFrame f =
          test::see(ap.map, a.head_targets(), Eigen::Vector3d(2.5 + v.x() * t, v.y() * t, -0.07));
      f.utime = in.utime;
      f.frame = k;
      in.vision = f;
      a.step(in);
    }
    TeamParams p;
    p.number = 1;
    TeamPlayer t(p, with);
    t.decide(a, gait::StepCommand::kMoveForward, 1390000);  // finds itself on its place
    EXPECT_EQ(t.blocks(), 0);
    const gait::StepCommand c = t.decide(a, gait::StepCommand::kMoveForward, 1400000);
    EXPECT_EQ(t.role(), Role::kGoalie);
    return std::make_pair(c, t.blocks());
  };
  // Coming at 1 m/s to pass 0.35 m to its left (0.14 x 2.5).
  const auto [c, n] = goalie_decides({-1.0, 0.14}, &block);
  EXPECT_EQ(c, gait::StepCommand::kSideLeft);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(goalie_decides({-1.0, 0.14}, nullptr).second, 0);
  // Lying still: not a shot, the place as before.
  const auto [c0, n0] = goalie_decides({0, 0}, &block);
  EXPECT_EQ(n0, 0);
  EXPECT_EQ(c0, goalie_decides({0, 0}, nullptr).first);
}

// A goalie on its place that does not see a ball lying near it -- one it saw and lost, or
// one its mates report -- turns toward it while it lies off its heading and steps back from
// one ahead, for goalie_search_s after the ball was known; one lost far away, or with the
// search off, stands facing the field.
TEST(TeamPlayer, TheGoalieLooksForABallNearItThatItDoesNotSee) {
  const ApproachBall flc = hand_flc();
  // `seen`: the ball in view for a third of a second first (robot frame); else a mate's
  // message says where it lies (team frame). Then `lost_for_s` without a frame of it.
  auto goalie = [&](const Eigen::Vector3d& ball, bool seen, double search_m, double lost_for_s) {
    Attacker a(AttackerParams{}, flc);
    a.restart(-2.45, 0, 0, 0);  // on its place, facing the field
    const AttackerParams ap;
    TeamParams p;
    p.number = 1;
    p.goalie_search_m = search_m;
    TeamPlayer t(p);
    int64_t utime = 0;
    for (int k = 0; seen && k < 10; ++k) {
      utime = static_cast<int64_t>(k * 1e6 / 30);
      AttackerInput in;
      in.utime = utime;
      VisionFrame f = test::see(ap.map, a.head_targets(), ball);
      f.utime = utime;
      f.frame = k;
      in.vision = f;
      a.step(in);
    }
    EXPECT_EQ(a.map().ball().known, seen);
    t.decide(a, gait::StepCommand::kMoveForward, utime);  // finds itself on its place
    EXPECT_EQ(t.searches(), 0);
    const int64_t lost = utime + static_cast<int64_t>(lost_for_s * 1e6);
    for (int64_t u = utime + 100000; u <= lost; u += 100000) {
      AttackerInput in;
      in.utime = u;
      a.step(in);
    }
    EXPECT_FALSE(a.map().ball().known);
    if (!seen) {
      TeamMessage m = from(0, 3, 0, lost);
      m.ball_known = true;
      m.ball_x_m = ball.x();
      m.ball_y_m = ball.y();
      t.hear(m, lost);
    }
    const gait::StepCommand c = t.decide(a, gait::StepCommand::kMoveForward, lost);
    EXPECT_EQ(t.role(), Role::kGoalie);
    return std::make_pair(c, t.searches());
  };
  using C = gait::StepCommand;
  const Eigen::Vector3d left(0.25, 0.3, -0.07), right(0.25, -0.3, -0.07);
  EXPECT_EQ(goalie(left, true, 1.0, 6), std::make_pair(C::kTurnLeft, 1));
  EXPECT_EQ(goalie(right, true, 1.0, 6), std::make_pair(C::kTurnRight, 1));
  // A mate's ball at its paws, ahead (team frame: 0.25 m in front of it): it steps back.
  EXPECT_EQ(goalie({-2.2, 0.05, 0}, false, 1.0, 1), std::make_pair(C::kBackward, 1));
  // Off, lost far away, or lost longer ago than goalie_search_s (10 s): it stands.
  EXPECT_EQ(goalie(left, true, 0.0, 6), std::make_pair(C::kStop, 0));
  EXPECT_EQ(goalie({2.5, 0.3, -0.07}, true, 1.0, 6), std::make_pair(C::kStop, 0));
  EXPECT_EQ(goalie(left, true, 1.0, 11), std::make_pair(C::kStop, 0));
}

}  // namespace
}  // namespace quadfuzz::behaviors
