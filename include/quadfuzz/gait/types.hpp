// Basic vocabulary of the walking layer: legs, the project's fixed joint order, one-step
// commands and body velocities. SI units: m, rad, s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace quadfuzz::gait {

using Vec3 = Eigen::Vector3d;

enum class Leg : uint8_t { kLeftFront = 0, kRightFront = 1, kLeftHind = 2, kRightHind = 3 };
inline constexpr int kNumLegs = 4;
inline constexpr std::array<Leg, kNumLegs> kAllLegs = {Leg::kLeftFront, Leg::kRightFront,
                                                       Leg::kLeftHind, Leg::kRightHind};
constexpr int index(Leg l) {
  return static_cast<int>(l);
}
constexpr bool is_front(Leg l) {
  return l == Leg::kLeftFront || l == Leg::kRightFront;
}
constexpr bool is_left(Leg l) {
  return l == Leg::kLeftFront || l == Leg::kLeftHind;
}

/// The project's joint order (the same as joint_targets_t / joint_state_t):
/// leg l's J1 (rotator), J2 (abductor), J3 (knee) at 3*l .. 3*l+2, then the head.
inline constexpr int kNumLegJoints = 12;
inline constexpr int kHeadTilt = 12, kHeadPan = 13, kHeadNod = 14;
inline constexpr int kNumJoints = 15;
constexpr int joint_index(Leg l, int j) {
  return 3 * index(l) + j;
}

using JointArray = std::array<double, kNumJoints>;  // rad, in the order above
using LegAngles = std::array<double, 3>;            // J1, J2, J3 of one leg, rad

/// One-step commands, the values of step_command_t's codes: the nine walking commands, then
/// the two paw kicks (a motion of about two gait cycles with one front paw: KickParams).
enum class StepCommand : int8_t {
  kMoveForward = 0,
  kLeftForward = 1,
  kRightForward = 2,
  kTurnLeft = 3,
  kTurnRight = 4,
  kBackward = 5,
  kStop = 6,
  kSideLeft = 7,
  kSideRight = 8,
  kKickLeft = 9,
  kKickRight = 10,
  // MF at the gait's sprint speed (GaitParams::sprint_m_s): the attack's walk to a far ball
  // straight ahead. Not one of the paper's commands nor an FLC's: the attacker asks it in
  // MF's place (AttackerParams::sprint_beyond_m).
  kSprint = 11,
};
inline constexpr int kNumStepCommands = 9;  // the walking commands an FLC chooses, 0 .. 8
inline constexpr int kNumCommands = 12;     // with the kicks and the sprint
constexpr bool is_valid(StepCommand c) {
  return static_cast<int>(c) >= 0 && static_cast<int>(c) < kNumCommands;
}
constexpr bool is_walk(StepCommand c) {
  return static_cast<int>(c) >= 0 && static_cast<int>(c) < kNumStepCommands;
}
constexpr bool is_kick(StepCommand c) {
  return c == StepCommand::kKickLeft || c == StepCommand::kKickRight;
}
/// The walking command c walks as: SPRINT as MF (at another speed), every other as itself.
/// Where only the nine walking commands are known (the step model, the runs' command counts).
constexpr StepCommand walks_as(StepCommand c) {
  return c == StepCommand::kSprint ? StepCommand::kMoveForward : c;
}
/// The command of the mirror image (left and right swapped: LF/RF, LT/RT, the side steps,
/// the kicks); the others as they are.
constexpr StepCommand mirror(StepCommand c) {
  switch (c) {
    case StepCommand::kLeftForward:
      return StepCommand::kRightForward;
    case StepCommand::kRightForward:
      return StepCommand::kLeftForward;
    case StepCommand::kTurnLeft:
      return StepCommand::kTurnRight;
    case StepCommand::kTurnRight:
      return StepCommand::kTurnLeft;
    case StepCommand::kSideLeft:
      return StepCommand::kSideRight;
    case StepCommand::kSideRight:
      return StepCommand::kSideLeft;
    case StepCommand::kKickLeft:
      return StepCommand::kKickRight;
    case StepCommand::kKickRight:
      return StepCommand::kKickLeft;
    default:
      return c;
  }
}
const char* to_string(StepCommand c) noexcept;

/// Body velocity in the body frame: +x forward, +y left, yaw rate counter-clockwise.
struct BodyVelocity {
  double vx_m_s = 0, vy_m_s = 0, yaw_rad_s = 0;
  friend bool operator==(const BodyVelocity&, const BodyVelocity&) = default;
};

}  // namespace quadfuzz::gait
