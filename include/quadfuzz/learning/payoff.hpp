// The payoff of one trial, eq. (5) of the paper (DESIGN.md §1):
//   r = w1 * sum_steps s + w2 * (A - l) + w3 * (B - |theta_l|) + w4 * (C - |alpha_l|) + w5 * s_l
// s: the ball's size in the image at each step (px; the FLC's second input, a proxy of
// closeness), l: the steps used, theta_l, alpha_l (deg) and s_l: the final state. Bigger is
// better: a trial that keeps the ball large, ends early, and ends facing ball and goal.
#pragma once

#include "quadfuzz/sim/scenario.hpp"

namespace quadfuzz::learning {

/// The weights and constants, from the scenario's [payoff] section.
using PayoffParams = sim::PayoffSpec;

/// What a trial leaves for the payoff.
struct TrialOutcome {
  double sum_ball_px = 0;  // sum over the steps of the ball's size in the image, px
  int steps = 0;           // l
  double final_theta_deg = 0, final_alpha_deg = 0, final_ball_px = 0;
};

double payoff(const PayoffParams& p, const TrialOutcome& o) noexcept;

}  // namespace quadfuzz::learning
