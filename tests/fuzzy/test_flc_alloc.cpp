// Inference allocates nothing: a replaced operator new counts allocations during evaluation.
#include <gtest/gtest.h>

#include <random>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/fuzzy/flc.hpp"
#include "test_specs.hpp"

namespace quadfuzz::fuzzy {
namespace {

template <class S>
class NoAlloc : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, Fixed>;
TYPED_TEST_SUITE(NoAlloc, Scalars);

TYPED_TEST(NoAlloc, InferenceDoesNotTouchTheHeap) {
  auto flc = ApproachFlc<TypeParam>::build(test::hand_spec(), nullptr);
  ASSERT_TRUE(flc);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-200, 200);
  std::vector<std::array<double, 3>> inputs(2000);
  for (auto& x : inputs)
    x = {u(rng), u(rng) / 2 + 60, u(rng)};
  inputs[0][0] = std::nan("");
  typename ApproachFlc<TypeParam>::Result r;
  int fired = 0;
  // Sanity: the counter does count (so zero below means zero).
  quadfuzz::test::AllocCounter::start();
  auto* probe = new int(1);
  EXPECT_EQ(quadfuzz::test::AllocCounter::stop(), 1u);
  delete probe;

  quadfuzz::test::AllocCounter::start();
  for (const auto& x : inputs) {
    flc->infer_double(x, r);
    fired += r.ok();
  }
  EXPECT_EQ(quadfuzz::test::AllocCounter::stop(), 0u);
  EXPECT_GT(fired, 100);
}

}  // namespace
}  // namespace quadfuzz::fuzzy
