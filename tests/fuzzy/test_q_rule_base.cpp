#include <gtest/gtest.h>

#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/q_rule_base.hpp"
#include "test_specs.hpp"

namespace quadfuzz::fuzzy {
namespace {

TEST(QRuleBase, GreedyConsequentAndConversion) {
  const FlcSpec base = test::hand_spec();
  QRuleBase qb(base, -1.0);
  EXPECT_EQ(qb.num_rules(), 27);
  EXPECT_EQ(qb.num_actions(), 7);
  EXPECT_EQ(qb.greedy(5), 0);  // all equal: the lower index
  EXPECT_EQ(qb.max_q(5), -1.0);
  qb.q(5, 3) = 2.5;
  qb.q(5, 6) = 2.0;
  qb.q(26, 6) = 0.5;
  EXPECT_EQ(qb.greedy(5), 3);
  EXPECT_EQ(qb.max_q(5), 2.5);
  const FlcSpec learned = qb.to_spec();
  EXPECT_TRUE(validate(learned).empty());
  EXPECT_EQ(learned.rules[5], 3);
  EXPECT_EQ(learned.rules[26], 6);
  EXPECT_EQ(learned.rules[0], 0);
  EXPECT_EQ(learned.inputs, base.inputs);  // membership functions untouched
  auto flc = ApproachFlc<double>::build(learned, nullptr);
  ASSERT_TRUE(flc);
  EXPECT_EQ(flc->consequent(5), 3);
}

}  // namespace
}  // namespace quadfuzz::fuzzy
