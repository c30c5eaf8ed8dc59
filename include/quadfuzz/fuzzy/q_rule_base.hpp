// A rule base with q-values, for the structure learners (eq. 6 of the paper; fuzzy
// Q-learning after Glorennec & Jouffe): q(i, j) for every rule i of the complete table and
// every candidate consequent j (an index into the spec's singletons). The greedy
// consequent of a rule is its argmax_j q(i, j) (ties: the lower j); to_spec() turns the
// greedy table into a plain FLC.
#pragma once

#include <vector>

#include "quadfuzz/fuzzy/spec.hpp"

namespace quadfuzz::fuzzy {

class QRuleBase {
 public:
  /// All q-values start at initial_q; the candidates are all of base's singletons.
  explicit QRuleBase(const FlcSpec& base, double initial_q = 0.0);

  int num_rules() const noexcept { return n_rules_; }
  int num_actions() const noexcept { return n_actions_; }
  double q(int rule, int action) const noexcept { return q_[index(rule, action)]; }
  double& q(int rule, int action) noexcept { return q_[index(rule, action)]; }
  /// argmax_j q(rule, j), the lower index on ties.
  int greedy(int rule) const noexcept;
  /// max_j q(rule, j).
  double max_q(int rule) const noexcept;
  /// The base spec with every rule's consequent replaced by its greedy action.
  FlcSpec to_spec() const;
  const FlcSpec& base() const noexcept { return base_; }

 private:
  size_t index(int rule, int action) const noexcept {
    return static_cast<size_t>(rule) * static_cast<size_t>(n_actions_) +
           static_cast<size_t>(action);
  }
  FlcSpec base_;
  int n_rules_;
  int n_actions_;
  std::vector<double> q_;
};

}  // namespace quadfuzz::fuzzy
