// Agreement with fuzzylite 6.0 (the independent oracle; a test-only dependency) on 10,000
// random inputs for the shipped FLC and for 12 random valid parameter sets: the double
// engine within 1e-12 with the same no-fire pattern, float and Fixed within a tolerance
// derived from their quantisation (see Tolerance below).
#include <gtest/gtest.h>

#include <fl/Headers.h>

#include <cmath>
#include <memory>
#include <random>

#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "test_specs.hpp"

#ifndef QF_SOURCE_DIR
#error "QF_SOURCE_DIR must point at the source tree"
#endif

namespace quadfuzz::fuzzy {
namespace {

constexpr int kSamples = 10000;

struct Oracle {
  std::unique_ptr<fl::Engine> engine;
  explicit Oracle(const FlcSpec& spec) {
    fl::fuzzylite::setMachEps(0.0);  // exact comparisons: evaluate the formula as written
    fl::FllImporter importer;
    engine.reset(importer.fromString(write_fll(spec)));
    std::string status;
    EXPECT_TRUE(engine->isReady(&status)) << status;
  }
  // NaN when no rule fired (the FLL's `default: nan`).
  double infer(const std::array<double, 3>& x) {
    for (int i = 0; i < 3; ++i)
      engine->getInputVariable(static_cast<size_t>(i))->setValue(x[static_cast<size_t>(i)]);
    engine->process();
    return engine->getOutputVariable(0)->getValue();
  }
};

// Error bounds for the float and Fixed engines, derived from the double result.
//
// Let X be the largest magnitude among an input's range, vertices and sample values, w the
// narrowest non-zero slope width (b - a or d - c) of that input, u the scalar's unit
// roundoff (float: 2^-24 relative) or quantum (Fixed: q = 2^-16 absolute).
// Float: x and a each round by X*u, the subtraction and the multiply by the rounded
//   reciprocal add 3u relative, so a membership is off by dmu <= u * (2X / w + 3).
// Fixed: x and a round by q/2 each, the reciprocal slope is exact to 2^-18 relative and the
//   ramp rounds by q/2, so dmu <= q / w + q. Each product conjunction adds one more rounding
//   (u relative or q/2).
// Minimum passes one membership's error through (dalpha <= dmu); the product of three
// memberships <= 1 adds them, plus its own roundings (dalpha <= 3 dmu + 2u). The output
// o = sum(a_i c_i) / sum(a_i) moves by sum_i |da_i| |c_i - o| / sum(a_i) <= n * dalpha * S
// / sum(a) to first order (S = max c - min c, as o and every c_i lie in [min c, max c]),
// plus the rounding of c (C*u or q/2, C = max |c|) and of the sums and the division (4 C u,
// or q in Fixed whose sums are exact integers).
// A rule that fires with strength <= dalpha in double may not fire in the other engine (and
// vice versa): the no-fire pattern may differ only where the double sum of strengths is
// within n * dalpha of zero.
struct Tolerance {
  double dalpha;
  double out_rounding;
  double c_span;
  double output(int n_fired, double sum_alpha) const {
    return c_span * n_fired * dalpha / sum_alpha + out_rounding;
  }
};

template <class S>
Tolerance tolerance(const FlcSpec& spec, double x_max_sample) {
  double c_max = 0, c_lo = HUGE_VAL, c_hi = -HUGE_VAL;
  for (const auto& o : spec.outputs) {
    c_max = std::max(c_max, std::fabs(o.value));
    c_lo = std::min(c_lo, o.value);
    c_hi = std::max(c_hi, o.value);
  }
  double dmu = 0;
  for (const auto& in : spec.inputs) {
    double x_max = std::max({std::fabs(in.min), std::fabs(in.max), x_max_sample});
    double w = HUGE_VAL;
    for (const auto& s : in.sets) {
      const auto& t = s.shape;
      x_max = std::max({x_max, std::fabs(t.a), std::fabs(t.d)});
      if (t.b > t.a) w = std::min(w, t.b - t.a);
      if (t.d > t.c) w = std::min(w, t.d - t.c);
    }
    const double d = std::is_same_v<S, float> ? std::ldexp(1.0, -24) * (2 * x_max / w + 3)
                                              : std::ldexp(1.0, -16) * (1 / w + 1);
    dmu = std::max(dmu, d);
  }
  const double u = std::is_same_v<S, float> ? std::ldexp(1.0, -24) : std::ldexp(1.0, -16);
  Tolerance t;
  t.dalpha = spec.conjunction == Conjunction::kProduct ? 3 * dmu + 2 * u : dmu;
  t.c_span = c_hi - c_lo;
  t.out_rounding = std::is_same_v<S, float> ? 5 * c_max * u : 2 * u;
  return t;
}

struct Counts {
  int fired = 0, none = 0, pattern_edge = 0;
};

// kSamples inputs drawn over each range widened by 20 % on both sides (out-of-range values
// and clamping are exercised); half of them sit exactly on a vertex of one input (the
// breakpoints).
struct Sampler {
  const FlcSpec& spec;
  std::mt19937_64 rng;
  std::array<std::uniform_real_distribution<double>, 3> dist;
  double x_max = 0;  // the largest magnitude drawn
  Sampler(const FlcSpec& s, uint64_t seed) : spec(s), rng(seed) {
    for (size_t i = 0; i < 3; ++i) {
      const auto& in = spec.inputs[i];
      const double pad = 0.2 * (in.max - in.min);
      dist[i] = std::uniform_real_distribution<double>(in.min - pad, in.max + pad);
      x_max = std::max({x_max, std::fabs(in.min - pad), std::fabs(in.max + pad)});
    }
  }
  std::array<double, 3> operator()(int n) {
    std::array<double, 3> x{};
    for (size_t i = 0; i < 3; ++i)
      x[i] = dist[i](rng);
    if (n % 2 == 1) {
      const size_t i = static_cast<size_t>(n / 2) % 3;
      const auto& t = spec.inputs[i].sets[static_cast<size_t>(n / 6) % 3].shape;
      const double v[4] = {t.a, t.b, t.c, t.d};
      x[i] = v[(n / 18) % 4];
    }
    return x;
  }
};

// Compares every engine with fuzzylite on the Sampler's inputs.
void compare(const FlcSpec& spec, uint64_t seed, Counts* counts) {
  Oracle oracle(spec);
  auto d = ApproachFlc<double>::build(spec, nullptr);
  auto f = ApproachFlc<float>::build(spec, nullptr);
  auto q = ApproachFlc<Fixed>::build(spec, nullptr);
  ASSERT_TRUE(d && f && q);
  Sampler sample(spec, seed);
  const double x_max = sample.x_max;
  const Tolerance tf = tolerance<float>(spec, x_max), tq = tolerance<Fixed>(spec, x_max);
  ApproachFlc<double>::Result rd;
  ApproachFlc<float>::Result rf;
  ApproachFlc<Fixed>::Result rq;
  for (int n = 0; n < kSamples; ++n) {
    const std::array<double, 3> x = sample(n);
    const double expected = oracle.infer(x);
    d->infer_double(x, rd);
    ASSERT_EQ(rd.ok(), !std::isnan(expected))
        << "no-fire pattern differs at " << x[0] << ", " << x[1] << ", " << x[2];
    if (rd.ok()) {
      ++counts->fired;
      ASSERT_NEAR(rd.output, expected, 1e-12) << x[0] << ", " << x[1] << ", " << x[2];
    } else {
      ++counts->none;
    }
    f->infer_double(x, rf);
    q->infer_double(x, rq);
    const double sum = rd.ok() ? rd.strength_sum : 0.0;
    auto check = [&](bool ok, double out, double other_sum, const Tolerance& t, const char* name) {
      const int n_fired = std::max(rd.num_fired, 1);
      if (ok != rd.ok()) {
        // Only where the engine that fired is within quantisation of "no rule fired".
        ++counts->pattern_edge;
        ASSERT_LE(rd.ok() ? sum : other_sum, 27 * t.dalpha)
            << name << " fire pattern differs away from an edge at " << x[0] << ", " << x[1] << ", "
            << x[2];
        return;
      }
      if (ok) {
        ASSERT_NEAR(out, rd.output, t.output(n_fired, sum))
            << name << " at " << x[0] << ", " << x[1] << ", " << x[2];
      }
    };
    check(rf.ok(), static_cast<double>(rf.output), static_cast<double>(rf.strength_sum), tf,
          "float");
    check(rq.ok(), rq.output.to_double(), rq.strength_sum.to_double(), tq, "fixed");
  }
}

TEST(FuzzyliteOracle, ShippedFlc) {
  auto r = read_fll_file(std::string(QF_SOURCE_DIR) + "/config/approach_ball.fll");
  ASSERT_TRUE(r.spec) << (r.errors.empty() ? "" : r.errors[0]);
  Counts c;
  compare(*r.spec, 1, &c);
  EXPECT_GT(c.fired, kSamples / 2);
  // The shipped FLC clamps its inputs and covers its ranges: some rule always fires.
  EXPECT_EQ(c.none, 0);
  // Unclamped, inputs beyond the range fire nothing: both outcomes are exercised.
  FlcSpec unclamped = *r.spec;
  unclamped.clamp_inputs = false;
  Counts u;
  compare(unclamped, 2, &u);
  EXPECT_GT(u.none, 100);
  EXPECT_GT(u.fired, 100);
}

TEST(FuzzyliteOracle, RandomValidParameterSets) {
  std::mt19937_64 rng(20261214);
  Counts total;
  for (int k = 0; k < 12; ++k) {
    FlcSpec spec;
    do {
      spec = test::random_spec(rng, /*clamp=*/k % 3 == 0);
    } while (!validate(spec).empty());
    SCOPED_TRACE("random spec " + std::to_string(k));
    compare(spec, 100 + static_cast<uint64_t>(k), &total);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(total.fired, 12 * kSamples / 4);
  EXPECT_GT(total.none, 100);  // gaps between sets exercise "no rule fired"
}

// The strongest-rule form (Decoding::kStrongestRule, FLL `activation: Highest 1`) against
// fuzzylite on the Sampler's inputs: fuzzylite's own Highest-1 engine
// from the same FLL, and a General-activation copy whose rules' activation degrees give
// the strongest strength. The double engine's command is the consequent of the cell of
// every input's strongest set (fuzzylite's memberships, the first of equals), a rule of
// the strongest strength (to 1e-12); where that strength is reached by one rule only,
// fuzzylite's output is that command's singleton (to 1e-12). float and Fixed take the same
// command unless an input's two strongest memberships lie within their rounding.
struct StrongestCounts {
  int fired = 0, unique = 0, tied = 0, near_crossover = 0;
};

void compare_strongest(FlcSpec spec, uint64_t seed, StrongestCounts* counts) {
  spec.decoding = Decoding::kStrongestRule;
  Oracle highest(spec);  // activation: Highest 1
  FlcSpec general_spec = spec;
  general_spec.decoding = Decoding::kCentreOfArea;
  Oracle general(general_spec);
  fl::RuleBlock* rules = general.engine->getRuleBlock(0);
  ASSERT_EQ(static_cast<int>(rules->numberOfRules()), spec.rule_count());
  auto d = ApproachFlc<double>::build(spec, nullptr);
  auto f = ApproachFlc<float>::build(spec, nullptr);
  auto q = ApproachFlc<Fixed>::build(spec, nullptr);
  ASSERT_TRUE(d && f && q);
  Sampler sample(spec, seed);
  const double x_max = sample.x_max;
  const double dmu =
      std::max(tolerance<float>(spec, x_max).dalpha, tolerance<Fixed>(spec, x_max).dalpha);
  ApproachFlc<double>::Result rd;
  ApproachFlc<float>::Result rf;
  ApproachFlc<Fixed>::Result rq;
  for (int n = 0; n < kSamples; ++n) {
    const std::array<double, 3> x = sample(n);
    const double expected = highest.infer(x);
    general.infer(x);
    d->infer_double(x, rd);
    ASSERT_EQ(rd.ok(), !std::isnan(expected)) << x[0] << ", " << x[1] << ", " << x[2];
    if (!rd.ok()) continue;
    ++counts->fired;
    // The cell of every input's strongest set, from fuzzylite's memberships.
    std::vector<int> cell(3);
    bool near_crossover = false;
    for (size_t i = 0; i < 3; ++i) {
      fl::InputVariable* v = general.engine->getInputVariable(i);
      const double xi = v->getValue();  // after lock-range
      double best = -1, second = -1;
      for (size_t k = 0; k < v->numberOfTerms(); ++k) {
        const double mu = v->getTerm(k)->membership(xi);
        if (mu > best) {
          second = best;
          best = mu;
          cell[i] = static_cast<int>(k);
        } else {
          second = std::max(second, mu);
        }
      }
      near_crossover = near_crossover || best - second <= 2 * dmu;
    }
    const int rule = spec.rule_index(cell);
    ASSERT_EQ(rd.command, spec.rules[static_cast<size_t>(rule)])
        << x[0] << ", " << x[1] << ", " << x[2];
    ASSERT_EQ(rd.output, spec.outputs[static_cast<size_t>(rd.command)].value);
    double top = 0;
    int at_top = 0;
    for (size_t r = 0; r < rules->numberOfRules(); ++r)
      top = std::max(top, rules->getRule(r)->getActivationDegree());
    for (size_t r = 0; r < rules->numberOfRules(); ++r)
      at_top += rules->getRule(r)->getActivationDegree() == top;
    ASSERT_NEAR(rules->getRule(static_cast<size_t>(rule))->getActivationDegree(), top, 1e-12)
        << "the chosen rule is not a strongest one at " << x[0] << ", " << x[1] << ", " << x[2];
    ASSERT_NEAR(rd.strength(rule), top, 1e-12);
    if (at_top == 1) {
      ++counts->unique;
      // fuzzylite's weighted average of the one rule (w c / w) may round by an ulp.
      ASSERT_NEAR(rd.output, expected, 1e-12) << x[0] << ", " << x[1] << ", " << x[2];
    } else {
      ++counts->tied;
    }
    f->infer_double(x, rf);
    q->infer_double(x, rq);
    if (near_crossover) {
      ++counts->near_crossover;
      continue;
    }
    ASSERT_TRUE(rf.ok() && rq.ok());
    ASSERT_EQ(rf.command, rd.command) << "float at " << x[0] << ", " << x[1] << ", " << x[2];
    ASSERT_EQ(rq.command, rd.command) << "fixed at " << x[0] << ", " << x[1] << ", " << x[2];
  }
}

TEST(FuzzyliteOracle, StrongestRuleShippedFormAndRandomSets) {
  auto r = read_fll_file(std::string(QF_SOURCE_DIR) + "/config/approach_strongest.fll");
  ASSERT_TRUE(r.spec) << (r.errors.empty() ? "" : r.errors[0]);
  StrongestCounts c;
  compare_strongest(*r.spec, 4, &c);
  EXPECT_EQ(c.fired, kSamples);  // clamped and covering its ranges
  std::mt19937_64 rng(20261216);
  for (int k = 0; k < 8; ++k) {
    FlcSpec spec;
    do {
      spec = test::random_spec(rng, /*clamp=*/k % 2 == 0);
    } while (!validate(spec).empty());
    SCOPED_TRACE("random spec " + std::to_string(k));
    compare_strongest(spec, 200 + static_cast<uint64_t>(k), &c);
    if (HasFatalFailure()) return;
  }
  // Both kinds of sample occur: one strongest rule, and several equally strong (min ties
  // two rules whenever a shared input's membership is the smallest).
  EXPECT_GT(c.unique, kSamples);
  EXPECT_GT(c.tied, 100);
  EXPECT_LT(c.near_crossover, c.fired / 10);
}

// The other shipped strongest-rule FLCs of three inputs: the game behaviours' (Block, Shoot).
TEST(FuzzyliteOracle, StrongestRuleGameBehavioursShipped) {
  for (const char* file : {"/config/block.fll", "/config/shoot.fll"}) {
    SCOPED_TRACE(file);
    auto r = read_fll_file(std::string(QF_SOURCE_DIR) + file);
    ASSERT_TRUE(r.spec) << (r.errors.empty() ? "" : r.errors[0]);
    StrongestCounts c;
    compare_strongest(*r.spec, 5, &c);
    if (HasFatalFailure()) return;
    EXPECT_EQ(c.fired, kSamples);  // clamped, no gaps between the sets
  }
}

TEST(FuzzyliteOracle, HandSpecThroughFll) {
  Counts c;
  compare(test::hand_spec(), 3, &c);
  EXPECT_GT(c.fired, 0);
}

}  // namespace
}  // namespace quadfuzz::fuzzy
