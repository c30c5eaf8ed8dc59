// The core's invariant checks: QF_DEMAND stops the program naming the place and the
// condition; QF_ASSERT is evaluated exactly where NDEBUG is not defined.
#include <gtest/gtest.h>

#include "quadfuzz/core/check.hpp"

namespace {

TEST(Check, AFailedDemandAbortsNamingTheCondition) {
  const int n = 3;
  EXPECT_DEATH(QF_DEMAND(n < 2), "test_check.cpp:[0-9]+: check failed: n < 2");
  QF_DEMAND(n > 2);  // holds: nothing happens
}

TEST(Check, AnAssertIsEvaluatedOnlyInDebugBuilds) {
  int evaluated = 0;
  QF_ASSERT(++evaluated > 0);
#ifdef NDEBUG
  EXPECT_EQ(evaluated, 0);
#else
  EXPECT_EQ(evaluated, 1);
  EXPECT_DEATH(QF_ASSERT(evaluated == 2), "check failed: evaluated == 2");
#endif
}

}  // namespace
