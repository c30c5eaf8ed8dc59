// Q16.16 fixed-point number: int32 raw value, 16 fraction bits, saturating arithmetic
// with 64-bit intermediates and round-to-nearest. Explicit conversions only.
//
// Range: [-32768, 32767.99998474] (raw INT32_MIN..INT32_MAX); step 2^-16 = 1.52587890625e-5.
// Results outside the range saturate to the nearest end; nothing wraps, nothing traps.
// from_double(NaN) is 0: callers at the edge check NaN before converting (the FLC does).
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>

namespace quadfuzz::fuzzy {

class Fixed {
 public:
  using Raw = int32_t;
  static constexpr int kFracBits = 16;
  static constexpr Raw kOneRaw = Raw{1} << kFracBits;
  static_assert(kFracBits > 0 && kFracBits < 31, "Q16.16 needs 0 < fraction bits < 31");

  constexpr Fixed() noexcept = default;
  static constexpr Fixed from_raw(Raw raw) noexcept {
    Fixed f;
    f.raw_ = raw;
    return f;
  }
  static constexpr Fixed from_int(int v) noexcept { return from_wide(int64_t{v} * kOneRaw); }
  /// Round to nearest, saturating; NaN gives 0 (see the header comment).
  static Fixed from_double(double v) noexcept {
    if (std::isnan(v)) return Fixed{};
    const double scaled = v * static_cast<double>(kOneRaw);
    if (scaled >= static_cast<double>(std::numeric_limits<Raw>::max())) return max();
    if (scaled <= static_cast<double>(std::numeric_limits<Raw>::min())) return min();
    return from_raw(static_cast<Raw>(std::lround(scaled)));
  }
  static constexpr Fixed max() noexcept { return from_raw(std::numeric_limits<Raw>::max()); }
  static constexpr Fixed min() noexcept { return from_raw(std::numeric_limits<Raw>::min()); }
  static constexpr Fixed epsilon() noexcept { return from_raw(1); }

  constexpr Raw raw() const noexcept { return raw_; }
  constexpr double to_double() const noexcept {
    return static_cast<double>(raw_) / static_cast<double>(kOneRaw);
  }
  explicit constexpr operator double() const noexcept { return to_double(); }

  /// Saturates a wide raw value into range.
  static constexpr Fixed from_wide(int64_t wide) noexcept {
    if (wide > std::numeric_limits<Raw>::max()) return max();
    if (wide < std::numeric_limits<Raw>::min()) return min();
    return from_raw(static_cast<Raw>(wide));
  }

  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    return from_wide(int64_t{a.raw_} + b.raw_);
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    return from_wide(int64_t{a.raw_} - b.raw_);
  }
  friend constexpr Fixed operator-(Fixed a) noexcept { return from_wide(-int64_t{a.raw_}); }
  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    // Round to nearest (ties up): add half an LSB, then an arithmetic (flooring) shift.
    return from_wide((int64_t{a.raw_} * b.raw_ + (int64_t{1} << (kFracBits - 1))) >> kFracBits);
  }
  /// Division rounds to nearest; x / 0 saturates to the sign of x (0 / 0 is 0).
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept {
    return from_wide(div_round(int64_t{a.raw_} * kOneRaw, b.raw_));
  }
  constexpr Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  constexpr Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  constexpr Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }

  friend constexpr bool operator==(Fixed a, Fixed b) noexcept = default;
  friend constexpr auto operator<=>(Fixed a, Fixed b) noexcept = default;

  /// Rounded-to-nearest integer division of 64-bit values (ties away from zero);
  /// a zero divisor gives the saturated sign of the dividend.
  static constexpr int64_t div_round(int64_t num, int64_t den) noexcept {
    if (den == 0) {
      return num > 0 ? std::numeric_limits<int64_t>::max()
                     : (num < 0 ? std::numeric_limits<int64_t>::min() : 0);
    }
    if (den < 0) {
      num = -num;
      den = -den;
    }
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
  }

 private:
  Raw raw_ = 0;
};

}  // namespace quadfuzz::fuzzy
