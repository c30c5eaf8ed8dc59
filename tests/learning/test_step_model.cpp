// The step model: incremental fit against a direct computation, pooling over the preceding
// command, sampling statistics, the second order's triples, the TOML round trip and bad files.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "quadfuzz/learning/step_model.hpp"

namespace quadfuzz::learning {
namespace {

using gait::StepCommand;

std::vector<Eigen::Vector3d> draws(int n, const Eigen::Vector3d& mean, double s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z;
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < n; ++i) {
    const double a = z(rng), b = z(rng), c = z(rng);
    v.push_back(mean + Eigen::Vector3d(s * a, s * (0.5 * a + b), 0.1 * s * c));
  }
  return v;
}

void expect_stats(const StepStats& got, const std::vector<Eigen::Vector3d>& x) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& d : x)
    mean += d;
  mean /= static_cast<double>(x.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& d : x)
    cov += (d - mean) * (d - mean).transpose();
  cov /= static_cast<double>(x.size() - 1);
  EXPECT_EQ(got.count, static_cast<int>(x.size()));
  EXPECT_LT((got.mean - mean).norm(), 1e-12);
  EXPECT_LT((got.cov - cov).norm(), 1e-12);
}

TEST(StepModel, FitsMeanAndCovariancePerPairAndPooled) {
  StepModel m;
  const auto a = draws(200, {0.07, 0.0, 0.01}, 0.005, 1);  // MF after MF
  const auto b = draws(50, {0.05, 0.01, 0.0}, 0.008, 2);   // MF after STOP
  for (const auto& d : a)
    m.add(StepCommand::kMoveForward, StepCommand::kMoveForward, d);
  for (const auto& d : b)
    m.add(StepCommand::kStop, StepCommand::kMoveForward, d);
  expect_stats(m.pair(StepCommand::kMoveForward, StepCommand::kMoveForward), a);
  expect_stats(m.pair(StepCommand::kStop, StepCommand::kMoveForward), b);
  std::vector<Eigen::Vector3d> all = a;
  all.insert(all.end(), b.begin(), b.end());
  expect_stats(m.command(StepCommand::kMoveForward), all);
  EXPECT_EQ(m.pair(StepCommand::kTurnLeft, StepCommand::kMoveForward).count, 0);
  EXPECT_EQ(m.total(), 250);
}

TEST(StepModel, SamplesFollowThePairOrThePooledCommand) {
  StepModel m;
  m.min_pair_count = 10;
  for (const auto& d : draws(500, {0.07, 0.0, 0.02}, 0.01, 3))
    m.add(StepCommand::kMoveForward, StepCommand::kMoveForward, d);
  for (const auto& d : draws(5, {-0.03, 0.0, 0.0}, 0.01, 4))  // too few: pooled instead
    m.add(StepCommand::kTurnLeft, StepCommand::kMoveForward, d);
  std::mt19937_64 rng(9);
  const int n = 40000;
  for (const auto prev : {StepCommand::kMoveForward, StepCommand::kTurnLeft}) {
    const StepStats want = prev == StepCommand::kMoveForward
                               ? m.pair(prev, StepCommand::kMoveForward)
                               : m.command(StepCommand::kMoveForward);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> x;
    for (int i = 0; i < n; ++i)
      x.push_back(m.sample(prev, StepCommand::kMoveForward, rng));
    for (const auto& d : x)
      mean += d;
    mean /= n;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& d : x)
      cov += (d - mean) * (d - mean).transpose();
    cov /= n - 1;
    // standard error of the mean ~ sigma / sqrt(n) = 5e-5; of a variance ~ sqrt(2/n) = 0.7 %
    EXPECT_LT((mean - want.mean).cwiseAbs().maxCoeff(), 3e-4);
    EXPECT_NEAR(cov(0, 0), want.cov(0, 0), 0.05 * want.cov(0, 0));
    EXPECT_NEAR(cov(1, 1), want.cov(1, 1), 0.05 * want.cov(1, 1));
    EXPECT_NEAR(cov(0, 1), want.cov(0, 1), 0.05 * want.cov(0, 0));
  }
}

