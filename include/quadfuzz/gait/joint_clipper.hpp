// The stage between the gait (and the head aiming) and the actuators: every target is held
// within its joint's limits and may move at most max_speed * tick per tick. Clips are
// counted. A non-finite target keeps the previous output (and counts as a clip).
#pragma once

#include <cstdint>

#include "quadfuzz/gait/robot_model.hpp"

namespace quadfuzz::gait {

struct ClipStats {
  uint32_t limit_clips = 0;  // targets moved into their joint range
  uint32_t rate_clips = 0;   // targets slowed to the rate limit
  uint32_t non_finite = 0;   // NaN/inf targets replaced by the previous output
};

class JointClipper {
 public:
  JointClipper(const RobotModel& model, double tick_s) noexcept;

  /// Sets the previous output (e.g. the measured pose at start-up), clamped to the limits.
  void reset(const JointArray& current) noexcept;
  /// Clips one tick's targets; returns how many joints were clipped this tick.
  int clip(const JointArray& target, JointArray& out) noexcept;
  const ClipStats& stats() const noexcept { return stats_; }
  const JointArray& last() const noexcept { return last_; }
  double max_step_rad(int joint) const noexcept { return max_step_[static_cast<size_t>(joint)]; }

 private:
  JointArray lo_{}, hi_{}, max_step_{};
  JointArray last_{};
  ClipStats stats_;
};

}  // namespace quadfuzz::gait
