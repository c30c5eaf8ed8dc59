#include "quadfuzz/behaviors/head_control.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::behaviors {
namespace {

double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

// The scans' pan wave at time t: a triangle -1..1..-1 over one period, at -1 at t = 0.
double sweep_wave(double t, double period) {
  const double phase = std::fmod(std::fmax(t, 0.0), period) / (period / 2);  // 0..2
  return phase < 1 ? 2 * phase - 1 : 3 - 2 * phase;
}

// The same wave started where it crosses the centre rising (out to the left first).
double centre_out_wave(double t, double period) {
  return period > 0 ? sweep_wave(std::fmax(t, 0.0) + 0.25 * period, period) : 0.0;
}

}  // namespace

const char* to_string(HeadMode m) noexcept {
  switch (m) {
    case HeadMode::kScan:
      return "scan";
    case HeadMode::kTrackBall:
      return "track-ball";
    case HeadMode::kLookAtGoal:
      return "look-at-goal";
    case HeadMode::kLookAtLandmark:
      return "look-at-landmark";
    case HeadMode::kScanFar:
      return "scan-far";
    case HeadMode::kScanClose:
      return "scan-close";
  }
  return "?";
}

HeadAngles HeadController::step(HeadMode mode, double t, const LocalMap& map,
                                double dt_s) noexcept {
  HeadAngles want = target_;
  want.nod_rad = 0;
  switch (mode) {
    case HeadMode::kScan: {
      // A triangle wave in pan; the tilt alternates between near and far sweeps. Far first:
      // started where the wave crosses the centre rising, in a far sweep.
      if (p_.scan_far_first) t += 1.25 * p_.scan_period_s;
      const bool far = std::fmod(std::fmax(t, 0.0), 2 * p_.scan_period_s) >= p_.scan_period_s;
      want.pan_rad = p_.scan_pan_rad * sweep_wave(t, p_.scan_period_s);
      want.tilt_rad = far ? p_.scan_tilt_far_rad : p_.scan_tilt_near_rad;
      break;
    }
    case HeadMode::kScanFar:  // the wave from the centre rising, at the far tilt only
      want.pan_rad = p_.scan_pan_rad * centre_out_wave(t, p_.scan_period_s);
      want.tilt_rad = p_.scan_tilt_far_rad;
      break;
    case HeadMode::kScanClose: {  // the same, at the scan's pan rate over the narrower arc
      const double period = p_.scan_period_s * std::fabs(p_.scan_close_pan_rad) /
                            std::fmax(std::fabs(p_.scan_pan_rad), 1e-6);
      want.pan_rad = p_.scan_close_pan_rad * centre_out_wave(t, period);
      want.tilt_rad = p_.scan_tilt_close_rad;
      break;
    }
    case HeadMode::kTrackBall:
      if (map.ball().known) want = point_head(map.ball_from_camera(target_), 0);
      break;
    case HeadMode::kLookAtGoal:
      if (map.goal().known) {
        want = point_head({map.goal().bearing_rad(), 0.0}, 0);
      } else {  // sweep the horizon: out to the left, across to the right, back to centre
        const double p = std::fmod(std::fmax(t, 0.0), p_.scan_period_s) / p_.scan_period_s;
        const double tri = p < 0.25 ? 4 * p : (p < 0.75 ? 2 - 4 * p : 4 * p - 4);
        want = {0.0, p_.scan_pan_rad * tri, 0.0};
      }
      break;
    case HeadMode::kLookAtLandmark:
      want = point_head(landmark_, 0);
      break;
  }
  if (!std::isfinite(want.tilt_rad) || !std::isfinite(want.pan_rad)) want = target_;
  want.tilt_rad = std::clamp(want.tilt_rad, p_.min_tilt_rad, p_.max_tilt_rad);
  want.pan_rad = std::clamp(want.pan_rad, -p_.max_pan_rad, p_.max_pan_rad);
  const double m = p_.max_rate_rad_s * dt_s;
  target_.tilt_rad = approach(target_.tilt_rad, want.tilt_rad, m);
  target_.pan_rad = approach(target_.pan_rad, want.pan_rad, m);
  target_.nod_rad = approach(target_.nod_rad, want.nod_rad, m);
  return target_;
}

}  // namespace quadfuzz::behaviors
