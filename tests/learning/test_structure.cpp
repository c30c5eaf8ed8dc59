// Structure learning in a toy environment whose best rule table is known: both learners
// must recover it. The toy: the state is one grid cell (the FLC's inputs at the cores of
// its sets, where that rule alone fires); the cell's own command moves the robot one cell
// nearer the ball (s larger, then theta and alpha toward zero), STOP ends the trial, any
// other command wastes the step. At the goal cell (s Large, theta and alpha Zero) STOP is
// the right command. The payoff of eq. (5) then prefers exactly the known table.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/structure.hpp"

namespace quadfuzz::learning {
namespace {

constexpr double kDeg = 180 / M_PI;

fuzzy::FlcSpec hand() {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  EXPECT_TRUE(r.spec);
  return *r.spec;
}

scenario::Scenario approach_scenario() {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/approach.toml", "");
  EXPECT_TRUE(s.scenario);
  return *s.scenario;
}

// The payoff's defaults (w1 = 0.01, w2 = 1, w3 = w4 = w5 = 1): a step costs more than the
// ball's size at the goal earns, so standing at the goal is worse than STOP there.
const PayoffParams kToyPayoff{};

// The FLC's singletons: MF LF RF LT RT BACKWARD STOP (indices 0..6).
constexpr int kStop = 6;

class Toy final : public Env {
 public:
  Toy(const scenario::Scenario& sc, const fuzzy::FlcSpec& base) : Env(sc), base_(base) {
    std::mt19937_64 rng(42);
    for (int r = 0; r < base.rule_count(); ++r)
      best_.push_back(static_cast<int>(rng() % 6));  // a move, never STOP ...
    best_[static_cast<size_t>(goal())] = kStop;      // ... but at the goal
  }
  const char* name() const override { return "toy"; }
  bool thread_safe() const override { return true; }
  int goal() const { return base_.rule_index({1, 2, 1}); }
  const std::vector<int>& best() const { return best_; }

  // The cell nearer the ball: s one set larger, else theta one set toward Zero, else alpha.
  std::vector<int> nearer(std::vector<int> c) const {
    if (c[1] < 2)
      ++c[1];
    else if (c[0] != 1)
      c[0] = 1;
    else if (c[2] != 1)
      c[2] = 1;
    return c;
  }
  // The cell a start lies in: the inputs from the geometry, each to its strongest set.
  std::vector<int> cell_of(const Start& s) const {
    const scenario::Scenario& sc = scenario();
    const double dx = s.ball_x_m - s.x_m, dy = s.ball_y_m - s.y_m;
    const double phi = std::atan2(dy, dx);
    const double gx = sc.world.field.length_m / 2 - s.x_m, gy = -s.y_m;
    const double in[3] = {behaviors::wrap_angle(phi - s.heading_rad) * kDeg,
                          ball_px_at(sc.camera, sc.world.ball.radius_m, std::hypot(dx, dy)),
                          behaviors::wrap_angle(std::atan2(gy, gx) - phi) * kDeg};
    std::vector<int> c(3);
    for (size_t i = 0; i < 3; ++i) {
      const fuzzy::InputVariable& v = base_.inputs[i];
      const double x = std::clamp(in[i], v.min, v.max);
      double best = -1;
      for (size_t k = 0; k < v.sets.size(); ++k) {
        const fuzzy::Trapezoid& t = v.sets[k].shape;
        const double m = x < t.a || x > t.d ? 0
                         : x < t.b          ? (x - t.a) / (t.b - t.a)
                         : x <= t.c         ? 1
                                            : (t.d - x) / (t.d - t.c);
        if (m > best) {
          best = m;
          c[i] = static_cast<int>(k);
        }
      }
    }
    return c;
  }
  behaviors::FlcInputs core(const std::vector<int>& c) const {
    double x[3];
    for (size_t i = 0; i < 3; ++i) {
      const fuzzy::Trapezoid& t = base_.inputs[i].sets[static_cast<size_t>(c[i])].shape;
      x[i] = std::clamp((t.b + t.c) / 2, base_.inputs[i].min, base_.inputs[i].max);
    }
    return {x[0], x[1], x[2]};
  }

  TrialResult run(const behaviors::ApproachBall& approach, const Start& start,
                  uint64_t) const override {
    behaviors::ApproachBall a = approach;
    std::vector<int> cell = cell_of(start);
    TrialResult r;
    const int budget = scenario().task.max_steps;
    behaviors::FlcInputs in = core(cell);
    while (r.steps < budget) {
      in = core(cell);
      ++r.steps;
      r.outcome.sum_ball_px += in.ball_px;
      const gait::StepCommand c = a.decide(in).command;
      const int rule = base_.rule_index(cell);
      if (c == gait::StepCommand::kStop) {
        r.arrived = true;
        break;
      }
      if (c == approach_command(best_[static_cast<size_t>(rule)])) cell = nearer(cell);
    }
    r.outcome.steps = r.steps;
    r.outcome.final_theta_deg = in.theta_deg;
    r.outcome.final_alpha_deg = in.alpha_deg;
    r.outcome.final_ball_px = in.ball_px;
    return r;
  }

