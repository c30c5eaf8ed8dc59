// The GA's operators and encodings, and the whole GA on a toy fitness: improvement,
// elitism, and identical results whatever the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/ga.hpp"

namespace quadfuzz::learning {
namespace {

fuzzy::FlcSpec shipped() {
  auto r = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  EXPECT_TRUE(r.spec);
  return *r.spec;
}

TEST(NonUniformMutation, StaysInBoundsAndShrinksWithTime) {
  std::mt19937_64 rng(5);
  const double lo = -1, hi = 3, y = 0;
  const int T = 300;
  std::vector<double> mean_step;
  for (int t : {0, 150, 270, 299, 300}) {
    double sum = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double m = non_uniform_mutation(y, lo, hi, t, T, 5, rng);
      ASSERT_GE(m, lo);
      ASSERT_LE(m, hi);
      sum += std::fabs(m - y);
    }
    mean_step.push_back(sum / n);
  }
  // At t = 0 Delta = distance * (1 - r): half the distance to the chosen bound on average,
  // (0.5 * 3 + 0.5 * 1) / 2 = 1.
  EXPECT_NEAR(mean_step[0], 1.0, 0.02);
  for (size_t i = 1; i < mean_step.size(); ++i)
    EXPECT_LT(mean_step[i], mean_step[i - 1]) << i;
  EXPECT_EQ(mean_step.back(), 0.0);  // t = T: no change
  // At the bounds it can only move inward.
  for (int k = 0; k < 1000; ++k) {
    EXPECT_GE(non_uniform_mutation(lo, lo, hi, 0, T, 5, rng), lo);
    EXPECT_LE(non_uniform_mutation(hi, lo, hi, 0, T, 5, rng), hi);
  }
}

TEST(OnePointCrossover, SwapsTheTailFromThePoint) {
  Genes x = {1, 2, 3, 4}, y = {5, 6, 7, 8};
  one_point_crossover(x, y, 2);
  EXPECT_EQ(x, (Genes{1, 2, 7, 8}));
  EXPECT_EQ(y, (Genes{5, 6, 3, 4}));
  one_point_crossover(x, y, 1);
  EXPECT_EQ(x, (Genes{1, 6, 3, 4}));
  EXPECT_EQ(y, (Genes{5, 2, 7, 8}));
}

TEST(ProportionalSelection, FollowsTheWeights) {
  const std::vector<double> w = {0, 1, 2, 3, 4};
  std::vector<double> cum(w.size());
  std::partial_sum(w.begin(), w.end(), cum.begin());
  std::mt19937_64 rng(11);
  std::vector<int> count(w.size(), 0);
  const int n = 200000;
  for (int k = 0; k < n; ++k)
    ++count[select_proportional(cum, rng)];
  EXPECT_EQ(count[0], 0);  // weight 0 is never chosen
  for (size_t i = 1; i < w.size(); ++i)
    EXPECT_NEAR(count[i] / double(n), w[i] / 10.0, 0.005) << i;
  // All weights zero: uniform.
  const std::vector<double> zero(4, 0.0);
  std::vector<int> c2(4, 0);
  for (int k = 0; k < 40000; ++k)
    ++c2[select_proportional(zero, rng)];
  for (int c : c2)
    EXPECT_NEAR(c / 40000.0, 0.25, 0.01);
}

TEST(MembershipGenome, EncodingsRoundTripTheShippedFlc) {
  const fuzzy::FlcSpec s = shipped();
  for (Encoding e : {Encoding::kDirect, Encoding::kOrdered}) {
    const MembershipGenome g(s, e);
    ASSERT_EQ(g.size(), 3u * 3u * 4u) << to_string(e);
    const Genes genes = g.encode(s);
    ASSERT_TRUE(g.valid(genes)) << to_string(e);
    const fuzzy::FlcSpec back = g.decode(genes);
    for (size_t i = 0; i < s.inputs.size(); ++i)
      for (size_t k = 0; k < s.inputs[i].sets.size(); ++k) {
        const auto& a = s.inputs[i].sets[k].shape;
        const auto& b = back.inputs[i].sets[k].shape;
        EXPECT_NEAR(a.a, b.a, 1e-12);
        EXPECT_NEAR(a.b, b.b, 1e-12);
        EXPECT_NEAR(a.c, b.c, 1e-12);
        EXPECT_NEAR(a.d, b.d, 1e-12);
      }
    EXPECT_EQ(back.rules, s.rules);  // only the memberships are genes
  }
}

TEST(MembershipGenome, OrderedGenomesAreAllValidDirectOnesMostlyNot) {
  const fuzzy::FlcSpec s = shipped();
  std::mt19937_64 rng(3);
  for (Encoding e : {Encoding::kDirect, Encoding::kOrdered}) {
    const MembershipGenome g(s, e);
    int valid = 0;
    const int n = 5000;
    for (int k = 0; k < n; ++k) {
      Genes x(g.size());
      for (size_t i = 0; i < x.size(); ++i)
        x[i] = g.lo(i) + uniform01(rng) * (g.hi(i) - g.lo(i));
      valid += g.valid(x);
    }
    if (e == Encoding::kOrdered)
      EXPECT_EQ(valid, n);
    else
      EXPECT_LT(valid, n / 100);  // each of 9 sets ordered with chance 1/24
  }
}

// The non-uniform mutation reaches its bounds exactly (r = 0), so ordered genes of exactly
// 0 and 1 occur; prev + 1 * (max - prev) can round past max. Every mix of bounds and
// interior values must still decode to a valid FLC.
TEST(MembershipGenome, OrderedGenomesAtTheirBoundsAreValid) {
  const fuzzy::FlcSpec s = shipped();
  const MembershipGenome g(s, Encoding::kOrdered);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 5000; ++k) {
    Genes x(g.size());
    for (double& v : x) {
      const double u = uniform01(rng);
      v = u < 0.3 ? 0.0 : u < 0.6 ? 1.0 : uniform01(rng);
    }
    ASSERT_TRUE(g.valid(x)) << k;
  }
}

