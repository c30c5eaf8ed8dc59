#include "quadfuzz/learning/structure.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "errors.hpp"
#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/learning/ga.hpp"

namespace quadfuzz::learning {
namespace {

constexpr double kDeg = 180 / M_PI;

// SplitMix64: independent seeds from (seed, a, b, c).
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
uint64_t seed_of(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  return mix(mix(mix(mix(seed) ^ a) ^ b) ^ c);
}

// Where the approach FLC's inputs are plausible starts: theta within the head's reach of
// a seen ball, s between a ball across the field and one under the chin, alpha anywhere
// but exactly behind.
constexpr double kPlausibleLo[3] = {-80, 8, -170}, kPlausibleHi[3] = {80, 60, 170};

// The starts, each with its noise seed seed * 1000003 + i.
TrialSet with_seeds(std::vector<Start> starts, uint64_t seed) {
  TrialSet t;
  t.starts = std::move(starts);
  for (size_t i = 0; i < t.starts.size(); ++i)
    t.seeds.push_back(seed * 1000003u + static_cast<uint64_t>(i));
  return t;
}

}  // namespace

TrialSet random_trials(const sim::FieldSpec& field, int n, uint64_t seed) {
  return with_seeds(random_starts(field, n, seed), seed);
}

TrialSet random_trials(const scenario::Scenario& sc, int n, uint64_t seed) {
  if (sc.task.kind != scenario::TaskSpec::Kind::kBlock)
    return random_trials(sc.world.field, n, seed);
  return with_seeds(
      random_shots(sc.world.field, sc.world.ball, sc.world.physics.gravity_m_s2, n, seed), seed);
}

behaviors::ApproachBall approach_of(const fuzzy::FlcSpec& flc) {
  std::vector<std::string> errors;
  auto a = behaviors::ApproachBall::build(flc, &errors);
  if (!a) {
    if (errors.empty()) errors.push_back("approach-ball FLC: cannot be built");
    throw_if_any(errors);
  }
  return *a;
}

std::vector<double> payoffs(const Env& env, const std::vector<behaviors::ApproachBall>& flcs,
                            const TrialSet& trials, const PayoffParams& payoff_params,
                            int threads) {
  const size_t k = trials.starts.size();
  const std::vector<TrialResult> r = env.run_batch(
      flcs.size() * k,
      [&](size_t j) { return env.run(flcs[j / k], trials.starts[j % k], trials.seeds[j % k]); },
      threads);
  std::vector<double> pay(r.size());
  for (size_t j = 0; j < r.size(); ++j)
    pay[j] = payoff(payoff_params, r[j].outcome);
  return pay;
}

std::vector<double> mean_payoffs(const std::vector<double>& pay, size_t k) {
  if (k == 0 || pay.size() % k != 0)
    throw std::invalid_argument("mean_payoffs: " + std::to_string(pay.size()) +
                                " payoffs are not a whole number of FLCs of " + std::to_string(k) +
                                " trials");
  std::vector<double> mean(pay.size() / k, 0.0);
  for (size_t f = 0; f < mean.size(); ++f) {
    for (size_t i = 0; i < k; ++i)
      mean[f] += pay[f * k + i];
    mean[f] /= static_cast<double>(k);
  }
  return mean;
}

Evaluation evaluate(const Env& env, const fuzzy::FlcSpec& flc, const TrialSet& trials,
                    const PayoffParams& payoff_params, int threads) {
  if (trials.seeds.size() != trials.starts.size())
    throw std::invalid_argument("evaluate: a seed per start expected");
  const behaviors::ApproachBall approach = approach_of(flc);
  const std::vector<TrialResult> r = env.run_batch(
      trials.starts.size(),
      [&](size_t i) { return env.run(approach, trials.starts[i], trials.seeds[i]); }, threads);
  Evaluation e;
  for (const TrialResult& t : r) {
    e.mean_payoff += payoff(payoff_params, t.outcome);
    e.success_rate += t.success;
    e.arrived_rate += t.arrived;
    e.mean_steps += t.steps;
    e.mean_dist_m += t.final_dist_m;
    e.mean_abs_theta_deg += std::fabs(t.final_theta_rad) * kDeg;
    e.mean_abs_alpha_deg += std::fabs(t.final_alpha_rad) * kDeg;
    e.falls += t.fell;
  }
  const double n = std::max<double>(1, static_cast<double>(r.size()));
  for (double* v : {&e.mean_payoff, &e.success_rate, &e.arrived_rate, &e.mean_steps, &e.mean_dist_m,
                    &e.mean_abs_theta_deg, &e.mean_abs_alpha_deg})
    *v /= n;
  return e;
}

// ---------------------------------------------------------------------------------------
// Grid-based backup updating.

std::vector<std::string> GridBackupParams::validate() const {
  std::vector<std::string> e;
  if (starts_per_cell < 1) e.push_back("grid.starts_per_cell: expected at least 1");
  if (sweeps < 1) e.push_back("grid.sweeps: expected at least 1");
  if (!(min_advantage_se >= 0 && std::isfinite(min_advantage_se)))
    e.push_back("grid.min_advantage_se: expected a finite number >= 0");
  if (threads < 0) e.push_back("grid.threads: expected 0 (every core) or more");
  return e;
}

GridBackup::GridBackup(const Env& env, const fuzzy::FlcSpec& base, const PayoffParams& payoff,
                       const GridBackupParams& params)
    : env_(env), base_(base), payoff_(payoff), p_(params), consequent_(base.rules), q_(base) {
  throw_if_any(p_.validate());
  throw_if_any(payoff_.validate());
  approach_of(base);  // the shape the behaviour needs (three inputs, command names)
  // Nearest the ball first: the sets of s in descending order of their centre, then theta
  // and alpha by how far their centre is from straight ahead.
  auto centre = [&](int input, int set) {
    const fuzzy::Trapezoid& t =
        base_.inputs[static_cast<size_t>(input)].sets[static_cast<size_t>(set)].shape;
    return (t.b + t.c) / 2;
  };
  order_.resize(static_cast<size_t>(base_.rule_count()));
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](int x, int y) {
    const std::vector<int> a = base_.rule_cell(x), b = base_.rule_cell(y);
    const double sa = centre(1, a[1]), sb = centre(1, b[1]);
    if (sa != sb) return sa > sb;
    const double ta = std::fabs(centre(0, a[0])), tb = std::fabs(centre(0, b[0]));
    if (ta != tb) return ta < tb;
    return std::fabs(centre(2, a[2])) < std::fabs(centre(2, b[2]));
  });
}

