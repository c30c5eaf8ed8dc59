// Step-model identification in ODE, short: every command moves the way it should, nothing
// falls, and a seed gives the same model twice.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "quadfuzz/learning/identify.hpp"

namespace quadfuzz::learning {
namespace {

using gait::StepCommand;

struct Rig {
  scenario::Scenario scenario;
  sim::RobotDescription robot;
};

Rig rig() {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/walk.toml", "");
  EXPECT_TRUE(s.scenario) << (s.errors.empty() ? "" : s.errors[0]);
  auto r = sim::load_robot(s.scenario->model_path);
  EXPECT_TRUE(r.robot);
  return {*s.scenario, *r.robot};
}

TEST(Identify, EveryCommandMovesItsWayAndASeedRepeats) {
  const Rig g = rig();
  IdentifyOptions o;
  o.steps = 360;
  o.steps_per_run = 60;
  const IdentifyResult r = identify(g.scenario, g.robot, o);
  EXPECT_EQ(r.model.total(), 360);
  EXPECT_EQ(r.falls, 0);
  EXPECT_EQ(r.runs, 6);
  for (int c = 0; c < gait::kNumStepCommands; ++c)
    EXPECT_GE(r.model.command(static_cast<StepCommand>(c)).count, 20) << c;
  // Per command, whatever came before (the velocity blends over the step, so a command
  // after its opposite still moves the old way: pooled means are smaller than steady ones).
  EXPECT_GT(r.model.command(StepCommand::kMoveForward).mean(0), 0.01);
  EXPECT_GT(r.model.command(StepCommand::kTurnLeft).mean(2), 0.05);
  EXPECT_LT(r.model.command(StepCommand::kTurnRight).mean(2), -0.05);
  EXPECT_GT(r.model.command(StepCommand::kSideLeft).mean(1), 0.005);
  EXPECT_LT(r.model.command(StepCommand::kSideRight).mean(1), -0.005);
  EXPECT_LT(std::fabs(r.model.command(StepCommand::kStop).mean(0)),
            r.model.command(StepCommand::kMoveForward).mean(0));
  // A repeated command: the steady step.
  const StepStats mf = r.model.pair(StepCommand::kMoveForward, StepCommand::kMoveForward);
  const StepStats back = r.model.pair(StepCommand::kBackward, StepCommand::kBackward);
  ASSERT_GE(mf.count, 2);
  ASSERT_GE(back.count, 2);
  EXPECT_GT(mf.mean(0), 0.03);
  EXPECT_LT(back.mean(0), -0.01);
  const IdentifyResult again = identify(g.scenario, g.robot, o);
  EXPECT_EQ(again.model.to_toml(), r.model.to_toml());
}

TEST(Identify, RejectsBadOptions) {
  const Rig g = rig();
  IdentifyOptions o;
  o.steps = 0;
  EXPECT_THROW(identify(g.scenario, g.robot, o), std::invalid_argument);
  scenario::Scenario s = g.scenario;
  s.world.physics.step_s = 0.003;
  EXPECT_THROW(identify(s, g.robot, IdentifyOptions{}), std::runtime_error);
}

}  // namespace
}  // namespace quadfuzz::learning
