// Faults injected between the simulated body and the controller (scenario [faults],
// runtime/faults.hpp), each with its asserted outcome and the counters that saw it: the
// attacker from the paper's start scores anyway through lost, bursty, doubled and
// reordered frames and false ball detections; a silent controller leaves the robot
// standing and the attacker scores once it is back; servo faults (weak, stuck, dead) are
// counted and a fall they cause is detected. (docs/reliability.md has the figures.)
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/runtime/lockstep.hpp"

namespace quadfuzz::runtime {
namespace {

struct Rig {
  scenario::Scenario scenario;
  sim::RobotDescription robot;
  RobotConfig config;
  behaviors::ApproachBall flc;
};

Rig attacker() {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/attacker.toml", "");
  EXPECT_TRUE(s.scenario);
  auto r = sim::load_robot(s.scenario->model_path);
  auto f = fuzzy::read_fll_file(s.scenario->task.flc_path);
  auto a = behaviors::ApproachBall::build(*f.spec, nullptr);
  RobotConfig c = scenario::controller_config(*s.scenario);
  return {*s.scenario, *r.robot, c, *a};
}

RunResult run(const scenario::FaultSpec& faults, double seconds = 0) {
  Rig g = attacker();
  g.scenario.faults = faults;
  if (seconds > 0) g.scenario.seconds = seconds;
  RunOptions o;
  o.stop_at_end = true;
  return run_lockstep(g.scenario, g.robot, g.config, g.flc, o);
}

TEST(Faults, NoFaultsCountNothing) {
  const RunResult r = run({});
  EXPECT_TRUE(r.scored);
  EXPECT_EQ(r.faults.vision_dropped + r.faults.vision_duplicated + r.faults.vision_delayed +
                r.faults.false_balls + r.faults.silent_ticks,
            0);
  EXPECT_FALSE(r.faults.servo_failed);
}

// Each frame fault on its own, at rates well above a real camera link's: the attacker
// scores anyway (in more steps than the 122 without faults, but for duplicates), upright, and
// the counters saw them. (All four at once, it ran out of time: docs/reliability.md.)
TEST(Faults, LostBurstyDoubledAndReorderedFramesAreSurvived) {
  struct Case {
    const char* name;
    scenario::FaultSpec f;
  };
  std::vector<Case> cases(4);
  cases[0].name = "20 % of the frames lost";
  cases[0].f.vision_drop = 0.2;
  cases[1].name = "no frame for 1 s every 5 s";
  cases[1].f.vision_burst_every_s = 5;
  cases[1].f.vision_burst_s = 1;
  cases[2].name = "10 % of the frames twice";
  cases[2].f.vision_duplicate = 0.1;
  cases[3].name = "10 % of the frames after the next one";
  cases[3].f.vision_delay = 0.1;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const RunResult r = run(c.f);
    EXPECT_TRUE(r.scored);
    EXPECT_FALSE(r.fell);
    const double frames = static_cast<double>(r.vision_frames);
    if (c.f.vision_drop > 0) {
      EXPECT_GT(r.faults.vision_dropped, 0.15 * frames);
      EXPECT_LT(r.faults.vision_dropped, 0.25 * frames);
    }
    if (c.f.vision_burst_s > 0) {
      EXPECT_EQ(r.faults.vision_burst_dropped, r.faults.vision_dropped);
      EXPECT_GT(r.faults.vision_burst_dropped, 0.15 * frames);  // 1 s in 5 s
    }
    if (c.f.vision_duplicate > 0) {
      EXPECT_GT(r.faults.vision_duplicated, 0.05 * frames);
    }
    if (c.f.vision_delay > 0) {
      EXPECT_GT(r.faults.vision_delayed, 0.05 * frames);
    }
    std::printf("%s: scored after %d steps\n", c.name, r.steps);
  }
}

TEST(Faults, AFaultyRunRepeatsForItsSeed) {
  scenario::FaultSpec f;
  f.vision_drop = 0.2;
  f.vision_delay = 0.1;
  f.false_ball = 0.01;
  const RunResult a = run(f, 10), b = run(f, 10);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.faults.vision_dropped, b.faults.vision_dropped);
  EXPECT_EQ(a.faults.false_balls, b.faults.false_balls);
  EXPECT_EQ(a.end.body.translation(), b.end.body.translation());
  f.seed = 99;  // the faults' own stream
  const RunResult c = run(f, 10);
  EXPECT_NE(c.faults.vision_dropped, a.faults.vision_dropped);
}

// A false ball in 1 % of the frames that miss the real one: scored anyway. (At 5 % the
// attacker no longer scores within its 600 steps on any of 4 seeds: an open finding,
// docs/reliability.md.)
TEST(Faults, FalseBallDetectionsAreSurvivedAtOnePercent) {
  scenario::FaultSpec f;
  f.false_ball = 0.01;
  const RunResult r = run(f);
  EXPECT_TRUE(r.scored);
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.faults.false_balls, 0);
}

TEST(Faults, ASilentControllerLeavesTheRobotStandingAndItScoresOnceBack) {
  scenario::FaultSpec f;
  f.controller_silent_from_s = 5;
  f.controller_silent_s = 3;
  const RunResult r = run(f);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.scored);
  EXPECT_EQ(r.faults.silent_ticks, 375);  // 3 s of 8 ms ticks
}

TEST(Faults, ServoFaultsAreCountedAndAFallTheyCauseIsDetected) {
  scenario::FaultSpec f;
  f.servo_joint = "lf_j3";  // the left front knee
  f.servo_from_s = 2;
  for (const auto kind : {scenario::FaultSpec::Servo::kWeak, scenario::FaultSpec::Servo::kStuck,
                          scenario::FaultSpec::Servo::kDead}) {
    f.servo = kind;
    const RunResult r = run(f, 30);
    EXPECT_TRUE(r.faults.servo_failed) << static_cast<int>(kind);
    // Weak (half the torque): the trot carries on. Stuck or dead: it may fall; if it does,
    // the run says so and ends there.
    if (kind == scenario::FaultSpec::Servo::kWeak) {
      EXPECT_FALSE(r.fell);
    }
    if (r.fell) {
      EXPECT_LT(r.sim_time_s, 30);
    }
    std::printf("servo fault %d: %s after %.1f s, %d steps%s\n", static_cast<int>(kind),
                r.fell ? "fell" : "upright", r.sim_time_s, r.steps, r.scored ? ", scored" : "");
  }
}

}  // namespace
}  // namespace quadfuzz::runtime
