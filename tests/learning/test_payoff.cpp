// The payoff of eq. (5) on hand cases.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfuzz/learning/payoff.hpp"

namespace quadfuzz::learning {
namespace {

TEST(Payoff, HandCases) {
  PayoffParams p;
  p.w1 = 0.5;
  p.w2 = 2;
  p.w3 = 1;
  p.w4 = 0.25;
  p.w5 = 3;
  p.A = 100;
  p.B = 90;
  p.C = 180;
  TrialOutcome o;
  o.sum_ball_px = 400;      // 0.5 * 400 = 200
  o.steps = 40;             // 2 * (100 - 40) = 120
  o.final_theta_deg = -10;  // 1 * (90 - 10) = 80
  o.final_alpha_deg = 20;   // 0.25 * (180 - 20) = 40
  o.final_ball_px = 30;     // 3 * 30 = 90
  EXPECT_DOUBLE_EQ(payoff(p, o), 200 + 120 + 80 + 40 + 90);
  // Signs of the angles do not matter; more steps cost w2 each; over the budget goes negative.
  o.final_theta_deg = 10;
  o.final_alpha_deg = -20;
  EXPECT_DOUBLE_EQ(payoff(p, o), 530);
  o.steps = 41;
  EXPECT_DOUBLE_EQ(payoff(p, o), 528);
  TrialOutcome worst;
  worst.steps = 150;
  worst.final_theta_deg = 90;
  worst.final_alpha_deg = 180;
  EXPECT_DOUBLE_EQ(payoff(p, worst), 2 * (100 - 150));
}

// The success form: a bonus and the steps saved for a trial within the success test, the
// excesses over it for any other; eq. (5)'s terms play no part.
TEST(Payoff, TheSuccessFormScoresTheSuccessTest) {
  PayoffParams p;
  p.form = PayoffParams::Form::kSuccess;
  p.A = 100;
  p.bonus = 100;
  p.w_early = 0.5;
  p.w_dist = 10;
  p.w_theta = 5;
  p.w_alpha = 5;
  TrialOutcome ok;
  ok.success = true;
  ok.steps = 60;
  ok.sum_ball_px = 1e4;  // the paper's terms do not count
  ok.final_alpha_deg = 20;
  EXPECT_DOUBLE_EQ(payoff(p, ok), 100 + 0.5 * 40);
  TrialOutcome miss;
  miss.steps = 80;
  miss.dist_excess_mm = 250;   // 10 per 100 mm: 25
  miss.theta_excess_deg = 4;   // 5 per 10 deg: 2
  miss.alpha_excess_deg = 60;  // 5 per 10 deg: 30
  EXPECT_DOUBLE_EQ(payoff(p, miss), -(25 + 2 + 30));
  TrialOutcome near = miss;
  near.alpha_excess_deg = 10;
  EXPECT_GT(payoff(p, near), payoff(p, miss));  // closer to the test is better
  EXPECT_GT(payoff(p, ok), 0.0);
  EXPECT_LE(payoff(p, near), 0.0);
  // Step and final rewards add up to the payoff: nothing per step in this form.
  EXPECT_EQ(step_reward(p, 40), 0.0);
  EXPECT_DOUBLE_EQ(final_reward(p, miss), payoff(p, miss));
}

// The payoff's test is the task's, narrowed by the payoff's margins: a stop the
// task passes a few degrees inside its edge fails the learner's stricter test and is scored
// by how far it missed that; with no margin the task's test and excesses are unchanged.
TEST(Payoff, TheMarginsNarrowTheLearnersTestNotTheTasks) {
  scenario::TaskSpec task;
  task.success_dist_m = 0.45;
  task.success_theta_rad = 20 * M_PI / 180;
  task.success_alpha_rad = 25 * M_PI / 180;
  const double deg = M_PI / 180;
  TrialOutcome o;
  score_success_test(o, task, true, 0.3, 17 * deg, -22 * deg);
  EXPECT_TRUE(o.success);
  EXPECT_EQ(o.theta_excess_deg, 0);
  EXPECT_EQ(o.alpha_excess_deg, 0);
  score_success_test(o, task, false, 0.6, -23 * deg, 40 * deg);  // outside: by 150 mm, 3, 15
  EXPECT_FALSE(o.success);
  EXPECT_NEAR(o.dist_excess_mm, 150, 1e-9);
  EXPECT_NEAR(o.theta_excess_deg, 3, 1e-9);
  EXPECT_NEAR(o.alpha_excess_deg, 15, 1e-9);

  task.payoff.theta_margin_deg = 6;  // the learner's test: |theta| <= 14, |alpha| <= 20
  task.payoff.alpha_margin_deg = 5;
  score_success_test(o, task, true, 0.3, 17 * deg, -10 * deg);
  EXPECT_FALSE(o.success);  // the task's pass, 3 deg outside the learner's
  EXPECT_NEAR(o.theta_excess_deg, 3, 1e-9);
  EXPECT_EQ(o.alpha_excess_deg, 0);
  score_success_test(o, task, true, 0.3, -13 * deg, 22 * deg);
  EXPECT_FALSE(o.success);
  EXPECT_NEAR(o.alpha_excess_deg, 2, 1e-9);
  score_success_test(o, task, true, 0.3, -13 * deg, 19 * deg);
  EXPECT_TRUE(o.success);
  score_success_test(o, task, false, 0.6, 0, 0);  // the task's fail stays one (distance)
  EXPECT_FALSE(o.success);
  EXPECT_NEAR(o.dist_excess_mm, 150, 1e-9);
  score_success_test(o, task, false, 0.3, 0, 0);  // nor any other (a fall, say)
  EXPECT_FALSE(o.success);
  task.payoff.dist_margin_mm = 100;  // the learner's distance: 350 mm
  score_success_test(o, task, true, 0.4, 0, 0);
  EXPECT_FALSE(o.success);
  EXPECT_NEAR(o.dist_excess_mm, 50, 1e-9);
  task.payoff.theta_margin_deg = 90;  // a margin wider than the test: nothing but 0 passes
  score_success_test(o, task, true, 0.3, 0.5 * deg, 0);
  EXPECT_FALSE(o.success);
  EXPECT_NEAR(o.theta_excess_deg, 0.5, 1e-9);
}

TEST(Payoff, StepAndFinalRewardsAddUpToEquationFive) {
  PayoffParams p;
  p.w1 = 0.5;
  p.w2 = 2;
  p.w5 = 3;
  const double px[] = {10, 20, 35};
  TrialOutcome o;
  o.steps = 3;
  o.final_theta_deg = 12;
  o.final_alpha_deg = -40;
  o.final_ball_px = 35;
  double sum = 0;
  for (double s : px) {
    o.sum_ball_px += s;
    sum += step_reward(p, s);
  }
  EXPECT_DOUBLE_EQ(sum + final_reward(p, o), payoff(p, o));
}

TEST(Payoff, ParamsValidateNamesTheField) {
  EXPECT_TRUE(PayoffParams{}.validate().empty());
  PayoffParams p;
  p.w3 = -1;
  p.C = 0;
  const auto e = p.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("payoff.w3"), std::string::npos);
  EXPECT_NE(e[1].find("payoff.C: expected a finite number > 0"), std::string::npos);
  p = PayoffParams{};
  p.w1 = std::nan("");
  EXPECT_EQ(p.validate().size(), 1u);
}

}  // namespace
}  // namespace quadfuzz::learning
