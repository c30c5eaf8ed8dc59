// Hand-computed inferences of hand_spec() (test_specs.hpp), for double, float and Fixed,
// plus validation and the documented edge behaviour (breakpoints, shoulders, NaN, inf).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadfuzz/fuzzy/flc.hpp"
#include "test_specs.hpp"

namespace quadfuzz::fuzzy {
namespace {

enum Cmd { MF, LF, RF, LT, RT, BACKWARD, STOP };

template <class S>
class HandCase : public ::testing::Test {
 protected:
  using Engine = ApproachFlc<S>;
  using Ops = ScalarOps<S>;
  // Hand values are multiples of 1/40 or simple fractions: exact in double, within a few
  // rounding steps in float (2^-24 relative) and Fixed (2^-16 absolute per operation).
  static double tol() {
    if constexpr (std::is_same_v<S, double>) return 1e-15;
    if constexpr (std::is_same_v<S, float>) return 1e-6;
    return 8.0 / 65536.0;
  }
  typename Engine::Result run(double theta, double size, double alpha, bool clamp = false,
                              Conjunction conj = Conjunction::kMinimum) {
    FlcSpec spec = test::hand_spec();
    spec.clamp_inputs = clamp;
    spec.conjunction = conj;
    std::vector<std::string> errors;
    auto flc = Engine::build(spec, &errors);
    EXPECT_TRUE(flc.has_value()) << (errors.empty() ? "" : errors[0]);
    typename Engine::Result r;
    flc->infer_double({theta, size, alpha}, r);
    return r;
  }
  static double d(S v) { return Ops::to_double(v); }
};
using Scalars = ::testing::Types<double, float, Fixed>;
TYPED_TEST_SUITE(HandCase, Scalars);

// theta -12.5: Right (0+12.5)/25 = .5, Zero (-12.5+25)/25 = .5; size 16: Small (22-16)/12 = .5,
// Middle (16-10)/12 = .5; alpha 20: Zero (40-20)/40 = .5, Left 20/40 = .5. Eight rules at .5:
// Right x {Small,Middle} x {Zero,Left} -> RF (4x -1); Zero,Small,* -> MF (2x 0);
// Zero,Middle,Zero -> MF; Zero,Middle,Left -> LF (+1). o = .5(-4 + 1) / 4 = -0.375 -> MF.
TYPED_TEST(HandCase, MidSlopeEightRules) {
  const auto r = this->run(-12.5, 16, 20);
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.num_fired, 8);
  EXPECT_NEAR(this->d(r.strength_sum), 4.0, this->tol());
  EXPECT_NEAR(this->d(r.output), -0.375, this->tol());
  EXPECT_EQ(r.command, MF);
  // rule (Right, Small, Zero) = 0*9 + 0*3 + 1
  EXPECT_NEAR(this->d(r.strength(1)), 0.5, this->tol());
  EXPECT_EQ(this->d(r.strength(26)), 0.0);  // (Left, Large, Left) did not fire
}

// Exact breakpoints: theta -25 is c of Right (1) and a of Zero (0); size 22 is d of Small (0)
// and b of Middle (1); alpha 0 is d of Right (0), b == c of Zero (1), a of Left (0).
// One rule: (Right, Middle, Zero) -> RF, o = -1.
TYPED_TEST(HandCase, ExactBreakpointsFireOneRule) {
  const auto r = this->run(-25, 22, 0);
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  ASSERT_EQ(r.num_fired, 1);
  EXPECT_EQ(r.fired_rule[0], 0 * 9 + 1 * 3 + 1);
  EXPECT_EQ(this->d(r.fired_strength[0]), 1.0);
  EXPECT_EQ(this->d(r.output), -1.0);
  EXPECT_EQ(r.command, RF);
}

// Left shoulder (a == b == -90 of theta Right): 1 at x == a, 0 just below it.
TYPED_TEST(HandCase, LeftShoulderIsAStepAtA) {
  auto r = this->run(-90, 50, 0);  // Right=1, Large=1, Zero=1 -> RT
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.num_fired, 1);
  EXPECT_EQ(r.command, RT);
  EXPECT_EQ(this->d(r.output), -2.0);
  r = this->run(-90.01, 50, 0);  // below the range: no theta set is active
  EXPECT_EQ(r.status, InferenceStatus::kNoRuleFired);
  r = this->run(-90.01, 50, 0, /*clamp=*/true);  // clamped to -90
  EXPECT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.command, RT);
}

// Right shoulder (c == d == 120 of size Large): 1 up to and including d, 0 beyond.
TYPED_TEST(HandCase, RightShoulderIncludesD) {
  auto r = this->run(0, 120, 0);  // Zero, Large, Zero -> STOP
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.command, STOP);
  EXPECT_EQ(this->d(r.output), 3.0);
  r = this->run(0, 120.01, 0);
  EXPECT_EQ(r.status, InferenceStatus::kNoRuleFired);
}

// Sum of strengths 0: a reported state with no output and no command, never NaN.
TYPED_TEST(HandCase, NoRuleFiredIsReported) {
  const auto r = this->run(0, -5, 0);  // size below every set
  EXPECT_EQ(r.status, InferenceStatus::kNoRuleFired);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.num_fired, 0);
  EXPECT_EQ(r.command, -1);
  EXPECT_EQ(this->d(r.output), 0.0);
  EXPECT_FALSE(std::isnan(this->d(r.output)));
}