TEST(StepModel, TomlRoundTrip) {
  StepModel m;
  m.min_pair_count = 7;
  for (const auto& d : draws(30, {0.07, 0.0, 0.01}, 0.005, 5))
    m.add(StepCommand::kStop, StepCommand::kTurnRight, d);
  for (const auto& d : draws(1, {0.0, 0.0, 0.3}, 0.005, 6))
    m.add(StepCommand::kSideLeft, StepCommand::kSideLeft, d);
  const auto back = StepModel::from_toml(m.to_toml(), "m.toml");
  ASSERT_TRUE(back.model) << back.errors[0];
  EXPECT_EQ(back.model->min_pair_count, 7);
  EXPECT_EQ(back.model->total(), 31);
  for (const auto& [p, c] : {std::pair{StepCommand::kStop, StepCommand::kTurnRight},
                             std::pair{StepCommand::kSideLeft, StepCommand::kSideLeft}}) {
    const StepStats a = m.pair(p, c), b = back.model->pair(p, c);
    EXPECT_EQ(a.count, b.count);
    EXPECT_LT((a.mean - b.mean).norm(), 1e-15);
    EXPECT_LT((a.cov - b.cov).norm(), 1e-15);
  }
}

// Second order: a triple seen often enough is drawn from; one seen too rarely falls back
// to its pair; the pairs count every step; the triples survive the TOML round trip.
TEST(StepModel, SecondOrderSamplesTheTripleOrFallsBackToThePair) {
  StepModel m;
  m.min_pair_count = 10;
  EXPECT_EQ(m.order(), 1);
  const auto fast = draws(300, {0.06, 0.0, 0.0}, 0.002, 11);  // MF after MF after MF
  const auto slow = draws(300, {0.03, 0.0, 0.0}, 0.002, 12);  // MF after LT then MF
  const auto rare = draws(4, {-0.05, 0.0, 0.0}, 0.002, 13);   // MF after STOP then MF
  const StepCommand mf = StepCommand::kMoveForward;
  for (const auto& d : fast)
    m.add(mf, mf, mf, d);
  for (const auto& d : slow)
    m.add(StepCommand::kTurnLeft, mf, mf, d);
  for (const auto& d : rare)
    m.add(StepCommand::kStop, mf, mf, d);
  EXPECT_EQ(m.order(), 2);
  expect_stats(m.triple(mf, mf, mf), fast);
  expect_stats(m.triple(StepCommand::kTurnLeft, mf, mf), slow);
  EXPECT_EQ(m.pair(mf, mf).count, 604);
  EXPECT_EQ(m.total(), 604);
  auto mean_of = [&](const StepModel& model, StepCommand before) {
    std::mt19937_64 rng(5);
    double sum = 0;
    for (int i = 0; i < 4000; ++i)
      sum += model.sample(before, mf, mf, rng).x();
    return sum / 4000;
  };
  // 4000 draws: the standard error of a mean is 0.002 / 63 = 3e-5; the three means are
  // 0.06, 0.03 and 0.044 apart by far more.
  EXPECT_NEAR(mean_of(m, mf), m.triple(mf, mf, mf).mean.x(), 2e-4);
  EXPECT_NEAR(mean_of(m, StepCommand::kTurnLeft), m.triple(StepCommand::kTurnLeft, mf, mf).mean.x(),
              2e-4);
  // The STOP triple seen 4 times: the pair's mean instead (its 604 steps pooled).
  EXPECT_NEAR(mean_of(m, StepCommand::kStop), m.pair(mf, mf).mean.x(), 5e-4);
  const auto back = StepModel::from_toml(m.to_toml(), "m.toml");
  ASSERT_TRUE(back.model) << back.errors[0];
  EXPECT_EQ(back.model->order(), 2);
  for (const StepCommand b : {mf, StepCommand::kTurnLeft, StepCommand::kStop}) {
    const StepStats x = m.triple(b, mf, mf), y = back.model->triple(b, mf, mf);
    EXPECT_EQ(x.count, y.count);
    EXPECT_LT((x.mean - y.mean).norm(), 1e-15);
    EXPECT_LT((x.cov - y.cov).norm(), 1e-15);
  }
  EXPECT_EQ(back.model->pair(mf, mf).count, 604);
}