TrialSet GridBackup::cell_trials(int rule, int sweep) const {
  const std::vector<int> cell = base_.rule_cell(rule);
  const scenario::Scenario& sc = env_.scenario();
  const sim::FieldSpec& field = sc.world.field;
  std::mt19937_64 rng(
      seed_of(p_.seed, 1, static_cast<uint64_t>(rule), static_cast<uint64_t>(sweep)));
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * uniform01(rng); };
  // Each input within the band where its set's membership is at least 1/2, and plausible.
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    const fuzzy::Trapezoid& t = base_.inputs[static_cast<size_t>(i)]
                                    .sets[static_cast<size_t>(cell[static_cast<size_t>(i)])]
                                    .shape;
    lo[i] = std::clamp((t.a + t.b) / 2, kPlausibleLo[i], kPlausibleHi[i]);
    hi[i] = std::clamp((t.c + t.d) / 2, kPlausibleLo[i], kPlausibleHi[i]);
  }
  const Eigen::Vector2d goal(field.length_m / 2, 0);
  const double hl = field.length_m / 2, hw = field.width_m / 2;
  TrialSet out;
  for (int k = 0; k < p_.starts_per_cell; ++k) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 10000)
        throw std::runtime_error("grid backup: no start on the field for rule " +
                                 std::to_string(rule));
      const double theta = uniform(lo[0], hi[0]) / kDeg, px = uniform(lo[1], hi[1]),
                   alpha = uniform(lo[2], hi[2]) / kDeg;
      const Eigen::Vector2d ball(uniform(-hl + 0.5, hl - 0.6), uniform(-hw + 0.5, hw - 0.5));
      const double d = sc.camera.focal_px * 2 * sc.world.ball.radius_m / px;
      // The robot on the circle of radius d around the ball, where the goal is alpha off the
      // ball's direction: phi = direction(goal - robot) - alpha, by fixed-point iteration.
      double phi = std::atan2(goal.y() - ball.y(), goal.x() - ball.x()) - alpha;
      Eigen::Vector2d robot;
      for (int it = 0; it < 20; ++it) {
        robot = ball - d * Eigen::Vector2d(std::cos(phi), std::sin(phi));
        phi = std::atan2(goal.y() - robot.y(), goal.x() - robot.x()) - alpha;
      }
      robot = ball - d * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      if (std::fabs(robot.x()) > hl - 0.2 || std::fabs(robot.y()) > hw - 0.2) continue;
      // Near the goal the iteration need not converge: keep only a start that has its alpha.
      const double got = std::atan2(goal.y() - robot.y(), goal.x() - robot.x()) - phi;
      if (std::fabs(behaviors::wrap_angle(got - alpha)) > 0.5 / kDeg) continue;
      Start s;
      s.x_m = robot.x();
      s.y_m = robot.y();
      s.heading_rad = behaviors::wrap_angle(phi - theta);
      s.ball_x_m = ball.x();
      s.ball_y_m = ball.y();
      out.starts.push_back(s);
      out.seeds.push_back(seed_of(p_.seed, 2,
                                  static_cast<uint64_t>(rule) * 1000 + static_cast<uint64_t>(k),
                                  static_cast<uint64_t>(sweep)));
      break;
    }
  }
  return out;
}

