// Head control: where the camera looks. Tracking keeps the ball (as the local map has it)
// on the camera's axis; scanning sweeps the pan range at two tilts (or at the far one only);
// looking at the goal raises the head toward the goal's remembered bearing (sweeping the horizon if
// unknown); looking at a landmark points the camera along a body-frame direction the caller sets
// (the attacker's landmark glances for the pose). The targets move at a bounded rate, so a mode
// change never jerks the head.
#pragma once

#include "quadfuzz/behaviors/local_map.hpp"
#include "quadfuzz/behaviors/perception.hpp"

namespace quadfuzz::behaviors {

// kScan alternates near and far sweeps (for a ball lost near the paws: it may be under the
// chin); kScanFar sweeps at the far tilt only, from the centre out to the left (the far
// sweep sees the floor from about 0.35 m on, the near one only what is under the chin);
// kScanClose sweeps a narrower arc at the close tilt, from the centre out to the left (a
// ball just lost under the chin, backing off from it).
enum class HeadMode : uint8_t {
  kScan,
  kTrackBall,
  kLookAtGoal,
  kLookAtLandmark,
  kScanFar,
  kScanClose
};
const char* to_string(HeadMode m) noexcept;

struct HeadParams {
  double scan_period_s = 4.0;  // one sweep there and back (2 x 2.9 rad at the slew limit)
  double scan_pan_rad = 1.45;  // sweep amplitude (the pan joint stops at 1.62)
  // The sweeps alternate between the two tilts; standing, the near one sees a ball ahead
  // from 0.27 to 0.64 m, the far one beyond 0.45 m (docs/behaviours.md §1, "The search").
  double scan_tilt_near_rad = -0.7, scan_tilt_far_rad = -0.2;
  // kScanClose: the pan amplitude and the tilt (at the same pan rate as the scan's).
  // Standing, -0.9 rad sees a ball 0.23-0.40 m ahead (the near sweep's -0.7: 0.27-0.63 m).
  double scan_close_pan_rad = 0.9, scan_tilt_close_rad = -0.9;
  double max_rate_rad_s = 1.5;  // slew limit: faster head swings (4 rad/s) tip the robot in ODE
  double min_tilt_rad = -1.35, max_tilt_rad = 0.05;  // the joints' ranges (docs/architecture.md §7)
  double max_pan_rad = 1.6;
  // The scan's first sweep the far one, from the centre out (a goalie looking for a shot
  // coming; the attacker looks near its paws first).
  bool scan_far_first = false;
  friend bool operator==(const HeadParams&, const HeadParams&) = default;
};

class HeadController {
 public:
  explicit HeadController(const HeadParams& p = {}) noexcept : p_(p) {}
  /// Targets after dt_s in `mode`; `mode_time_s` is the time since the mode began.
  HeadAngles step(HeadMode mode, double mode_time_s, const LocalMap& map, double dt_s) noexcept;
  void reset(const HeadAngles& start) noexcept { target_ = start; }
  /// The direction (body frame) kLookAtLandmark points the camera along.
  void set_landmark(const Direction& in_body) noexcept { landmark_ = in_body; }
  const HeadAngles& target() const noexcept { return target_; }

 private:
  HeadParams p_;
  HeadAngles target_;
  Direction landmark_;
};

}  // namespace quadfuzz::behaviors
