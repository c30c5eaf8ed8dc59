#include "quadfuzz/learning/payoff.hpp"

#include <cmath>

namespace quadfuzz::learning {

double payoff(const PayoffParams& p, const TrialOutcome& o) noexcept {
  return p.w1 * o.sum_ball_px + p.w2 * (p.A - o.steps) +
         p.w3 * (p.B - std::fabs(o.final_theta_deg)) + p.w4 * (p.C - std::fabs(o.final_alpha_deg)) +
         p.w5 * o.final_ball_px;
}

}  // namespace quadfuzz::learning