std::pair<double, double> GridBackup::step() {
  if (done()) throw std::logic_error("grid backup: every cell is learned");
  const int n = static_cast<int>(order_.size());
  const int rule = order_[static_cast<size_t>(next_ % n)];
  const TrialSet trials =
      p_.field_starts
          ? random_trials(env_.scenario().world.field, p_.starts_per_cell,
                          seed_of(p_.seed, 4, static_cast<uint64_t>(next_ / n)) % 1000000007u)
          : cell_trials(rule, next_ / n);
  const int actions = static_cast<int>(base_.outputs.size());
  const size_t k = trials.starts.size();
  std::vector<behaviors::ApproachBall> candidates;
  for (int m = 0; m < actions; ++m) {
    fuzzy::FlcSpec s = spec();
    s.rules[static_cast<size_t>(rule)] = m;
    candidates.push_back(approach_of(s));
  }
  const std::vector<double> pay = payoffs(env_, candidates, trials, payoff_, p_.threads);
  const std::vector<double> mean = mean_payoffs(pay, k);
  double sum = 0;
  for (int m = 0; m < actions; ++m) {
    q_.q(rule, m) = mean[static_cast<size_t>(m)];
    sum += mean[static_cast<size_t>(m)];
  }
  // The best command replaces the rule's consequent only if it beats it by more than
  // min_advantage_se standard errors of the paired differences (the same starts and seeds
  // for every command): a noisy win must not undo a good rule.
  const int incumbent = consequent_[static_cast<size_t>(rule)];
  int best_m = incumbent;
  double best = mean[static_cast<size_t>(incumbent)];
  for (int m = 0; m < actions; ++m)
    if (mean[static_cast<size_t>(m)] > best) {
      best = mean[static_cast<size_t>(m)];
      best_m = m;
    }
  if (best_m != incumbent && k > 1) {
    double ss = 0;
    const double d_mean = best - mean[static_cast<size_t>(incumbent)];
    for (size_t i = 0; i < k; ++i) {
      const double d = pay[static_cast<size_t>(best_m) * k + i] -
                       pay[static_cast<size_t>(incumbent) * k + i] - d_mean;
      ss += d * d;
    }
    const double se = std::sqrt(ss / static_cast<double>(k - 1) / static_cast<double>(k));
    if (d_mean <= p_.min_advantage_se * se) best_m = incumbent;
  }
  consequent_[static_cast<size_t>(rule)] = best_m;
  ++next_;
  return {mean[static_cast<size_t>(best_m)], sum / actions};
}

