// The payoff of one trial, in one of two forms (scenario::PayoffSpec says which and why):
//   paper    eq. (5) of the paper:
//            r = w1 sum_steps s + w2 (A - l) + w3 (B - |theta_l|) + w4 (C - |alpha_l|) + w5 s_l
//            s: the ball's size in the image at each step (px; the FLC's second input, a
//            proxy of closeness), l: the steps used, theta_l, alpha_l (deg) and s_l: the
//            final state. A trial that keeps the ball large, ends early, and ends facing
//            ball and goal.
//   success  the task's success test: a bonus and the steps saved for a trial that passes
//            it, and for one that does not, how far outside it it ended.
// Bigger is better in both.
#pragma once

#include "quadfuzz/scenario/scenario.hpp"

namespace quadfuzz::learning {

/// The weights and constants, from the scenario's [payoff] section.
using PayoffParams = scenario::PayoffSpec;

/// What a trial leaves for the payoff.
struct TrialOutcome {
  double sum_ball_px = 0;  // sum over the steps of the ball's size in the image, px
  int steps = 0;           // l
  double final_theta_deg = 0, final_alpha_deg = 0, final_ball_px = 0;
  // The success test on the final state: passed, and by how much each part missed it.
  bool success = false;
  double dist_excess_mm = 0, theta_excess_deg = 0, alpha_excess_deg = 0;
};

double payoff(const PayoffParams& p, const TrialOutcome& o) noexcept;

/// Fills the outcome's success and excesses from a trial's final state (distance body centre
/// -> ball, theta, alpha; rad) and whether it passed the task's own test: the payoff's test is
/// the task's narrowed by the payoff's margins (dist_margin_mm, theta_margin_deg,
/// alpha_margin_deg), so with margins a trial may pass the task and not the payoff's test,
/// never the other way round.
void score_success_test(TrialOutcome& o, const scenario::TaskSpec& task, bool passed, double dist_m,
                        double theta_rad, double alpha_rad) noexcept;

/// The payoff split into what each step earns and what the end adds, for learners that
/// credit steps (fuzzy Q-learning): payoff = sum over the steps of step_reward(s) +
/// final_reward(outcome).
double step_reward(const PayoffParams& p, double ball_px) noexcept;
double final_reward(const PayoffParams& p, const TrialOutcome& o) noexcept;

}  // namespace quadfuzz::learning
