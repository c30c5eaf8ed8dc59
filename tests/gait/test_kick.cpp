// The paw kick: its phases as paw positions, and the engine's handling of a kick command --
// stand first, kick once per request, whole cycles, back to the walk, a walk cancels it, a
// gait the kick does not fit answers with STOP -- with no heap allocation.
#include <gtest/gtest.h>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "walk_input.hpp"

namespace quadfuzz::gait {
namespace {

using test::cmd;

TEST(KickPose, StartsAndEndsStandingAndStrikesThroughTheStrikePoint) {
  const RobotModel model;
  const GaitParams gp;
  const WalkEngine engine(model, gp);
  const KickParams& p = gp.kick;
  const auto& homes = engine.homes();
  for (const bool left : {true, false}) {
    const size_t kicker = left ? 0 : 1;
    const double side = left ? 1 : -1;
    // The last tick: every paw at its neutral point; the first: a 1/shift_ticks share of
    // the shift.
    const KickPose last = kick_pose(p, homes, left, p.ticks() - 1);
    const KickPose first = kick_pose(p, homes, left, 0);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_LT((last.paws[i] - homes[i]).norm(), 1e-12) << i;
      EXPECT_NEAR((first.paws[i] - homes[i]).x(), p.shift_x_m / p.shift_ticks, 1e-12);
      EXPECT_NEAR((first.paws[i] - homes[i]).y(), side * p.shift_y_m / p.shift_ticks, 1e-12);
    }
    // The strike's last tick: the kicking paw at the strike point, the others shifted and
    // on the ground.
    const int struck = p.shift_ticks + p.lift_ticks + p.strike_ticks - 1;
    const KickPose s = kick_pose(p, homes, left, struck);
    EXPECT_NEAR(s.paws[kicker].x(), p.strike_x_m, 1e-12);
    EXPECT_NEAR(s.paws[kicker].y(), side * p.paw_y_m, 1e-12);
    EXPECT_NEAR(s.paws[kicker].z(), homes[kicker].z() + p.strike_z_m, 1e-12);
    EXPECT_FALSE(s.on_ground[kicker]);
    for (size_t i = 0; i < 4; ++i) {
      if (i == kicker) continue;
      EXPECT_TRUE(s.on_ground[i]);
      EXPECT_NEAR(s.paws[i].y() - homes[i].y(), side * p.shift_y_m, 1e-12);
    }
    // The kicking paw is off the ground from the lift to the end of the lowering, and no
    // tick moves a paw by more than the strike's share of its path.
    int airborne = 0;
    KickPose prev = kick_pose(p, homes, left, 0);
    for (int k = 0; k < p.ticks(); ++k) {
      const KickPose kp = kick_pose(p, homes, left, k);
      airborne += kp.on_ground[kicker] ? 0 : 1;
      for (size_t i = 0; i < 4; ++i)
        EXPECT_LT((kp.paws[i] - prev.paws[i]).norm(), 0.011) << "tick " << k << " paw " << i;
      prev = kp;
    }
    EXPECT_EQ(airborne, p.lift_ticks + p.strike_ticks + p.hold_ticks + p.lower_ticks - 1);
  }
}

TEST(WalkEngineKick, FromStandingItKicksAtTheNextCycleForWholeCyclesOncePerRequest) {
  const RobotModel model;
  const GaitParams gp;
  WalkEngine e(model, gp);
  ASSERT_EQ(e.kick_problem(), "");
  const int cycle = gp.cycle_ticks;
  for (int k = 0; k < cycle + 5; ++k)
    EXPECT_FALSE(e.step(cmd(StepCommand::kStop)).kicking);  // 5 ticks into a cycle
  // Held from here: the kick starts at the next cycle boundary and lasts its ticks rounded
  // up to whole cycles.
  const int kick_cycles = (gp.kick.ticks() + cycle - 1) / cycle;
  int64_t first = -1, last = -1, n = 0;
  quadfuzz::test::AllocCounter::start();
  for (int k = 0; k < 6 * cycle; ++k) {
    const WalkOutput o = e.step(cmd(StepCommand::kKickLeft));
    if (!o.kicking) continue;
    if (first < 0) first = o.tick;
    last = o.tick;
    ++n;
  }
  EXPECT_EQ(quadfuzz::test::AllocCounter::stop(), 0u);
  EXPECT_EQ(n, kick_cycles * cycle);
  EXPECT_EQ(first % cycle, 0);
  EXPECT_EQ(first, cycle * 2);  // the boundary after the 5 ticks
  EXPECT_EQ(last - first + 1, kick_cycles * cycle);
  EXPECT_EQ(e.kicks(), 1u);  // held: once
  // Another command between, then a kick again: a second kick.
  e.step(cmd(StepCommand::kStop));
  for (int k = 0; k < 4 * cycle; ++k)
    e.step(cmd(StepCommand::kKickRight));
  EXPECT_EQ(e.kicks(), 2u);
  // After it the walk goes on: MF moves the paws again.
  for (int k = 0; k < 2 * cycle; ++k)
    e.step(cmd(StepCommand::kMoveForward));
  EXPECT_GT(e.step(cmd(StepCommand::kMoveForward)).velocity.vx_m_s, 0.0);
}

TEST(WalkEngineKick, WhileWalkingItStandsFirstAndAWalkCommandCancelsIt) {
  const RobotModel model;
  const GaitParams gp;
  const int cycle = gp.cycle_ticks;
  WalkEngine e(model, gp);
  for (int k = 0; k < 4 * cycle; ++k)
    e.step(cmd(StepCommand::kMoveForward));
  // One step of KICK, then STOP: the kick waits for a whole cycle standing, then runs.
  int first_kick = -1;
  for (int k = 0; k < 8 * cycle; ++k) {
    const WalkOutput o = e.step(cmd(k < cycle ? StepCommand::kKickLeft : StepCommand::kStop));
    if (o.kicking && first_kick < 0) {
      first_kick = k;
      EXPECT_EQ(o.velocity, BodyVelocity{});
    }
    if (first_kick < 0 && k >= cycle) {
      EXPECT_FALSE(o.kicking);
    }
  }
  ASSERT_GT(first_kick, cycle);  // not before the walk stood
  EXPECT_EQ(e.kicks(), 1u);
  // KICK, then MF before the robot stood: no kick.
  WalkEngine w(model, gp);
  for (int k = 0; k < 4 * cycle; ++k)
    w.step(cmd(StepCommand::kMoveForward));
  w.step(cmd(StepCommand::kKickRight));
  for (int k = 0; k < 8 * cycle; ++k)
    EXPECT_FALSE(w.step(cmd(StepCommand::kMoveForward)).kicking);
  EXPECT_EQ(w.kicks(), 0u);
}

TEST(WalkEngineKick, AGaitTheKickDoesNotFitAnswersAKickWithStop) {
  const RobotModel model;
  GaitParams gp;
  gp.kick.strike_x_m = 0.30;                          // beyond the leg's reach
  ASSERT_TRUE(WalkEngine::check(model, gp).empty());  // still a gait that walks
  WalkEngine e(model, gp);
  EXPECT_NE(e.kick_problem().find("gait.kick: the left kick's tick"), std::string::npos)
      << e.kick_problem();
  for (int k = 0; k < 6 * gp.cycle_ticks; ++k) {
    const WalkOutput o = e.step(cmd(StepCommand::kKickLeft));
    EXPECT_FALSE(o.kicking);
    EXPECT_EQ(o.velocity, BodyVelocity{});
  }
  EXPECT_EQ(e.kicks(), 0u);
  EXPECT_EQ(e.kicks_refused(), 1u);
}

}  // namespace
}  // namespace quadfuzz::gait
