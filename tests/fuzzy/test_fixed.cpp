// The Q16.16 type: conversions, saturation, rounding, and a sweep against double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "quadfuzz/fuzzy/fixed.hpp"

namespace quadfuzz::fuzzy {
namespace {

constexpr double kQ = 1.0 / 65536.0;

TEST(Fixed, ConversionsRoundToNearestAndSaturate) {
  EXPECT_EQ(Fixed::from_double(1.0).raw(), 65536);
  EXPECT_EQ(Fixed::from_double(-1.5).raw(), -98304);
  EXPECT_EQ(Fixed::from_double(0.4 * kQ).raw(), 0);
  EXPECT_EQ(Fixed::from_double(0.6 * kQ).raw(), 1);
  EXPECT_EQ(Fixed::from_double(1e9), Fixed::max());
  EXPECT_EQ(Fixed::from_double(-1e9), Fixed::min());
  EXPECT_EQ(Fixed::from_double(std::numeric_limits<double>::infinity()), Fixed::max());
  EXPECT_EQ(Fixed::from_double(-std::numeric_limits<double>::infinity()), Fixed::min());
  EXPECT_EQ(Fixed::from_double(std::nan("")).raw(), 0);
  EXPECT_EQ(Fixed::max().to_double(), 32767.0 + 65535.0 * kQ);
  EXPECT_EQ(Fixed::min().to_double(), -32768.0);
  EXPECT_EQ(Fixed::from_int(7).to_double(), 7.0);
  EXPECT_EQ(Fixed::from_int(40000), Fixed::max());
}

TEST(Fixed, ArithmeticSaturatesInsteadOfWrapping) {
  EXPECT_EQ(Fixed::max() + Fixed::epsilon(), Fixed::max());
  EXPECT_EQ(Fixed::min() - Fixed::epsilon(), Fixed::min());
  EXPECT_EQ(-Fixed::min(), Fixed::max());
  EXPECT_EQ(Fixed::from_int(200) * Fixed::from_int(200), Fixed::max());
  EXPECT_EQ(Fixed::from_int(-200) * Fixed::from_int(200), Fixed::min());
  EXPECT_EQ(Fixed::from_int(1) / Fixed{}, Fixed::max());
  EXPECT_EQ(Fixed::from_int(-1) / Fixed{}, Fixed::min());
  EXPECT_EQ(Fixed{} / Fixed{}, Fixed{});
  EXPECT_EQ(Fixed::from_int(30000) / Fixed::from_double(0.5), Fixed::max());
}

TEST(Fixed, RawBoundaries) {
  const Fixed half = Fixed::from_raw(1 << 15);
  EXPECT_EQ((half * Fixed::epsilon()).raw(), 1);                // 0.5 LSB rounds up
  EXPECT_EQ((half * -Fixed::epsilon()).raw(), 0);               // -0.5 LSB rounds up to 0
  EXPECT_EQ((Fixed::epsilon() / Fixed::from_int(2)).raw(), 1);  // ties away from zero
  EXPECT_EQ((-Fixed::epsilon() / Fixed::from_int(2)).raw(), -1);
  EXPECT_EQ((Fixed::epsilon() / Fixed::from_int(3)).raw(), 0);
  EXPECT_LT(Fixed::min(), Fixed::max());
  EXPECT_EQ(Fixed::div_round(7, -2), -4);
  EXPECT_EQ(Fixed::div_round(-7, 2), -4);
  EXPECT_EQ(Fixed::div_round(6, 4), 2);
}

// Every operation is the correctly rounded double result, or the saturated end.
TEST(Fixed, SweepAgainstDouble) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-300, 300);
  for (int n = 0; n < 100000; ++n) {
    const Fixed a = Fixed::from_double(u(rng)), b = Fixed::from_double(u(rng) / 10);
    const double da = a.to_double(), db = b.to_double();
    auto expect = [&](Fixed got, double exact, const char* op) {
      const double clamped = std::clamp(exact, Fixed::min().to_double(), Fixed::max().to_double());
      ASSERT_LE(std::fabs(got.to_double() - clamped), 0.5 * kQ + 1e-12)
          << op << " " << da << " " << db;
    };
    expect(a + b, da + db, "+");
    expect(a - b, da - db, "-");
    expect(a * b, da * db, "*");
    if (b.raw() != 0) expect(a / b, da / db, "/");
  }
}

}  // namespace
}  // namespace quadfuzz::fuzzy
