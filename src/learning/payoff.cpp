#include "quadfuzz/learning/payoff.hpp"

#include <algorithm>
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

void score_success_test(TrialOutcome& o, const scenario::TaskSpec& task, bool passed, double dist_m,
                        double theta_rad, double alpha_rad) noexcept {
  constexpr double kDeg = 180 / M_PI;
  // In radians, so that with no margin the excesses are the task's to the last bit.
  const double theta_limit =
      std::max(0.0, task.success_theta_rad - task.payoff.theta_margin_deg / kDeg);
  const double alpha_limit =
      std::max(0.0, task.success_alpha_rad - task.payoff.alpha_margin_deg / kDeg);
  const double dist_limit = std::max(0.0, task.success_dist_m - task.payoff.dist_margin_mm / 1e3);
  o.dist_excess_mm = std::max(0.0, dist_m - dist_limit) * 1e3;
  o.theta_excess_deg = std::max(0.0, std::fabs(theta_rad) - theta_limit) * kDeg;
  o.alpha_excess_deg = std::max(0.0, std::fabs(alpha_rad) - alpha_limit) * kDeg;
  o.success = passed && o.dist_excess_mm == 0 && o.theta_excess_deg == 0 && o.alpha_excess_deg == 0;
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
