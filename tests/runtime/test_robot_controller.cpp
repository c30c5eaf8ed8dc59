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

// The paw kick with a gait it does not fit (a kick of every command's STOP) is named, not
// run; without the paw kick the same gait is fine.
TEST(RobotConfig, ThePawKickWithAGaitItDoesNotFitIsAnError) {
  RobotConfig c;
  c.behavior.kick.paw = true;
  EXPECT_TRUE(c.validate().empty());
  c.motion.gait.kick.strike_x_m = 0.30;  // beyond the leg's reach
  const auto e = c.validate();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("kick.paw: expected a gait the paw kick fits; gait.kick: the left kick's "
                       "tick ",
                       0),
            0u)
      << e[0];
  c.behavior.kick.paw = false;
  EXPECT_TRUE(c.validate().empty());
}

TEST(RobotController, DecidesOncePerCycleAfterSettlingAndDelaysByOneStep) {
  RobotController ctl(config(1, gait::StepCommand::kMoveForward), shipped_flc());
  const int cycle = ctl.config().motion.gait.cycle_ticks;
  std::vector<int64_t> decided_at, executing_from;
  gait::StepCommand last = gait::StepCommand::kStop;
  for (int64_t k = 0; k < 6 * cycle; ++k) {
    const RobotOutput o = ctl.step({k * 8000, std::nullopt, std::nullopt});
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
    const RobotOutput o = ctl.step({k * 8000, std::nullopt, std::nullopt});
    const auto want = k < 2 * cycle ? gait::StepCommand::kStop : gait::StepCommand::kTurnLeft;
    EXPECT_EQ(static_cast<gait::StepCommand>(o.sent.command), want) << k;
  }
}

TEST(RobotController, BehavioursLookForTheBallWhenNothingIsSeenAndTicksDoNotAllocate) {
  RobotController ctl(config(1, std::nullopt), shipped_flc());
  const int cycle = ctl.config().motion.gait.cycle_ticks;
  for (int64_t k = 0; k < 3 * cycle; ++k)
    ctl.step({k * 8000, behaviors::VisionFrame{}, std::nullopt});
  test::AllocCounter::start();
  for (int64_t k = 3 * cycle; k < 20 * cycle; ++k)
    ctl.step({k * 8000, k % 4 == 0 ? std::optional(behaviors::VisionFrame{}) : std::nullopt,
              std::nullopt});
  EXPECT_EQ(test::AllocCounter::stop(), 0u);
  EXPECT_EQ(ctl.attacker().state(), behaviors::State::kLookForBall);
  EXPECT_EQ(ctl.attacker().record().command, gait::StepCommand::kTurnLeft);  // after a sweep
}

// The tilt guard: level is how the trunk's accelerometer read while settling (here a 6 deg
// nose-up stance); walking with the body within the guard changes nothing, a pitch or roll
// beyond it replaces the executed command with the reaction for the hold, then walking goes on.
TEST(RobotController, TheTiltGuardStopsTheWalkWhileTheBodyTipsAndOnlyThen) {
  RobotConfig c = config(0, gait::StepCommand::kMoveForward);
  c.tilt_guard_rad = 8 * M_PI / 180;
  c.tilt_reaction = gait::StepCommand::kBackward;
  c.tilt_hold_steps = 1;
  RobotController ctl(c, shipped_flc());
  const int cycle = c.motion.gait.cycle_ticks;
  auto up = [](double pitch_deg, double roll_deg) {  // +g along the body's up axis
    const double p = pitch_deg * M_PI / 180, r = roll_deg * M_PI / 180;
    return std::array<double, 3>{9.81 * std::sin(p), 9.81 * std::cos(p) * std::sin(r),
                                 9.81 * std::cos(p) * std::cos(r)};
  };
  int64_t k = 0;
  auto run = [&](int ticks, double pitch_deg, double roll_deg) {
    std::vector<gait::StepCommand> sent;
    for (int i = 0; i < ticks; ++i, ++k)
      sent.push_back(ctl.step({k * 8000, std::nullopt, up(pitch_deg, roll_deg)}).sent.command);
    return sent;
  };
  run(2 * cycle, 6, 0);                          // settling: 6 deg nose up is level for this stance
  for (gait::StepCommand s : run(cycle, 12, 3))  // within 8 deg of the stance: walking
    EXPECT_EQ(s, gait::StepCommand::kMoveForward);
  EXPECT_EQ(ctl.tilt_trips(), 0);
  const auto tipped = run(1, 15, 0);  // 9 deg beyond the stance: the guard takes over ...
  EXPECT_EQ(tipped[0], gait::StepCommand::kBackward);
  const auto held = run(cycle - 1, 6, 0);  // ... for one step after the last tipped tick
  for (gait::StepCommand s : held)
    EXPECT_EQ(s, gait::StepCommand::kBackward);
  EXPECT_EQ(run(1, 6, 0)[0], gait::StepCommand::kMoveForward);
  EXPECT_EQ(run(1, 6, -9)[0], gait::StepCommand::kBackward);  // a roll beyond the guard too
  EXPECT_EQ(ctl.tilt_trips(), 2);
  RobotConfig off = config(0, gait::StepCommand::kMoveForward);
  off.tilt_guard_rad = 0;  // off
  RobotController unguarded(off, shipped_flc());
  for (int64_t j = 0; j < 3 * cycle; ++j)
    unguarded.step({j * 8000, std::nullopt, up(j < 2 * cycle ? 6 : 40, 0)});
  EXPECT_EQ(unguarded.tilt_trips(), 0);
}

