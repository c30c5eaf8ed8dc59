#include "quadfuzz/learning/payoff.hpp"

#include <cmath>

namespace quadfuzz::learning {

std::vector<std::string> PayoffParams::validate() const {
  std::vector<std::string> errors;
  const struct {
    const char* name;
    double value;
    bool positive;  // else non-negative
  } fields[] = {{"w1", w1, false}, {"w2", w2, false}, {"w3", w3, false}, {"w4", w4, false},
                {"w5", w5, false}, {"A", A, true},    {"B", B, true},    {"C", C, true}};
  for (const auto& f : fields) {
    if (!std::isfinite(f.value) || f.value < 0 || (f.positive && f.value == 0))
      errors.push_back(std::string("payoff.") + f.name + ": expected a finite number " +
                       (f.positive ? "> 0" : ">= 0") + ", got " + std::to_string(f.value));
  }
  return errors;
}

double payoff(const PayoffParams& p, const TrialOutcome& o) noexcept {
  return p.w1 * o.sum_ball_px + p.w2 * (p.A - o.steps) +
         p.w3 * (p.B - std::fabs(o.final_theta_deg)) + p.w4 * (p.C - std::fabs(o.final_alpha_deg)) +
         p.w5 * o.final_ball_px;
}

}  // namespace quadfuzz::learning
