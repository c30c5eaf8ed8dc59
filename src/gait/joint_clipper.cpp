#include "quadfuzz/gait/joint_clipper.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::gait {

JointClipper::JointClipper(const RobotModel& model, double tick_s) noexcept {
  for (int j = 0; j < kNumJoints; ++j) {
    const JointLimit lim = model.limit(j);
    const auto i = static_cast<size_t>(j);
    lo_[i] = lim.min_rad;
    hi_[i] = lim.max_rad;
    max_step_[i] = lim.max_speed_rad_s * tick_s;
    last_[i] = std::clamp(0.0, lo_[i], hi_[i]);
  }
}

void JointClipper::reset(const JointArray& current) noexcept {
  for (size_t i = 0; i < last_.size(); ++i)
    last_[i] = std::isfinite(current[i]) ? std::clamp(current[i], lo_[i], hi_[i])
                                         : std::clamp(0.0, lo_[i], hi_[i]);
}

int JointClipper::clip(const JointArray& target, JointArray& out) noexcept {
  int clipped = 0;
  for (size_t i = 0; i < target.size(); ++i) {
    double t = target[i];
    bool was_clipped = false;
    if (!std::isfinite(t)) {
      ++stats_.non_finite;
      out[i] = last_[i];
      ++clipped;
      continue;
    }
    if (t < lo_[i] || t > hi_[i]) {
      t = std::clamp(t, lo_[i], hi_[i]);
      ++stats_.limit_clips;
      was_clipped = true;
    }
    const double step = t - last_[i];
    if (step > max_step_[i] || step < -max_step_[i]) {
      t = last_[i] + (step > 0 ? max_step_[i] : -max_step_[i]);
      ++stats_.rate_clips;
      was_clipped = true;
    }
    out[i] = t;
    last_[i] = t;
    clipped += was_clipped;
  }
  return clipped;
}

}  // namespace quadfuzz::gait