TEST(StepModel, BadFilesNameTheLineAndWhatWasExpected) {
  auto first = [](const std::string& text) {
    const auto r = StepModel::from_toml(text, "m.toml");
    return r.errors.empty() ? std::string("no error") : r.errors[0];
  };
  const std::string ok = "count = 3\nmean = [0.1, 0, 0]\ncov = [1, 0, 0, 0, 1, 0, 0, 0, 1]\n";
  EXPECT_EQ(first("[[step]]\nprevious = \"MF\"\ncommand = \"JUMP\"\n" + ok),
            "m.toml:1: step.command: expected a command name (MF LF RF LT RT BACKWARD STOP "
            "SIDE_LEFT SIDE_RIGHT)");
  EXPECT_EQ(first("[[step]]\nprevious = \"MF\"\ncommand = \"LT\"\ncount = 3\nmean = [0.1, 0]\n"
                  "cov = [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"),
            "m.toml:1: step.mean: expected 3 finite numbers");
  EXPECT_EQ(first("[[step]]\nprevious = \"MF\"\ncommand = \"LT\"\ncount = 3\nmean = [0, 0, 0]\n"
                  "cov = [1, 2, 0, 0, 1, 0, 0, 0, 1]\n"),
            "m.toml:1: step.cov: expected a symmetric matrix with a diagonal >= 0");
  EXPECT_EQ(first("min_pair_count = 0\n"), "m.toml:1: min_pair_count: expected an integer >= 1");
  EXPECT_EQ(first("# nothing\n"), "m.toml: no [[step]] tables");
  EXPECT_EQ(first("[[step]]\nprevious = \"MF\"\ncommand = \"LT\"\n" + ok +
                  "[[step]]\nprevious = \"MF\"\ncommand = \"LT\"\n" + ok),
            "m.toml:7: step: a second entry for MF -> LT");
  EXPECT_EQ(first("[[step]]\nbefore = \"HOP\"\nprevious = \"MF\"\ncommand = \"LT\"\n" + ok),
            "m.toml:1: step.before: expected a command name (MF LF RF LT RT BACKWARD STOP "
            "SIDE_LEFT SIDE_RIGHT)");
  EXPECT_EQ(first("[[step]]\nbefore = \"RT\"\nprevious = \"MF\"\ncommand = \"LT\"\n" + ok +
                  "[[step]]\nbefore = \"RT\"\nprevious = \"MF\"\ncommand = \"LT\"\n" + ok),
            "m.toml:8: step: a second entry for RT -> MF -> LT");
  EXPECT_NE(first("[[step]\n").find("m.toml:1:"), std::string::npos);  // TOML syntax
}

// The model knows the nine walking commands: SPRINT (the attacker's, never an FLC's) steps
// as MF, a kick as STOP -- never an index past the tables.
TEST(StepModel, TheSprintStepsAsMfAndAKickAsStop) {
  const StepModelLoad r = StepModel::load(QF_SOURCE_DIR "/config/step_model_order2.toml");
  ASSERT_TRUE(r.model) << r.errors[0];
  const StepModel& m = *r.model;
  const StepCommand mf = StepCommand::kMoveForward, lt = StepCommand::kTurnLeft;
  EXPECT_EQ(m.pair(lt, StepCommand::kSprint).mean, m.pair(lt, mf).mean);
  EXPECT_EQ(m.pair(StepCommand::kSprint, lt).count, m.pair(mf, lt).count);
  EXPECT_EQ(m.triple(StepCommand::kSprint, mf, StepCommand::kSprint).mean,
            m.triple(mf, mf, mf).mean);
  EXPECT_EQ(m.pair(mf, StepCommand::kKickLeft).mean, m.pair(mf, StepCommand::kStop).mean);
}

}  // namespace
}  // namespace quadfuzz::learning

namespace quadfuzz::learning {
namespace {

TEST(StepModel, LoadNamesAFileItCannotRead) {
  const StepModelLoad r = StepModel::load("/no/such/step_model.toml");
  EXPECT_FALSE(r.model);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "/no/such/step_model.toml: cannot open for reading");
  EXPECT_TRUE(StepModel::load(QF_SOURCE_DIR "/config/step_model.toml").model);
}

// The shipped second-order model: every triple seen often enough to be drawn from, and the
// reason it exists -- a third MF in a row walks farther than an MF after anything.
TEST(StepModel, TheShippedSecondOrderModelHoldsEveryTriple) {
  const StepModelLoad r = StepModel::load(QF_SOURCE_DIR "/config/step_model_order2.toml");
  ASSERT_TRUE(r.model) << r.errors[0];
  const StepModel& m = *r.model;
  EXPECT_EQ(m.order(), 2);
  for (int b = 0; b < StepModel::kCommands; ++b)
    for (int p = 0; p < StepModel::kCommands; ++p)
      for (int c = 0; c < StepModel::kCommands; ++c)
        EXPECT_GE(m.triple(static_cast<StepCommand>(b), static_cast<StepCommand>(p),
                           static_cast<StepCommand>(c))
                      .count,
                  m.min_pair_count)
            << b << " " << p << " " << c;
  const StepCommand mf = StepCommand::kMoveForward;
  EXPECT_GT(m.triple(mf, mf, mf).mean.x(), m.pair(mf, mf).mean.x() + 0.005);
}

}  // namespace
}  // namespace quadfuzz::learning