// The body watchdog: once the trunk has reported, a silence longer than body_silence_s
// (0.1 s: 12 ticks of 8 ms) holds the last targets -- no step, no decision, nothing sent --
// and when the readings come again the walk goes on exactly where it stopped: the same
// targets, tick for tick, as a controller whose body never fell silent.
TEST(RobotController, TheBodyWatchdogHoldsTheJointsWhileTheTrunkIsSilentThenGoesOn) {
  const RobotConfig c = config(0, gait::StepCommand::kMoveForward);
  ASSERT_DOUBLE_EQ(c.body_silence_s, 0.1);
  RobotController steady(c, shipped_flc()), stalled(c, shipped_flc());
  const int cycle = c.motion.gait.cycle_ticks;
  const std::array<double, 3> level{0, 0, 9.81};
  std::vector<RobotOutput> want;  // the steady controller's outputs, tick by tick
  for (int64_t k = 0; k < 8 * cycle; ++k)
    want.push_back(steady.step({k * 8000, {}, level}));
  const int64_t stall_at = 3 * cycle + 5;  // mid-step, walking
  int64_t k = 0, t = 0;
  for (; k < stall_at; ++k, ++t)
    stalled.step({t * 8000, {}, level});
  // 1.5 s without a reading: 12 ticks blind (within the silence allowed), then held.
  RobotOutput last_running;
  for (int i = 0; i < 188; ++i, ++t) {
    const RobotOutput o = stalled.step({t * 8000, {}, std::nullopt});
    if (i < 12) {
      ASSERT_FALSE(o.held) << i;
      EXPECT_EQ(o.motion.walk.joints, want[static_cast<size_t>(k)].motion.walk.joints) << i;
      last_running = o;
      ++k;
    } else {
      ASSERT_TRUE(o.held) << i;
      EXPECT_FALSE(o.decided);
      EXPECT_EQ(o.motion.walk.joints, last_running.motion.walk.joints) << i;
      EXPECT_EQ(o.sent.seq, last_running.sent.seq);  // nothing new to send
    }
  }
  EXPECT_EQ(stalled.body_holds(), 1);
  EXPECT_EQ(stalled.held_ticks(), 188 - 12);
  EXPECT_EQ(stalled.ticks(), k);
  for (; k < 8 * cycle; ++k, ++t) {  // readings again: on from the tick where it stopped
    const RobotOutput o = stalled.step({t * 8000, {}, level});
    ASSERT_FALSE(o.held);
    EXPECT_EQ(o.motion.walk.joints, want[static_cast<size_t>(k)].motion.walk.joints) << k;
    EXPECT_EQ(o.decided, want[static_cast<size_t>(k)].decided) << k;
    EXPECT_EQ(o.sent.seq, want[static_cast<size_t>(k)].sent.seq) << k;
  }
  EXPECT_GT(stalled.motion().counters().commands, 0u);
  EXPECT_EQ(stalled.motion().counters().watchdog_trips, steady.motion().counters().watchdog_trips);
  // Never heard, never held (a controller run without the body's feed walks as before);
  // and 0 s turns the watchdog off.
  RobotConfig off = c;
  off.body_silence_s = 0;
  RobotController deaf(c, shipped_flc()), unwatched(off, shipped_flc());
  for (int64_t j = 0; j < 4 * cycle; ++j) {
    EXPECT_FALSE(deaf.step({j * 8000, {}, std::nullopt}).held);
    EXPECT_FALSE(
        unwatched.step({j * 8000, {}, j < cycle ? std::optional(level) : std::nullopt}).held);
  }
  EXPECT_EQ(deaf.body_holds() + unwatched.body_holds(), 0);
}

TEST(RobotConfig, RejectsABadDelayAndABadSettle) {
  RobotConfig c;
  c.delay_steps = 9;
  c.settle_cycles = -1;
  c.body_silence_s = -0.1;
  const auto e = c.validate();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].find("delay_steps"), std::string::npos);
  EXPECT_NE(e[1].find("settle_cycles"), std::string::npos);
  EXPECT_NE(e[2].find("safety.body_silence_s"), std::string::npos);
}

}  // namespace
}  // namespace quadfuzz::runtime