fuzzy::FlcSpec GridBackup::spec() const {
  fuzzy::FlcSpec s = base_;
  s.rules = consequent_;
  return s;
}

GridBackup::State GridBackup::state() const {
  State s{next_, consequent_, {}};
  for (int r = 0; r < q_.num_rules(); ++r)
    for (int a = 0; a < q_.num_actions(); ++a)
      s.q.push_back(q_.q(r, a));
  return s;
}

void GridBackup::restore(const State& s) {
  const size_t rules = static_cast<size_t>(q_.num_rules()),
               actions = static_cast<size_t>(q_.num_actions());
  if (s.next < 0 || s.next > total())
    throw std::invalid_argument("grid backup state: next: expected 0.." + std::to_string(total()));
  if (s.consequents.size() != rules || s.q.size() != rules * actions)
    throw std::invalid_argument("grid backup state: expected " + std::to_string(rules) +
                                " consequents and " + std::to_string(rules * actions) +
                                " q-values");
  for (int c : s.consequents)
    if (c < 0 || c >= static_cast<int>(actions))
      throw std::invalid_argument("grid backup state: a consequent outside 0.." +
                                  std::to_string(actions - 1));
  next_ = s.next;
  consequent_ = s.consequents;
  for (size_t r = 0; r < rules; ++r)
    for (size_t a = 0; a < actions; ++a)
      q_.q(static_cast<int>(r), static_cast<int>(a)) = s.q[r * actions + a];
}

// ---------------------------------------------------------------------------------------
// Fuzzy Q-learning.

std::vector<std::string> FuzzyQParams::validate() const {
  std::vector<std::string> e;
  if (episodes < 1) e.push_back("fql.episodes: expected at least 1");
  if (batch < 1) e.push_back("fql.batch: expected at least 1");
  if (!(gamma >= 0 && gamma <= 1)) e.push_back("fql.gamma: expected [0, 1]");
  if (!(lambda >= 0 && lambda <= 1)) e.push_back("fql.lambda: expected [0, 1]");
  if (!(learning_rate > 0 && learning_rate <= 1)) e.push_back("fql.learning_rate: expected (0, 1]");
  if (!(epsilon >= 0 && epsilon <= 1) || !(epsilon_final >= 0 && epsilon_final <= 1))
    e.push_back("fql.epsilon: expected probabilities in [0, 1]");
  if (!std::isfinite(initial_q)) e.push_back("fql.initial_q: expected a finite number");
  return e;
}

FuzzyQ::FuzzyQ(const Env& env, const fuzzy::FlcSpec& base, const PayoffParams& payoff,
               const FuzzyQParams& params)
    : env_(env), payoff_(payoff), p_(params), q_(base, params.initial_q), rng_(params.seed) {
  throw_if_any(p_.validate());
  throw_if_any(payoff_.validate());
  approach_of(base);
  trace_.assign(static_cast<size_t>(q_.num_rules() * q_.num_actions()), 0.0);
}

void FuzzyQ::update(double delta) noexcept {
  if (!std::isfinite(delta)) return;
  const double step = p_.learning_rate * delta;
  for (int r = 0; r < q_.num_rules(); ++r)
    for (int a = 0; a < q_.num_actions(); ++a)
      q_.q(r, a) += step * trace_[static_cast<size_t>(r * q_.num_actions() + a)];
}

