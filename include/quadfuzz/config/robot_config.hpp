// The robot's controller parameters from a file (config/robot.toml): the attacker FSM's
// thresholds and glances, each behaviour's, the head's scan and slew, the local map's gains,
// memory and camera facts, the head chain's geometry, and the stand before the first
// decision. Every key is optional: what a file does not name keeps the value it is read
// onto (the defaults in code, runtime::RobotConfig{}); config/robot.toml names every key at
// its default, so it is also their documentation. Unknown keys and bad values are errors
// naming the file, the line and the key.
//
// In simulation the world's facts win over the file's: the scenario's camera focal length,
// ball diameter and goal width replace [map]'s (scenario::controller_config), and a scenario's
// task.unknown_goal_alpha_deg, when it gives one, replaces [attacker]'s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/runtime/robot_controller.hpp"

namespace quadfuzz::config {

struct RobotConfigLoad {
  std::optional<runtime::RobotConfig> config;
  std::vector<std::string> errors;  // "FILE:LINE: section.key: expected ..."
};

/// Reads `text` (named `source` in errors) onto `base`.
RobotConfigLoad parse_robot_config(const std::string& text, const std::string& source,
                                   const runtime::RobotConfig& base = {});
RobotConfigLoad load_robot_config(const std::string& path, const runtime::RobotConfig& base = {});
/// Every key a robot configuration file may hold, dotted ("attacker.near_m").
std::vector<std::string> robot_config_keys();

}  // namespace quadfuzz::config
