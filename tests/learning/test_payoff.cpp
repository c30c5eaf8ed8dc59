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
