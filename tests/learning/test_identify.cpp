// Step-model identification in ODE, short: every command moves the way it should, nothing
// falls, a seed gives the same model twice, and the second order adds the triples.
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
  // The odometries against the truth, step by step (docs/localisation.md, "The odometry";
  // 2000 steps: stance 9 mm, 5 mm, 2.1 deg; commanded 24 mm, 12 mm, 7.9 deg): the paws on
  // the ground follow the body two to four times closer than the commanded velocity, which
  // runs half a cycle ahead of it.
  const OdometryFit& st = r.stance_odometry;
  const OdometryFit& cm = r.commanded_odometry;
  EXPECT_EQ(st.steps, 360);
  EXPECT_EQ(cm.steps, 360);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(st.rms_raw(k), 0.6 * cm.rms_raw(k)) << k;
    EXPECT_LE(st.rms_fitted(k), st.rms_raw(k)) << k;  // least squares never fits worse than I
  }
  EXPECT_LT(st.rms_raw(0), 0.015);
  EXPECT_LT(st.rms_raw(2), 4 * M_PI / 180);
  EXPECT_NEAR(st.matrix(0, 0), 0.9, 0.1);  // the body makes about 90 % of the paws' stroke
  const IdentifyResult again = identify(g.scenario, g.robot, o);
  EXPECT_EQ(again.model.to_toml(), r.model.to_toml());
}

// Order 2 records the same steps (the same pairs) and every one also under its triple.
TEST(Identify, SecondOrderKeepsThePairsAndAddsTheTriples) {
  const Rig g = rig();
  IdentifyOptions o;
  o.steps = 120;
  o.steps_per_run = 60;
  const IdentifyResult first = identify(g.scenario, g.robot, o);
  o.order = 2;
  const IdentifyResult second = identify(g.scenario, g.robot, o);
  EXPECT_EQ(first.model.order(), 1);
  EXPECT_EQ(second.model.order(), 2);
  int triples = 0;
  for (int b = 0; b < gait::kNumStepCommands; ++b)
    for (int p = 0; p < gait::kNumStepCommands; ++p)
      for (int c = 0; c < gait::kNumStepCommands; ++c) {
        const auto cmd = [](int i) { return static_cast<StepCommand>(i); };
        triples += second.model.triple(cmd(b), cmd(p), cmd(c)).count;
        if (b == 0) {
          const StepStats x = first.model.pair(cmd(p), cmd(c)),
                          y = second.model.pair(cmd(p), cmd(c));
          EXPECT_EQ(x.count, y.count);
          EXPECT_LT((x.mean - y.mean).norm(), 1e-12);
        }
      }
  EXPECT_EQ(triples, 120);
}

TEST(Identify, RejectsBadOptions) {
  const Rig g = rig();
  IdentifyOptions o;
  o.steps = 0;
  EXPECT_THROW(identify(g.scenario, g.robot, o), std::invalid_argument);
  o = IdentifyOptions{};
  o.order = 3;
  EXPECT_THROW(identify(g.scenario, g.robot, o), std::invalid_argument);
  scenario::Scenario s = g.scenario;
  s.world.physics.step_s = 0.003;
  EXPECT_THROW(identify(s, g.robot, IdentifyOptions{}), std::runtime_error);
}

}  // namespace
}  // namespace quadfuzz::learning
