// Structure learning (docs/architecture.md §1, eq. 6): the rule table's consequents, by two
// methods.
//   GridBackup  the paper's backup updating: the grid cells (one per rule: a set of each
//               input) in order from the one nearest the ball (s Large, theta and alpha
//               Zero) outward; in each, trials start from states the cell dominates, every
//               command is tried as its consequent, and the best mean payoff is kept (if
//               it beats the rule's consequent by more than the noise) -- later (farther)
//               cells exploit the rules already learned. q(i, j) is the mean payoff of
//               command j in cell i.
//   FuzzyQ      canonical fuzzy Q-learning (Glorennec & Jouffe 1997; Jouffe 1998): at each
//               decision every fired rule picks a consequent (epsilon-greedy on its q), the
//               action is the centre of area of the picks, Q = sum phi_i q(i, a_i),
//               V = sum phi_i max_j q(i, j), delta = r + gamma V' - Q, and every q moves by
//               eta delta e(i, j) with replacing eligibility traces decayed by gamma lambda.
//               Rewards follow the payoff (eq. 5): w1 s - w2 per ApproachBall decision
//               after the first, the final terms (and w2 A) at the trial's end. The learner
//               sees only ApproachBall's decisions, so steps spent looking for the ball
//               (and the first decision) count in the payoff but not in its rewards.
// Both run trials in any Env; both are deterministic for a seed whatever the thread count,
// and both save their state (for checkpoints) and continue from it.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/q_rule_base.hpp"
#include "quadfuzz/fuzzy/spec.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/payoff.hpp"

namespace quadfuzz::learning {

/// Starts, each with its noise seed.
struct TrialSet {
  std::vector<Start> starts;
  std::vector<uint64_t> seeds;  // as many as starts
};
/// `n` random starts (random_starts(field, n, seed)) with seeds seed * 1000003 + i.
TrialSet random_trials(const sim::FieldSpec& field, int n, uint64_t seed);
/// The scenario's task's: shots (random_shots) for the block task, else random_trials(field).
TrialSet random_trials(const scenario::Scenario& scenario, int n, uint64_t seed);

struct Evaluation {
  double mean_payoff = 0;
  double success_rate = 0, arrived_rate = 0;
  double mean_steps = 0, mean_dist_m = 0, mean_abs_theta_deg = 0, mean_abs_alpha_deg = 0;
  int falls = 0;
};
/// Every trial of the set with this FLC; in parallel (threads, 0: every core) if the
/// environment allows it.
Evaluation evaluate(const Env& env, const fuzzy::FlcSpec& flc, const TrialSet& trials,
                    const PayoffParams& payoff, int threads);
/// The payoff of every FLC on every trial of the set, FLC-major (flc * trials + trial); in
/// parallel (threads, 0: every core) if the environment allows it.
std::vector<double> payoffs(const Env& env, const std::vector<behaviors::ApproachBall>& flcs,
                            const TrialSet& trials, const PayoffParams& payoff, int threads);
/// Each FLC's mean of payoffs()'s FLC-major vector over its `trials_per_flc` trials (summed
/// in trial order, as evaluate() sums them). Throws std::invalid_argument for
/// trials_per_flc == 0 or a vector that is not a whole number of FLCs.
std::vector<double> mean_payoffs(const std::vector<double>& pay, size_t trials_per_flc);
/// Builds the approach behaviour or throws std::invalid_argument with the FLC's errors.
behaviors::ApproachBall approach_of(const fuzzy::FlcSpec& flc);

struct GridBackupParams {
  int starts_per_cell = 32;  // trials per command in a cell
  int sweeps = 2;            // passes over the grid (a later pass sees every rule learned)
  // A command replaces a rule's consequent only if its mean payoff is higher by more than
  // this many standard errors of the paired differences (0, or a single trial per command,
  // which gives no error estimate: the best mean always wins).
  double min_advantage_se = 1.0;
  // Where a cell's trials start: false, in states the cell dominates (the paper's); true,
  // anywhere on the field (the same starts for every cell of a sweep), so that a command
  // is judged by what it does to the whole task -- measured better (docs/learning.md).
  bool field_starts = true;
  uint64_t seed = 1;
  int threads = 0;
  std::vector<std::string> validate() const;
};

class GridBackup {
 public:
  struct State {
    int next = 0;                  // cells learned so far (over all sweeps)
    std::vector<int> consequents;  // per rule: an index into the singletons
    std::vector<double> q;         // rule-major, num_rules x num_outputs
  };
  /// `base`: the FLC whose sets define the grid and whose rules are the starting table.
  GridBackup(const Env& env, const fuzzy::FlcSpec& base, const PayoffParams& payoff,
             const GridBackupParams& params);
  int total() const { return static_cast<int>(order_.size()) * p_.sweeps; }
  int learned() const { return next_; }
  bool done() const { return next_ >= total(); }
  /// The cells in the order they are learned (rule indices).
  const std::vector<int>& order() const { return order_; }
  /// Learns the next cell; returns the mean payoff of the command kept and the mean over
  /// all its commands.
  std::pair<double, double> step();
  /// The current table as an FLC.
  fuzzy::FlcSpec spec() const;
  const fuzzy::QRuleBase& q() const { return q_; }
  State state() const;
  /// Throws std::invalid_argument for a state of another shape.
  void restore(const State& s);
  /// The starts whose inputs the cell `rule` dominates (each input within its set's
  /// half-membership band), drawn for sweep `sweep`: public for tests.
  TrialSet cell_trials(int rule, int sweep) const;