TYPED_TEST(HandCase, NanIsAFaultInfinityFollowsTheTrapezoid) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto r = this->run(nan, 16, 20);
  EXPECT_EQ(r.status, InferenceStatus::kFault);
  EXPECT_EQ(r.command, -1);
  EXPECT_EQ(this->run(0, 16, nan, true).status, InferenceStatus::kFault);
  EXPECT_EQ(this->run(inf, 16, 20).status, InferenceStatus::kNoRuleFired);
  EXPECT_EQ(this->run(0, 16, -inf).status, InferenceStatus::kNoRuleFired);
  r = this->run(inf, 50, 0, /*clamp=*/true);  // clamped to 90: Left, Large -> LT
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.command, LT);
}

// Different strengths: theta -5: Right .2, Zero .8; size 16: .5/.5; alpha 20: .5/.5.
// Minimum: 4 Right rules at .2 (RF), Zero rules at .5 (MF x3, LF x1):
//   o = (.2 * 4 * -1 + .5 * 1) / (.8 + 2) = -0.3 / 2.8.
// Product: Right rules .05 (RF x4), Zero rules .2 (MF x3, LF x1): o = (-.2 + .2) / 1 = 0.
TYPED_TEST(HandCase, MinimumAndProductConjunction) {
  auto r = this->run(-5, 16, 20);
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_EQ(r.num_fired, 8);
  EXPECT_NEAR(this->d(r.output), -0.3 / 2.8, this->tol());
  EXPECT_NEAR(this->d(r.strength_sum), 2.8, this->tol());
  EXPECT_EQ(r.command, MF);
  r = this->run(-5, 16, 20, false, Conjunction::kProduct);
  ASSERT_EQ(r.status, InferenceStatus::kOk);
  EXPECT_NEAR(this->d(r.output), 0.0, this->tol());
  EXPECT_NEAR(this->d(r.strength_sum), 1.0, this->tol());
  EXPECT_NEAR(this->d(r.strength(0 * 9 + 0 * 3 + 1)), 0.05, this->tol());
}

TYPED_TEST(HandCase, NearestSingletonDecodesTheCommand) {
  auto flc = TestFixture::Engine::build(test::hand_spec(), nullptr);
  ASSERT_TRUE(flc);
  using Ops = ScalarOps<TypeParam>;
  EXPECT_EQ(flc->nearest_output(Ops::from_double(-1.6)), RT);
  EXPECT_EQ(flc->nearest_output(Ops::from_double(-1.4)), RF);
  EXPECT_EQ(flc->nearest_output(Ops::from_double(0.5)), MF);  // tie MF/LF: the lower index
  EXPECT_EQ(flc->nearest_output(Ops::from_double(3.6)), BACKWARD);
  EXPECT_EQ(flc->nearest_output(Ops::from_double(2.6)), STOP);
}

TEST(Validation, NamesVariableSetAndCondition) {
  FlcSpec s = test::hand_spec();
  s.inputs[1].sets[1].shape = {10, 30, 22, 45};  // b > c
  auto errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "input 'size' set 'Middle': b <= c broken (b=30 > c=22)");
  EXPECT_EQ(errors[0].input, 1);
  EXPECT_EQ(errors[0].set, 1);

  s = test::hand_spec();
  s.inputs[0].sets[2].shape = {95, 100, 110, 120};  // beyond the range [-90, 90]
  errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("input 'theta' set 'Left': support [95, 120] does not meet"),
            std::string::npos)
      << errors[0].message;

  s = test::hand_spec();
  s.inputs[2].sets[0].shape.a = std::numeric_limits<double>::quiet_NaN();
  errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "input 'alpha' set 'Right': vertices must be finite");

  s = test::hand_spec();
  s.outputs[6].value = 4;  // STOP == BACKWARD
  errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("singleton 'STOP': value 4 is not distinct"), std::string::npos);

  s = test::hand_spec();
  s.rules[13] = -1;
  errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "rule table: no rule for cell rule 13 (theta is Zero and size is Middle and alpha is "
            "Zero) (one consequent per cell expected)");
  EXPECT_EQ(errors[0].rule, 13);

  s = test::hand_spec();
  s.rules.pop_back();
  errors = validate(s);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].message, "rule table: 26 rules given, 27 expected (one consequent per cell)");

  s = test::hand_spec();
  s.output_max = std::numeric_limits<double>::quiet_NaN();
  errors = validate(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "output 'command': range must be finite with min <= max (got -2 .. nan)");

  s = test::hand_spec();
  s.inputs[0].min = 90;
  errors = validate(s);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].message.find("input 'theta': range min < max expected"), std::string::npos);
}

TEST(Build, RejectsWrongShapeAndUnrepresentableValues) {
  std::vector<std::string> errors;
  EXPECT_FALSE((Flc<double, 2, 7>::build(test::hand_spec(), &errors)));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("3 inputs, this engine takes 2"), std::string::npos);

  FlcSpec s = test::hand_spec();
  s.inputs[1].max = 40000;  // beyond Q16.16's 32767.99998
  s.inputs[1].sets[2].shape = {30, 45, 40000, 40000};
  errors.clear();
  EXPECT_TRUE(ApproachFlc<double>::build(s, &errors));
  EXPECT_FALSE(ApproachFlc<Fixed>::build(s, &errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("input 'size' max: value out of the scalar type's range"),
            std::string::npos)
      << errors[0];
}

}  // namespace
}  // namespace quadfuzz::fuzzy
