// RobotController: behaviours -> actuation delay -> motion node, tick by tick.
#include <gtest/gtest.h>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"

namespace quadfuzz::runtime {
namespace {

behaviors::ApproachBall shipped_flc() {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  EXPECT_TRUE(r.spec);
  return *behaviors::ApproachBall::build(*r.spec, nullptr);
}

RobotConfig config(int delay, std::optional<gait::StepCommand> fixed) {
  RobotConfig c;
  c.delay_steps = delay;
  c.fixed_command = fixed;
  EXPECT_TRUE(c.validate().empty());
  return c;
}

TEST(RobotController, DecidesOncePerCycleAfterSettlingAndDelaysByOneStep) {
  RobotController ctl(config(1, gait::StepCommand::kMoveForward), shipped_flc());
  const int cycle = ctl.config().motion.gait.cycle_ticks;
  std::vector<int64_t> decided_at, executing_from;
  gait::StepCommand last = gait::StepCommand::kStop;
  for (int64_t k = 0; k < 6 * cycle; ++k) {
    const RobotOutput o = ctl.step({k * 8000, std::nullopt});
    if (o.decided) decided_at.push_back(k);
    const auto sent = static_cast<gait::StepCommand>(o.sent.command);
    if (sent != last) executing_from.push_back(k);
    last = sent;
    EXPECT_EQ(o.sent.seq, k);  // one command message per tick, consecutive numbers
  }
  ASSERT_GE(decided_at.size(), 3u);
  EXPECT_EQ(decided_at[0], 2 * cycle);  // two cycles of standing first
  EXPECT_EQ(decided_at[1] - decided_at[0], cycle);
  // One step of delay: MF decided at 2 cycles runs from the next decision on.
  ASSERT_EQ(executing_from.size(), 1u);
  EXPECT_EQ(executing_from[0], 3 * cycle);
}

TEST(RobotController, WithoutDelayTheDecisionRunsAtOnce) {
  RobotController ctl(config(0, gait::StepCommand::kTurnLeft), shipped_flc());
  const int cycle = ctl.config().motion.gait.cycle_ticks;
  for (int64_t k = 0; k <= 2 * cycle; ++k) {
    const RobotOutput o = ctl.step({k * 8000, std::nullopt});
    const auto want = k < 2 * cycle ? gait::StepCommand::kStop : gait::StepCommand::kTurnLeft;
    EXPECT_EQ(static_cast<gait::StepCommand>(o.sent.command), want) << k;
  }
}

TEST(RobotController, BehavioursLookForTheBallWhenNothingIsSeenAndTicksDoNotAllocate) {
  RobotController ctl(config(1, std::nullopt), shipped_flc());
  const int cycle = ctl.config().motion.gait.cycle_ticks;
  for (int64_t k = 0; k < 3 * cycle; ++k)
    ctl.step({k * 8000, behaviors::VisionFrame{}});
  test::AllocCounter::start();
  for (int64_t k = 3 * cycle; k < 20 * cycle; ++k)
    ctl.step({k * 8000, k % 4 == 0 ? std::optional(behaviors::VisionFrame{}) : std::nullopt});
  EXPECT_EQ(test::AllocCounter::stop(), 0u);
  EXPECT_EQ(ctl.attacker().state(), behaviors::State::kLookForBall);
  EXPECT_EQ(ctl.attacker().record().command, gait::StepCommand::kTurnLeft);  // after a sweep
}

TEST(RobotConfig, RejectsABadDelayAndABadSettle) {
  RobotConfig c;
  c.delay_steps = 9;
  c.settle_cycles = -1;
  const auto e = c.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("delay_steps"), std::string::npos);
  EXPECT_NE(e[1].find("settle_cycles"), std::string::npos);
}

}  // namespace
}  // namespace quadfuzz::runtime
