// Closed-form inverse and forward kinematics of one three-joint leg (robot_model.hpp).
//
// In the leg frame (at the shoulder, mirrored so every leg is a front-left leg):
//   p = Ry(-q1) * Rx(q2) * ( (e, 0, -L1) + Ry(q3) * (0, 0, -L2) )
// with Ry(a) rotating +z toward +x, e the knee offset, L1 the thigh, L2 the lower leg.
// IK: |p| fixes the knee (two branches: the folding one is tried first), then the
// abductor from p.y (asin's branch, then its mirror beyond 90 deg), then the rotator from
// the x-z angle. Every
// candidate is checked against the joint limits; none within them is "unreachable".
#pragma once

#include <optional>

#include "quadfuzz/gait/robot_model.hpp"

namespace quadfuzz::gait {

enum class IkStatus : uint8_t {
  kOk,
  kTooFar,         // beyond the leg's reach (or too close to the shoulder)
  kAbductorRange,  // sideways offset larger than the leg can swing to
  kJointLimits,    // geometric solutions exist, none within the joint limits
  kNotFinite,      // NaN or inf target
};
const char* to_string(IkStatus s) noexcept;

struct IkResult {
  IkStatus status = IkStatus::kNotFinite;
  LegAngles q{};  // valid only if status == kOk; joint-value convention (robot_model.hpp)
  bool ok() const noexcept { return status == IkStatus::kOk; }
};

class LegKinematics {
 public:
  LegKinematics(const RobotModel& model, Leg leg) noexcept;

  /// Paw position (body frame, m) -> joint values. noexcept, no heap.
  IkResult inverse(const Vec3& paw_body) const noexcept;
  /// Joint values -> paw position (body frame, m).
  Vec3 forward(const LegAngles& q) const noexcept;
  /// Joint values within this leg's limits.
  bool within_limits(const LegAngles& q) const noexcept;

  Leg leg() const noexcept { return leg_; }

 private:
  Vec3 to_local(const Vec3& body) const noexcept;
  Vec3 to_body(const Vec3& local) const noexcept;
  Leg leg_;
  LegGeometry g_;
  Vec3 shoulder_;
  double sx_, sy_;            // mirror signs: x for hind legs, y for right legs
  JointLimit j1_, j2_, j3_;   // in joint-value convention for this leg
  double knee_r_, knee_phi_;  // hypot(L1, e) and atan2(e, L1): the knee's effective thigh
};

}  // namespace quadfuzz::gait
