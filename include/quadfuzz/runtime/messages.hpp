// Conversions between the controller's plain structs and the LCM messages (lcmtypes/),
// in one place, for both runtimes (lockstep and quadfuzz-robot). No allocation.
#pragma once

#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/step_command_t.hpp>
#include <quadfuzz/team_t.hpp>
#include <quadfuzz/vision_t.hpp>

#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/behaviors/team.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"

namespace quadfuzz::runtime {

behaviors::VisionFrame from_message(const vision_t& m) noexcept;
/// Team messages (team_t) both ways; from_message takes a validated message.
behaviors::TeamMessage from_message(const team_t& m) noexcept;
team_t to_message(const behaviors::TeamMessage& m) noexcept;
vision_t to_message(const behaviors::VisionFrame& v) noexcept;
behavior_t to_message(const behaviors::DecisionRecord& r, int32_t bad_messages) noexcept;
/// The controller's last decision as behavior_t: the record's fields, the pose estimate, the
/// tilt guard's trips and, with a team layer, its role, intention and counters.
behavior_t behavior_message(const RobotController& c, int32_t bad_messages) noexcept;
joint_targets_t to_message(int64_t utime, int32_t seq, const gait::WalkOutput& w) noexcept;
step_command_t to_message(const StepCommandIn& c) noexcept;

}  // namespace quadfuzz::runtime