// Toy fitness: minus the squared distance of the memberships from a target FLC.
double distance_fitness(const fuzzy::FlcSpec& x, const fuzzy::FlcSpec& target) {
  double d = 0;
  for (size_t i = 0; i < x.inputs.size(); ++i)
    for (size_t k = 0; k < x.inputs[i].sets.size(); ++k) {
      const auto& a = x.inputs[i].sets[k].shape;
      const auto& b = target.inputs[i].sets[k].shape;
      d += (a.a - b.a) * (a.a - b.a) + (a.b - b.b) * (a.b - b.b) + (a.c - b.c) * (a.c - b.c) +
           (a.d - b.d) * (a.d - b.d);
    }
  return -d;
}

struct GaRun {
  std::vector<GenerationStats> stats;
  Genes best;
};

GaRun run_ga(Encoding e, int threads, bool elitism) {
  const fuzzy::FlcSpec s = shipped();
  fuzzy::FlcSpec target = s;
  for (auto& v : target.inputs)
    for (auto& set : v.sets) {
      // narrower sets: the points pulled 20 % toward each set's centre
      const double m = (set.shape.b + set.shape.c) / 2;
      for (double* p : {&set.shape.a, &set.shape.b, &set.shape.c, &set.shape.d})
        *p = m + 0.8 * (*p - m);
    }
  GaParams p;
  p.population = 30;
  p.generations = 100;
  p.threads = threads;
  p.elitism = elitism;
  p.seed = 7;
  EXPECT_TRUE(p.validate().empty());
  Ga ga(p, MembershipGenome(s, e), s);
  GaRun r;
  while (!ga.done())
    r.stats.push_back(
        ga.step([&](const fuzzy::FlcSpec& x, int) { return distance_fitness(x, target); }));
  r.best = ga.best();
  EXPECT_TRUE(ga.genome().valid(r.best));
  return r;
}

// With elitism the GA improves on the FLC it starts from; the runs are identical whatever the
// thread count.
TEST(Ga, WithElitismImprovesOnTheStartAndIsIdenticalWhateverTheThreadCount) {
  for (Encoding e : {Encoding::kDirect, Encoding::kOrdered}) {
    const GaRun one = run_ga(e, 1, true), three = run_ga(e, 3, true);
    ASSERT_EQ(one.stats.size(), 100u);
    EXPECT_EQ(one.best, three.best) << to_string(e);
    for (size_t g = 0; g < one.stats.size(); ++g) {
      EXPECT_EQ(one.stats[g].best, three.stats[g].best) << g;
      EXPECT_EQ(one.stats[g].mean, three.stats[g].mean) << g;
    }
    // Generation 0's best is the start itself (the others are wide mutations of it).
    const double start = one.stats.front().best;
    EXPECT_GT(one.stats.back().best, start + 0.5 * std::fabs(start)) << to_string(e);
    for (size_t g = 1; g < one.stats.size(); ++g)
      EXPECT_GE(one.stats[g].best, one.stats[g - 1].best) << g;  // elitism keeps the best
  }
}

// Without elitism the canonical GA converges (the mean improves many times over) but can
// lose the start: its first population is wide, and roulette selection drops the start.
TEST(Ga, WithoutElitismThePopulationConvergesAndTheDirectEncodingRejects) {
  const GaRun d = run_ga(Encoding::kDirect, 2, false);
  EXPECT_GT(d.stats.back().mean, 0.5 * d.stats.front().mean);  // negative: 2x closer at least
  int rejected = 0;
  for (const auto& st : d.stats)
    rejected += st.rejected;
  EXPECT_GT(rejected, 0);  // the paper's validity check is exercised
  const GaRun o = run_ga(Encoding::kOrdered, 2, false);
  EXPECT_GT(o.stats.back().mean, 0.5 * o.stats.front().mean);
  for (const auto& st : o.stats)
    EXPECT_EQ(st.rejected, 0);  // every genome is valid
}

// A fitness that throws (a diverged simulation, say) or returns NaN stops the step with an
// error, after every thread has stopped, and leaves the population as it was.
TEST(Ga, AFitnessThatThrowsOrIsNotFiniteStopsTheStep) {
  const fuzzy::FlcSpec s = shipped();
  GaParams p;
  p.population = 12;
  p.threads = 3;
  Ga ga(p, MembershipGenome(s, Encoding::kOrdered), s);
  const auto before = ga.population();
  std::atomic<int> calls{0};
  EXPECT_THROW(ga.step([&](const fuzzy::FlcSpec&, int) -> double {
    if (++calls == 5) throw std::runtime_error("diverged");
    return 1.0;
  }),
               std::runtime_error);
  EXPECT_EQ(ga.population(), before);
  EXPECT_EQ(ga.generation(), 0);
  try {
    ga.step([](const fuzzy::FlcSpec&, int) { return std::nan(""); });
    ADD_FAILURE() << "no error for a NaN fitness";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ga.population(), before);
}

TEST(GaParams, ValidateNamesTheField) {
  EXPECT_TRUE(GaParams{}.validate().empty());
  GaParams p;
  p.population = 1;
  p.p_mutation = 1.5;
  const auto e = p.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("ga.population"), std::string::npos);
  EXPECT_NE(e[1].find("ga.p_mutation"), std::string::npos);
}

}  // namespace
}  // namespace quadfuzz::learning
