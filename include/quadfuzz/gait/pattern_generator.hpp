// The gait's clock: an integer tick counter (no wall clock), a cycle length in ticks and a
// phase offset per leg (STYLE.md: a gait is a table of per-leg offsets advanced by a tick).
#pragma once

#include <array>
#include <cstdint>

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::gait {

enum class GaitPattern : uint8_t {
  kTrot,  // diagonal legs in phase, the two pairs half a cycle apart
  kWalk,  // one leg at a time: LH, LF, RH, RF, a quarter cycle apart
};

class PatternGenerator {
 public:
  /// cycle_ticks >= 4 (so the walk's quarter offsets are whole ticks).
  PatternGenerator(int cycle_ticks, GaitPattern pattern) noexcept;

  void advance() noexcept { ++tick_; }
  int64_t tick() const noexcept { return tick_; }
  int cycle_ticks() const noexcept { return cycle_ticks_; }
  GaitPattern pattern() const noexcept { return pattern_; }
  /// The leg's tick within its own cycle, 0 .. cycle_ticks - 1 (its stance starts at 0).
  int leg_tick(Leg l) const noexcept { return leg_tick_at(l, tick_); }
  /// The same at another tick of the gait's clock.
  int leg_tick_at(Leg l, int64_t tick) const noexcept {
    return static_cast<int>((tick + offset_[static_cast<size_t>(index(l))]) % cycle_ticks_);
  }
  /// The leg's phase in [0, 1).
  double phase(Leg l) const noexcept {
    return static_cast<double>(leg_tick(l)) / static_cast<double>(cycle_ticks_);
  }
  int offset_ticks(Leg l) const noexcept { return offset_[static_cast<size_t>(index(l))]; }

 private:
  int cycle_ticks_;
  GaitPattern pattern_;
  int64_t tick_ = 0;
  std::array<int, kNumLegs> offset_{};
};

}  // namespace quadfuzz::gait
