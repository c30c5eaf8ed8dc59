// The ERS-7-like robot's geometry and joint limits (docs/architecture.md §7), as data with
// defaults.
//
// Body frame: origin at the body centre at shoulder height, +x forward, +y left, +z up.
// Each leg has its own frame at its shoulder, mirrored so that every leg is the same
// kinematic chain: local +x is forward for front legs and backward for hind legs, local +y
// points outward (left for left legs). A hind leg is a mirrored front leg with a longer
// lower leg.
//
// Joint sign conventions (the values in joint arrays):
//   J1 rotator  positive swings the paw forward (body +x) for every leg. In the leg frame
//               a hind leg's J1 is the mirror image, so its limits mirror the front's:
//               front -120..+135 deg, hind -135..+120 deg (docs/architecture.md §7).
//   J2 abductor positive swings the paw outward.
//   J3 knee     positive folds the lower leg toward local -x: front knees fold backward,
//               hind knees forward.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::gait {

constexpr double deg(double d) {
  return d * 3.14159265358979323846 / 180.0;
}

struct JointLimit {
  double min_rad = 0, max_rad = 0;
  double max_speed_rad_s = 0;  // for the rate limiter
};

struct LegGeometry {
  double upper_m = 0.0695;       // shoulder (J2 axis) to knee, along the thigh
  double knee_offset_m = 0.009;  // knee axis offset from the thigh line, toward local +x
  double lower_m = 0.0715;       // knee to paw centre
};

struct RobotModel {
  double shoulder_x_m = 0.065;   // |x| of the shoulders from the body centre
  double shoulder_y_m = 0.0625;  // |y|
  // The paws' contact spheres (the URDF's): the legs' chains end at their centres, so the
  // ground is this far below the stance's height.
  double paw_radius_m = 0.01;
  LegGeometry front{0.0695, 0.009, 0.0715};
  LegGeometry hind{0.0695, 0.009, 0.0765};
  // Limits of the front legs; a hind leg's J1 limits are these mirrored (see above).
  JointLimit j1{deg(-120), deg(135), deg(400)};
  JointLimit j2{deg(-15), deg(93), deg(400)};
  JointLimit j3{deg(-30), deg(127), deg(400)};
  JointLimit head_tilt{deg(-80), deg(3), deg(300)};
  JointLimit head_pan{deg(-93), deg(93), deg(300)};
  JointLimit head_nod{deg(-20), deg(50), deg(300)};

  const LegGeometry& leg(Leg l) const { return is_front(l) ? front : hind; }
  /// Shoulder position of a leg in the body frame.
  Vec3 shoulder(Leg l) const {
    return {is_front(l) ? shoulder_x_m : -shoulder_x_m, is_left(l) ? shoulder_y_m : -shoulder_y_m,
            0.0};
  }
  /// Limits of joint i of the project's joint order, in that joint's own value convention.
  JointLimit limit(int joint) const;
  /// Every broken condition (finite positive lengths, min < max, speeds > 0); empty: valid.
  std::vector<std::string> validate() const;
};

}  // namespace quadfuzz::gait
