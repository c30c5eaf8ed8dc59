#include "quadfuzz/fuzzy/q_rule_base.hpp"

namespace quadfuzz::fuzzy {

QRuleBase::QRuleBase(const FlcSpec& base, double initial_q)
    : base_(base),
      n_rules_(base.rule_count() > 0 ? base.rule_count() : 0),
      n_actions_(static_cast<int>(base.outputs.size())),
      q_(static_cast<size_t>(n_rules_) * static_cast<size_t>(n_actions_), initial_q) {}

int QRuleBase::greedy(int rule) const noexcept {
  int best = 0;
  for (int j = 1; j < n_actions_; ++j)
    if (q(rule, j) > q(rule, best)) best = j;
  return best;
}

double QRuleBase::max_q(int rule) const noexcept {
  return q(rule, greedy(rule));
}

FlcSpec QRuleBase::to_spec() const {
  FlcSpec s = base_;
  s.rules.assign(static_cast<size_t>(n_rules_), 0);
  for (int r = 0; r < n_rules_; ++r)
    s.rules[static_cast<size_t>(r)] = greedy(r);
  return s;
}

}  // namespace quadfuzz::fuzzy