 private:
  const Env& env_;
  fuzzy::FlcSpec base_;
  PayoffParams payoff_;
  GridBackupParams p_;
  std::vector<int> order_;
  std::vector<int> consequent_;
  fuzzy::QRuleBase q_;
  int next_ = 0;
};

struct FuzzyQParams {
  int episodes = 3000;
  double gamma = 0.99, lambda = 0.7;           // near 1: the payoff counts every step alike
  double learning_rate = 0.02;                 // eta, per unit of payoff
  double epsilon = 0.3, epsilon_final = 0.02;  // exploration, decayed linearly over the run
  double initial_q = 0;
  int batch = 100;  // episodes per reported "generation" (and per checkpoint)
  uint64_t seed = 1;
  std::vector<std::string> validate() const;
};

class FuzzyQ final : public behaviors::ApproachBall::Chooser {
 public:
  struct State {
    int episodes = 0;
    std::vector<double> q;
    std::string rng;
  };
  FuzzyQ(const Env& env, const fuzzy::FlcSpec& base, const PayoffParams& payoff,
         const FuzzyQParams& params);
  int total_batches() const { return (p_.episodes + p_.batch - 1) / p_.batch; }
  int batches_done() const { return (episodes_ + p_.batch - 1) / p_.batch; }
  bool done() const { return episodes_ >= p_.episodes; }
  /// Runs the next batch of episodes (sequential: the learner is one state); returns the
  /// batch's mean payoff.
  double step();
  /// The greedy table as an FLC.
  fuzzy::FlcSpec spec() const { return q_.to_spec(); }
  const fuzzy::QRuleBase& q() const { return q_; }
  State state() const;
  void restore(const State& s);

  int choose(const behaviors::FlcInputs& in, const behaviors::ApproachBall::Flc::Result& firing,
             const behaviors::ApproachBall::Flc& flc) noexcept override;

 private:
  double episode(const Start& start, uint64_t seed);
  void update(double delta) noexcept;
  const Env& env_;
  PayoffParams payoff_;
  FuzzyQParams p_;
  fuzzy::QRuleBase q_;
  std::mt19937_64 rng_;
  int episodes_ = 0;
  // Within an episode.
  std::vector<double> trace_;
  bool have_previous_ = false;
  double previous_q_ = 0;
  double epsilon_ = 0;
};

}  // namespace quadfuzz::learning
