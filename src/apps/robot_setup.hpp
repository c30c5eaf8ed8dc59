// Set-up of the robot controller, shared by quadfuzz-robot and the host CLI: the FLC and
// the controller's configuration, loaded and checked before any loop runs; errors are
// printed ("<program>: FILE:LINE: ...") and end the program with exit status 2. No
// simulator here: quadfuzz-robot links none.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"

#include "data_dir.hpp"

namespace quadfuzz::apps {

/// The FLC a run uses when none is given: the shipped, learned one.
inline std::string default_flc() {
  return data_path("config/approach_learned.fll");
}

/// Prints each error as "<program>: error" to stderr and throws CLI::RuntimeError(2).
[[noreturn]] void fail_and_exit(const std::string& program, const std::vector<std::string>& errors);

/// Each prints "<program>: ..." errors to stderr and throws CLI::RuntimeError(2).
behaviors::ApproachBall load_flc_or_exit(const std::string& program, const std::string& fll,
                                         bool kicks = false);
/// The controller's parameters: a robot configuration file's (config/robot.toml) on the
/// defaults in code, or the defaults alone if `path` is empty.
runtime::RobotConfig load_robot_config_or_exit(const std::string& program, const std::string& path);
/// The gait's parameters: a gait file's (config/gait.toml) on the compiled defaults, or the
/// defaults alone if `path` is empty. Reachability is checked where a model meets them
/// (runtime::MotionConfig::validate).
gait::GaitParams load_gait_or_exit(const std::string& program, const std::string& path);
/// `base` for a task with the given actuation delay, checked.
runtime::RobotConfig robot_config_or_exit(const std::string& program, behaviors::Task task,
                                          int delay_steps, runtime::RobotConfig base);

/// The --config option every program that runs the controller has.
void add_robot_config_option(CLI::App& app, std::string& path);
/// Prints "<program>: cannot open LCM at 'URL' (no multicast route? ...)" and throws
/// CLI::RuntimeError(2).
[[noreturn]] void cannot_open_lcm_and_exit(const std::string& program, const std::string& url);

/// The --gait option of every program that walks.
void add_gait_option(CLI::App& app, std::string& path);

}  // namespace quadfuzz::apps