int FuzzyQ::choose(const behaviors::FlcInputs& in, const behaviors::ApproachBall::Flc::Result& f,
                   const behaviors::ApproachBall::Flc& flc) noexcept {
  const double sum = f.strength_sum;
  if (!(sum > 0)) return -1;
  if (have_previous_) {
    double v = 0;
    for (int i = 0; i < f.num_fired; ++i)
      v += f.fired_strength[static_cast<size_t>(i)] / sum *
           q_.max_q(f.fired_rule[static_cast<size_t>(i)]);
    update(step_reward(payoff_, in.ball_px) + p_.gamma * v - previous_q_);
  }
  const double decay = p_.gamma * p_.lambda;
  for (double& e : trace_)
    e *= decay;
  double o = 0, q = 0;
  const int actions = q_.num_actions();
  for (int i = 0; i < f.num_fired; ++i) {
    const int rule = f.fired_rule[static_cast<size_t>(i)];
    const double phi = f.fired_strength[static_cast<size_t>(i)] / sum;
    int a = q_.greedy(rule);
    if (uniform01(rng_) < epsilon_)
      a = std::min(actions - 1, static_cast<int>(uniform01(rng_) * actions));
    o += phi * flc.singleton(a);
    q += phi * q_.q(rule, a);
    // Replacing traces: the rule's chosen consequent gets its firing share, the others none
    // (accumulating traces on a rule that fires step after step grow to 1 / (1 - gamma
    // lambda) and make the update unstable).
    for (int b = 0; b < actions; ++b)
      trace_[static_cast<size_t>(rule * actions + b)] = b == a ? phi : 0.0;
  }
  previous_q_ = q;
  have_previous_ = true;
  return flc.nearest_output(o);
}

double FuzzyQ::episode(const Start& start, uint64_t seed) {
  behaviors::ApproachBall approach = approach_of(q_.to_spec());
  approach.set_chooser(this);
  std::fill(trace_.begin(), trace_.end(), 0.0);
  have_previous_ = false;
  const TrialResult r = env_.run(approach, start, seed);
  if (have_previous_) {
    update(final_reward(payoff_, r.outcome) - previous_q_);
  }
  have_previous_ = false;
  return payoff(payoff_, r.outcome);
}

double FuzzyQ::step() {
  if (done()) throw std::logic_error("fuzzy Q-learning: every episode is run");
  const int end = std::min(p_.episodes, episodes_ + p_.batch);
  double sum = 0;
  const int n = end - episodes_;
  const sim::FieldSpec& field = env_.scenario().world.field;
  for (; episodes_ < end; ++episodes_) {
    const double progress = static_cast<double>(episodes_) / std::max(1, p_.episodes - 1);
    epsilon_ = p_.epsilon + (p_.epsilon_final - p_.epsilon) * progress;
    const uint64_t s = seed_of(p_.seed, 3, static_cast<uint64_t>(episodes_));
    sum += episode(random_starts(field, 1, s).front(), s ^ 0x5bd1e995u);
  }
  return sum / n;
}

FuzzyQ::State FuzzyQ::state() const {
  State s;
  s.episodes = episodes_;
  for (int r = 0; r < q_.num_rules(); ++r)
    for (int a = 0; a < q_.num_actions(); ++a)
      s.q.push_back(q_.q(r, a));
  s.rng = rng_text(rng_);
  return s;
}

void FuzzyQ::restore(const State& s) {
  const size_t n = static_cast<size_t>(q_.num_rules() * q_.num_actions());
  if (s.episodes < 0 || s.episodes > p_.episodes)
    throw std::invalid_argument("fuzzy Q state: episodes: expected 0.." +
                                std::to_string(p_.episodes));
  if (s.q.size() != n)
    throw std::invalid_argument("fuzzy Q state: expected " + std::to_string(n) + " q-values");
  rng_ = rng_from_text(s.rng, "fuzzy Q state");
  episodes_ = s.episodes;
  for (size_t i = 0; i < n; ++i)
    q_.q(static_cast<int>(i) / q_.num_actions(), static_cast<int>(i) % q_.num_actions()) = s.q[i];
}

}  // namespace quadfuzz::learning