  gait::StepCommand approach_command(int output) const {
    const std::string& name = base_.outputs[static_cast<size_t>(output)].name;
    for (int c = 0; c < gait::kNumStepCommands; ++c)
      if (name == gait::to_string(static_cast<gait::StepCommand>(c)))
        return static_cast<gait::StepCommand>(c);
    return gait::StepCommand::kStop;
  }

 private:
  fuzzy::FlcSpec base_;
  std::vector<int> best_;
};

fuzzy::FlcSpec all_stop(fuzzy::FlcSpec s) {
  for (int& r : s.rules)
    r = kStop;
  return s;
}

TEST(GridBackup, LearnsFromTheCellNearestTheBallOutward) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  const GridBackup g(toy, hand(), kToyPayoff, {});
  ASSERT_EQ(g.order().size(), 27u);
  EXPECT_EQ(g.order().front(), toy.goal());
  // s Large cells first, s Small cells last.
  const fuzzy::FlcSpec h = hand();
  for (size_t i = 0; i < 9; ++i)
    EXPECT_EQ(h.rule_cell(g.order()[i])[1], 2) << i;
  for (size_t i = 18; i < 27; ++i)
    EXPECT_EQ(h.rule_cell(g.order()[i])[1], 0) << i;
}

TEST(GridBackup, ACellsStartsLieInThatCell) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  GridBackupParams p;
  p.starts_per_cell = 12;
  const GridBackup g(toy, hand(), kToyPayoff, p);
  for (int rule = 0; rule < 27; ++rule) {
    const TrialSet t = g.cell_trials(rule, 0);
    ASSERT_EQ(t.starts.size(), 12u);
    for (const Start& s : t.starts) {
      EXPECT_EQ(hand().rule_index(toy.cell_of(s)), rule);
      EXPECT_LE(std::fabs(s.x_m), sc.world.field.length_m / 2);
      EXPECT_LE(std::fabs(s.y_m), sc.world.field.width_m / 2);
    }
  }
}

TEST(GridBackup, RecoversTheToysRuleTableFromAllStop) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  GridBackupParams p;
  p.starts_per_cell = 2;
  p.sweeps = 1;
  p.field_starts = false;  // the paper's: trials start in the cell being learned
  GridBackup g(toy, all_stop(hand()), kToyPayoff, p);
  while (!g.done())
    g.step();
  EXPECT_EQ(g.spec().rules, toy.best());
  // q(i, j) is the mean payoff of command j in cell i: the right one is the best.
  for (int r = 0; r < 27; ++r)
    EXPECT_EQ(g.q().greedy(r), toy.best()[static_cast<size_t>(r)]) << r;
}

TEST(GridBackup, SameResultWhateverTheThreadCountAndAfterARestore) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  GridBackupParams one, three;
  one.threads = 1;
  three.threads = 3;
  one.starts_per_cell = three.starts_per_cell = 4;
  GridBackup a(toy, all_stop(hand()), kToyPayoff, one);
  GridBackup b(toy, all_stop(hand()), kToyPayoff, three);
  for (int i = 0; i < 10; ++i) {
    a.step();
    b.step();
  }
  GridBackup c(toy, all_stop(hand()), kToyPayoff, one);
  c.restore(b.state());
  while (!a.done()) {
    a.step();
    c.step();
  }
  EXPECT_EQ(a.state().consequents, c.state().consequents);
  EXPECT_EQ(a.state().q, c.state().q);
  GridBackup::State bad = a.state();
  bad.q.pop_back();
  EXPECT_THROW(c.restore(bad), std::invalid_argument);
}

TEST(FuzzyQ, RecoversTheToysRuleTable) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  FuzzyQParams p;
  p.episodes = 20000;
  p.learning_rate = 0.1;
  p.epsilon = 0.3;
  p.epsilon_final = 0.05;
  p.initial_q = 500;  // optimistic: above every payoff, so that every command gets tried
  FuzzyQ q(toy, all_stop(hand()), kToyPayoff, p);
  while (!q.done())
    q.step();
  int right = 0;
  for (int r = 0; r < 27; ++r)
    right += q.q().greedy(r) == toy.best()[static_cast<size_t>(r)];
  EXPECT_EQ(right, 27);
  // And the greedy table walks every random start to the goal.
  const TrialSet t = random_trials(sc.world.field, 50, 9);
  const Evaluation e = evaluate(toy, q.spec(), t, kToyPayoff, 1);
  EXPECT_EQ(e.arrived_rate, 1.0);
}

TEST(FuzzyQ, ARestoredLearnerContinuesExactly) {
  const scenario::Scenario sc = approach_scenario();
  const Toy toy(sc, hand());
  FuzzyQParams p;
  p.episodes = 600;
  FuzzyQ a(toy, all_stop(hand()), kToyPayoff, p);
  a.step();
  a.step();
  FuzzyQ b(toy, all_stop(hand()), kToyPayoff, p);
  b.restore(a.state());
  while (!a.done()) {
    EXPECT_EQ(a.step(), b.step());
  }
  EXPECT_TRUE(b.done());
  EXPECT_EQ(a.state().q, b.state().q);
  FuzzyQ::State bad = a.state();
  bad.rng = "not a generator";
  EXPECT_THROW(b.restore(bad), std::invalid_argument);
}

}  // namespace
}  // namespace quadfuzz::learning
