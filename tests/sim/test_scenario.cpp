// Scenario files: the shipped one loads; bad ones name the file, the line and the key.
#include <gtest/gtest.h>

#include "quadfuzz/sim/scenario.hpp"

namespace quadfuzz::sim {
namespace {

ScenarioLoad parse(const std::string& text) {
  return parse_scenario(text, "s.toml", "/base", "/default.urdf");
}

TEST(Scenario, ShippedWalkScenarioLoads) {
  const auto r = load_scenario(std::string(QF_SOURCE_DIR) + "/config/walk.toml", "unused");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const Scenario& s = *r.scenario;
  EXPECT_EQ(s.name, "walk");
  EXPECT_EQ(s.model_path, std::string(QF_SOURCE_DIR) + "/models/quadfuzz_ers7.urdf");
  EXPECT_DOUBLE_EQ(s.robot.x_m, -1.8);
  EXPECT_DOUBLE_EQ(s.ball.y(), -0.3);
  EXPECT_EQ(s.world.field.preset, "legged2005");
  EXPECT_EQ(s.world.physics.solver, sim::PhysicsSpec::Solver::kDantzig);
  EXPECT_DOUBLE_EQ(s.world.physics.step_s, 0.008);
  EXPECT_DOUBLE_EQ(s.seconds, 10.0);
}

TEST(Scenario, DefaultsWhereTheFileIsSilent) {
  const auto r = parse("seconds = 2\n");
  ASSERT_TRUE(r.scenario);
  EXPECT_EQ(r.scenario->model_path, "/default.urdf");
  EXPECT_EQ(r.scenario->world.field.preset, "legged2005");
  EXPECT_DOUBLE_EQ(r.scenario->camera.focal_px, 192.0);
}

TEST(Scenario, ErrorsNameTheLineAndTheKey) {
  auto first = [](const ScenarioLoad& r) { return r.errors.empty() ? std::string() : r.errors[0]; };
  EXPECT_EQ(first(parse("seconds = 2\n[camera]\nball_dropout = 1.5\n")),
            "s.toml:3: camera.ball_dropout: expected a number in [0, 1] (probability)");
  EXPECT_EQ(first(parse("[physics]\nstep_s = \"fast\"\n")),
            "s.toml:2: physics.step_s: expected a number in [1e-05, 0.02] s");
  EXPECT_EQ(first(parse("[robot]\nx_mm = 1\nheadin_deg = 3\n")),
            "s.toml:3: robot.headin_deg: unknown key (expected one of x_mm, y_mm, heading_deg)");
  EXPECT_EQ(first(parse("[field]\npreset = \"legged1999\"\n")),
            "s.toml:2: field.preset: expected \"legged2004\" or \"legged2005\"");
  EXPECT_EQ(first(parse("[physics]\nsolver = \"pgs\"\n")),
            "s.toml:2: physics.solver: expected \"quickstep\" or \"dantzig\"");
  EXPECT_EQ(first(parse("[physics]\nquickstep_iterations = 2.5\n")),
            "s.toml:2: physics.quickstep_iterations: expected an integer in [1, 1000]");
  EXPECT_EQ(first(parse("[payoff]\nw1 = 0.5\nw4 = -1\n")),
            "s.toml:3: payoff.w4: expected a number in [0, 1e+06]");
  EXPECT_EQ(first(parse("[payoff]\nC = 180\n")),
            "s.toml:2: payoff.C: unknown key (expected one of form, w1, w2, w3, w4, w5, A_steps, "
            "B_deg, C_deg, bonus, w_early, w_dist, w_theta, w_alpha)");
  EXPECT_EQ(first(parse("[payoff]\nform = \"eq5\"\n")),
            "s.toml:2: payoff.form: expected \"paper\" or \"success\"");
  EXPECT_EQ(first(parse("[payoff]\nform = \"success\"\nw_alpha = -2\n")),
            "s.toml:3: payoff.w_alpha: expected a number in [0, 1e+06]");
  EXPECT_EQ(first(parse("[task]\nunknown_goal_alpha_deg = 270\n")),
            "s.toml:2: task.unknown_goal_alpha_deg: expected a number in [-180, 180] deg");
  const auto syntax = parse("seconds = 2\n[ball\nx_mm = 1\n");
  ASSERT_FALSE(syntax.scenario);
  EXPECT_EQ(first(syntax).rfind("s.toml:2: ", 0), 0u) << first(syntax);
  EXPECT_EQ(first(load_scenario("/nonexistent.toml", "")),
            "/nonexistent.toml: cannot open for reading");
}

TEST(Scenario, ThePayoffsWeightsAreRead) {
  const auto r = parse("[payoff]\nw1 = 0.02\nw5 = 3\nA_steps = 120\nC_deg = 170\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const PayoffSpec& p = r.scenario->task.payoff;
  EXPECT_EQ(p.w1, 0.02);
  EXPECT_EQ(p.w2, PayoffSpec{}.w2);  // not given: the default
  EXPECT_EQ(p.w5, 3);
  EXPECT_EQ(p.A, 120);
  EXPECT_EQ(p.C, 170);
  EXPECT_EQ(p.form, PayoffSpec::Form::kPaper);  // not given: eq. (5)
  EXPECT_TRUE(p.validate().empty());
}

TEST(Scenario, TheSuccessPayoffAndTheUnknownGoalsAlphaAreRead) {
  const auto r = parse(
      "[task]\nunknown_goal_alpha_deg = 180\n[payoff]\nform = \"success\"\nbonus = 50\n"
      "w_early = 1\nw_dist = 2\nw_theta = 3\nw_alpha = 4\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const PayoffSpec& p = r.scenario->task.payoff;
  EXPECT_EQ(p.form, PayoffSpec::Form::kSuccess);
  EXPECT_STREQ(to_string(p.form), "success");
  EXPECT_EQ(p.bonus, 50);
  EXPECT_EQ(p.w_early, 1);
  EXPECT_EQ(p.w_dist, 2);
  EXPECT_EQ(p.w_theta, 3);
  EXPECT_EQ(p.w_alpha, 4);
  EXPECT_DOUBLE_EQ(r.scenario->task.unknown_goal_alpha_rad, M_PI);
  EXPECT_EQ(PayoffSpec{}.fields().size(), 14u);  // every number a checkpoint compares
}

}  // namespace
}  // namespace quadfuzz::sim
