#include "quadfuzz/learning/payoff.hpp"

#include <cmath>

namespace quadfuzz::learning {

double payoff(const PayoffParams& p, const TrialOutcome& o) noexcept {
  if (p.form == PayoffParams::Form::kSuccess)
    return (o.success ? p.bonus + p.w_early * (p.A - o.steps) : 0.0) -
           p.w_dist * o.dist_excess_mm / 100 - p.w_theta * o.theta_excess_deg / 10 -
           p.w_alpha * o.alpha_excess_deg / 10;
  return p.w1 * o.sum_ball_px + p.w2 * (p.A - o.steps) +
         p.w3 * (p.B - std::fabs(o.final_theta_deg)) + p.w4 * (p.C - std::fabs(o.final_alpha_deg)) +
         p.w5 * o.final_ball_px;
}

double step_reward(const PayoffParams& p, double ball_px) noexcept {
  return p.form == PayoffParams::Form::kSuccess ? 0.0 : p.w1 * ball_px - p.w2;
}

double final_reward(const PayoffParams& p, const TrialOutcome& o) noexcept {
  if (p.form == PayoffParams::Form::kSuccess) return payoff(p, o);
  return p.w2 * p.A + p.w3 * (p.B - std::fabs(o.final_theta_deg)) +
         p.w4 * (p.C - std::fabs(o.final_alpha_deg)) + p.w5 * o.final_ball_px;
}

}  // namespace quadfuzz::learning
