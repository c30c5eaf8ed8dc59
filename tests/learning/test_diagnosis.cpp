// The failure taxonomy on runs built by hand: each class, and the counters behind it.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfuzz/learning/diagnosis.hpp"

namespace quadfuzz::learning {
namespace {

using behaviors::State;
using gait::StepCommand;

scenario::Scenario diagnosis_scenario() {
  scenario::Scenario sc;
  sc.task.kind = scenario::TaskSpec::Kind::kApproach;
  sc.task.success_dist_m = 0.45;
  sc.task.success_theta_rad = 20 * M_PI / 180;
  sc.task.success_alpha_rad = 25 * M_PI / 180;
  return sc;  // legged2005: the goal's centre at (2.7, 0)
}

runtime::StepSample sample(double x, double y, double heading, double bx, double by, State st,
                           StepCommand c) {
  runtime::StepSample s;
  s.x_m = x;
  s.y_m = y;
  s.heading_rad = heading;
  s.ball_x_m = bx;
  s.ball_y_m = by;
  s.state = st;
  s.command = c;
  return s;
}

// Ends the run at its last sample (truth = the last sample) and fills the result as the
// lockstep runner would.
runtime::RunResult finish(std::vector<runtime::StepSample> samples, const scenario::Scenario& sc) {
  runtime::RunResult r;
  r.samples = std::move(samples);
  const runtime::StepSample& a = r.samples.front();
  const runtime::StepSample& z = r.samples.back();
  r.start.ball = sim::Vec3(a.ball_x_m, a.ball_y_m, 0);
  r.end.ball = sim::Vec3(z.ball_x_m, z.ball_y_m, 0);
  r.final = state_at(z, sc.world.field);
  r.success = runtime::in_success_region(sc.task, r.final);
  r.steps = static_cast<int>(r.samples.size());
  r.last_record.state = z.state;  // the FSM's record of its last decision
  return r;
}

TEST(Diagnosis, BehindTheBallFacingTheGoalIsASuccess) {
  const scenario::Scenario sc = diagnosis_scenario();
  const runtime::RunResult r =
      finish({sample(0, 0, 0, 1, 0, State::kLookForBall, StepCommand::kStop),
              sample(0.3, 0, 0, 1, 0, State::kApproachBall, StepCommand::kMoveForward),
              sample(0.6, 0, 0, 1, 0, State::kApproachBall, StepCommand::kStop)},
             sc);
  const Diagnosis d = diagnose(r, sc);
  EXPECT_EQ(d.run_class, RunClass::kSuccess);
  EXPECT_EQ(d.steps_in_state[static_cast<size_t>(State::kApproachBall)], 2);
  EXPECT_EQ(d.transitions, 1);
  EXPECT_EQ(d.steps_in_success, 1);
  EXPECT_FALSE(d.passed_success);
  EXPECT_EQ(d.ball_lost, 0);
  EXPECT_EQ(d.lost_at_m, -1);
  EXPECT_NEAR(d.closest_m, 0.4, 1e-12);
  EXPECT_EQ(d.commands[static_cast<size_t>(StepCommand::kStop)], 2);
}

TEST(Diagnosis, NearAndFacingButOnTheGoalsSideIsTheWrongSide) {
  const scenario::Scenario sc = diagnosis_scenario();
  // In front of the ball, between it and the goal, looking back at it: alpha = 180 deg.
  const runtime::RunResult r =
      finish({sample(1.6, 0, M_PI, 1, 0, State::kApproachBall, StepCommand::kTurnLeft),
              sample(1.3, 0, M_PI, 1, 0, State::kApproachBall, StepCommand::kTurnRight)},
             sc);
  const Diagnosis d = diagnose(r, sc);
  EXPECT_EQ(d.run_class, RunClass::kWrongSide);
  EXPECT_EQ(d.reversals, 1);  // LT then RT: dithering
}

TEST(Diagnosis, NearButLookingAwayIsNotFacing) {
  const scenario::Scenario sc = diagnosis_scenario();
  const runtime::RunResult r =
      finish({sample(0.7, 0, M_PI / 2, 1, 0, State::kApproachBall, StepCommand::kTurnRight)}, sc);
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kNotFacing);
}

TEST(Diagnosis, TheBallOutOfSightAtTheEndIsALostBall) {
  const scenario::Scenario sc = diagnosis_scenario();
  const runtime::RunResult r =
      finish({sample(0, 0, 0, 1, 0, State::kLookForBall, StepCommand::kStop),
              sample(0.2, 0, 0, 1, 0, State::kApproachBall, StepCommand::kMoveForward),
              sample(0.2, 0, 0, 1, 0, State::kLookForBall, StepCommand::kStop)},
             sc);
  const Diagnosis d = diagnose(r, sc);
  EXPECT_EQ(d.run_class, RunClass::kLostBall);
  EXPECT_EQ(d.ball_lost, 1);
  EXPECT_NEAR(d.lost_at_m, 0.8, 1e-12);  // where it was on the step before the loss
}

TEST(Diagnosis, FarIsPushedWhenTheRobotWalkedTheBallAway) {
  const scenario::Scenario sc = diagnosis_scenario();
  std::vector<runtime::StepSample> pushing, chasing;
  for (int k = 0; k <= 10; ++k) {
    // The ball 0.2 m ahead of the chest all the way (pushed), ending 0.6 m ahead.
    const double x = 0.1 * k;
    pushing.push_back(sample(x, 0, 0, x + (k == 10 ? 0.6 : 0.2), 0, State::kApproachBall,
                             StepCommand::kMoveForward));
    chasing.push_back(sample(x - 2, 0, 0, 1, 0, State::kApproachBall, StepCommand::kMoveForward));
  }
  const Diagnosis p = diagnose(finish(pushing, sc), sc);
  EXPECT_EQ(p.run_class, RunClass::kFarPushed);
  EXPECT_NEAR(p.pushed_m, 1.0 + 0.4, 1e-9);
  EXPECT_NEAR(p.ball_moved_m, 1.4, 1e-9);
  const Diagnosis c = diagnose(finish(chasing, sc), sc);
  EXPECT_EQ(c.run_class, RunClass::kFar);
  EXPECT_EQ(c.pushed_m, 0.0);
}

TEST(Diagnosis, PassingThroughTheGoalPositionWithoutStoppingThereIsCounted) {
  const scenario::Scenario sc = diagnosis_scenario();
  const runtime::RunResult r =
      finish({sample(0.6, 0, 0, 1, 0, State::kApproachBall, StepCommand::kMoveForward),
              sample(0.9, 0, 0, 1.1, 0, State::kApproachBall, StepCommand::kMoveForward),
              sample(1.0, 0, M_PI / 2, 1.1, 0, State::kApproachBall, StepCommand::kTurnLeft)},
             sc);
  const Diagnosis d = diagnose(r, sc);
  EXPECT_EQ(d.run_class, RunClass::kNotFacing);
  EXPECT_TRUE(d.passed_success);
  EXPECT_EQ(d.steps_in_success, 2);
}

TEST(Diagnosis, AFallComesFirstAndTheAttackIsJudgedByTheGoal) {
  scenario::Scenario sc = diagnosis_scenario();
  runtime::RunResult r =
      finish({sample(0.6, 0, 0, 1, 0, State::kApproachBall, StepCommand::kStop)}, sc);
  r.fell = true;
  r.success = false;
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kFell);
  sc.task.kind = scenario::TaskSpec::Kind::kAttack;
  r.fell = false;
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kOutOfSteps);  // in position, no goal
  r.out_of_play = true;  // the ball went out, which ended the run
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kOutOfPlay);
  r.fell = true;
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kFell);
  r.fell = r.out_of_play = false;
  r.scored = true;
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kSuccess);
  // A task judged by its own arrival (a pass, a dribble) is a success when it says so.
  sc.task.kind = scenario::TaskSpec::Kind::kPass;
  r.scored = false;
  r.success = true;
  EXPECT_EQ(diagnose(r, sc).run_class, RunClass::kSuccess);
  r.success = false;
  EXPECT_NE(diagnose(r, sc).run_class, RunClass::kSuccess);
}

TEST(Diagnosis, EveryClassHasAName) {
  for (int c = 0; c < kNumRunClasses; ++c)
    EXPECT_STRNE(to_string(static_cast<RunClass>(c)), "?") << c;
}

}  // namespace
}  // namespace quadfuzz::learning
