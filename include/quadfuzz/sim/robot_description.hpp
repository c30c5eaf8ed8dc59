// The robot as the simulator builds it, read from URDF with urdfdom: rigid links with mass,
// inertia and collision shapes, revolute joints with limits, and named frames (such as the
// camera). Fixed joints merge their child into the parent. Nothing here is hard-coded:
// everything comes from the file, and what the simulator cannot represent is an error.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace quadfuzz::sim {

using Vec3 = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;

struct Shape {
  enum class Kind { kBox, kSphere, kCylinder } kind = Kind::kBox;
  Vec3 box_size = Vec3::Zero();    // m (box)
  double radius = 0;               // m (sphere, cylinder)
  double length = 0;               // m (cylinder, along its z)
  Pose origin = Pose::Identity();  // in the link frame
};

struct LinkInfo {
  std::string name;
  double mass_kg = 0;
  Vec3 com = Vec3::Zero();                            // link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link axes, kg m^2
  std::vector<Shape> collisions;
  Pose world_at_zero = Pose::Identity();  // with every joint at 0 and the root at the origin
};

struct JointInfo {
  std::string name;
  int parent = -1, child = -1;     // link indices
  Pose origin = Pose::Identity();  // child joint frame in the parent link frame
  Vec3 axis = Vec3::UnitZ();       // in the joint frame
  double lower_rad = 0, upper_rad = 0, effort_nm = 0, velocity_rad_s = 0;
};

struct NamedFrame {
  std::string name;
  int link = -1;  // the (merged) link it is fixed to
  Pose in_link = Pose::Identity();
};

/// The robot's revolute joints (the controller's gait::kNumJoints; the runtime checks that
/// they agree).
inline constexpr size_t kNumJoints = 15;
/// One number per joint, in the project's joint order.
using JointArray = std::array<double, kNumJoints>;

/// The joints in the project's joint order (joint_targets_t): lf_j1..lf_j3, rf_*, lh_*,
/// rh_*, head_tilt, head_pan, head_nod.
inline constexpr std::array<const char*, kNumJoints> kJointNames = {
    "lf_j1", "lf_j2", "lf_j3", "rf_j1", "rf_j2",     "rf_j3",    "lh_j1",   "lh_j2",
    "lh_j3", "rh_j1", "rh_j2", "rh_j3", "head_tilt", "head_pan", "head_nod"};

struct RobotDescription {
  std::string name;
  std::vector<LinkInfo> links;               // links[0] is the root
  std::array<JointInfo, kNumJoints> joints;  // project order
  std::vector<NamedFrame> frames;
  const NamedFrame* frame(const std::string& name) const;
  double total_mass_kg() const;
};

struct RobotLoad {
  std::optional<RobotDescription> robot;
  std::vector<std::string> errors;  // "FILE: link 'x': ..." / "FILE: joint 'y': ..."
};

/// Parses and checks a URDF file. Errors name the file and the link or joint.
RobotLoad load_robot(const std::string& urdf_path);
/// The same from URDF text (source names it in errors).
RobotLoad load_robot_from_string(const std::string& xml, const std::string& source);

}  // namespace quadfuzz::sim
