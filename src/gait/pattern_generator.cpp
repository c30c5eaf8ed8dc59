#include "quadfuzz/gait/pattern_generator.hpp"

namespace quadfuzz::gait {

PatternGenerator::PatternGenerator(int cycle_ticks, GaitPattern pattern) noexcept
    : cycle_ticks_(cycle_ticks < 4 ? 4 : cycle_ticks), pattern_(pattern) {
  const int half = cycle_ticks_ / 2, quarter = cycle_ticks_ / 4;
  if (pattern_ == GaitPattern::kTrot) {
    offset_ = {0, half, half, 0};  // LF & RH together, RF & LH half a cycle later
  } else {
    // Lateral-sequence walk: LH, LF, RH, RF. A leg's stance starts when its tick wraps;
    // offsets are added, so a larger offset starts earlier.
    offset_[static_cast<size_t>(index(Leg::kLeftHind))] = 0;
    offset_[static_cast<size_t>(index(Leg::kLeftFront))] = cycle_ticks_ - quarter;
    offset_[static_cast<size_t>(index(Leg::kRightHind))] = cycle_ticks_ - 2 * quarter;
    offset_[static_cast<size_t>(index(Leg::kRightFront))] = cycle_ticks_ - 3 * quarter;
  }
}

}  // namespace quadfuzz::gait
