// The number types the fuzzy engine is instantiated for, and the few operations it needs
// from each: double, float and Q16.16 fixed point. Everything here is noexcept and
// allocation-free.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadfuzz/fuzzy/fixed.hpp"

namespace quadfuzz::fuzzy {

template <class S>
struct ScalarOps;

/// Floating point: memberships use a precomputed reciprocal of each slope's width.
template <class F>
struct FloatOps {
  using Scalar = F;
  using Slope = F;  // 1 / width
  using Acc = F;    // accumulator of sums
  static Scalar from_double(double v) noexcept { return static_cast<F>(v); }
  static double to_double(Scalar v) noexcept { return static_cast<double>(v); }
  static bool is_nan(Scalar v) noexcept { return std::isnan(v); }
  static constexpr Scalar zero() noexcept { return F(0); }
  static constexpr Scalar one() noexcept { return F(1); }
  static Slope slope(Scalar lo, Scalar hi) noexcept { return hi > lo ? F(1) / (hi - lo) : F(0); }
  /// Membership on a slope: (hi - lo) / width, for lo <= hi < lo + width.
  static Scalar ramp(Scalar hi, Scalar lo, Slope s) noexcept { return (hi - lo) * s; }
  static Scalar mul(Scalar a, Scalar b) noexcept { return a * b; }
  static void accumulate(Acc& sum_w, Acc& sum_wc, Scalar w, Scalar c) noexcept {
    sum_w += w;
    sum_wc += w * c;
  }
  static Scalar ratio(Acc num, Acc den) noexcept { return num / den; }
  static Scalar sum(Acc v) noexcept { return v; }
};

template <>
struct ScalarOps<double> : FloatOps<double> {};
template <>
struct ScalarOps<float> : FloatOps<float> {};

/// Q16.16: a slope is the width's reciprocal scaled by 2^48 (so delta / width keeps ~32
/// significant bits); sums are kept in int64 raw units, the output divided once.
template <>
struct ScalarOps<Fixed> {
  using Scalar = Fixed;
  using Slope = int64_t;  // round(2^48 / width_raw)
  using Acc = int64_t;    // raw units (sum_wc: 2^-32 units)
  static Scalar from_double(double v) noexcept { return Fixed::from_double(v); }
  static double to_double(Scalar v) noexcept { return v.to_double(); }
  static bool is_nan(Scalar) noexcept { return false; }
  static constexpr Scalar zero() noexcept { return Fixed{}; }
  static constexpr Scalar one() noexcept { return Fixed::from_raw(Fixed::kOneRaw); }
  static Slope slope(Scalar lo, Scalar hi) noexcept {
    const int64_t width = int64_t{hi.raw()} - lo.raw();
    return width > 0 ? Fixed::div_round(int64_t{1} << 48, width) : 0;
  }
  static Scalar ramp(Scalar hi, Scalar lo, Slope s) noexcept {
    // 0 <= delta < width <= 2^32, so delta * s < 2^48 + 2^31: no overflow. The rounded
    // result is at most one (capped, as the reciprocal's rounding could reach it).
    const int64_t delta = int64_t{hi.raw()} - lo.raw();
    const int64_t raw = (delta * s + (int64_t{1} << 31)) >> 32;
    return Fixed::from_raw(static_cast<Fixed::Raw>(raw < Fixed::kOneRaw ? raw : Fixed::kOneRaw));
  }
  static Scalar mul(Scalar a, Scalar b) noexcept { return a * b; }
  static void accumulate(Acc& sum_w, Acc& sum_wc, Scalar w, Scalar c) noexcept {
    sum_w += w.raw();
    sum_wc += int64_t{w.raw()} * c.raw();
  }
  /// den > 0 (some rule fired). num is in 2^-32 units, den in 2^-16: num / den is the
  /// output in 2^-16 units, rounded to nearest (ties away from zero; division truncates).
  /// The result is a weighted mean of singletons, so it is in range: no saturation needed.
  static Scalar ratio(Acc num, Acc den) noexcept {
    const Acc half = den / 2;
    return Fixed::from_raw(static_cast<Fixed::Raw>((num + (num >= 0 ? half : -half)) / den));
  }
  /// A sum of at most 32767 strengths <= 1 fits the raw range (kMaxRules is asserted so).
  static Scalar sum(Acc raw) noexcept { return Fixed::from_raw(static_cast<Fixed::Raw>(raw)); }
};

}  // namespace quadfuzz::fuzzy
