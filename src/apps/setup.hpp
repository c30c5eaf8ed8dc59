// Set-up shared by the programs: scenario, robot model, FLC and controller configuration,
// each loaded and checked before any loop runs; errors are printed (file, line, what was
// expected) and end the program with exit status 2.
#pragma once

#include <string>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/sim/scenario.hpp"

#ifndef QF_SOURCE_DIR
#error "QF_SOURCE_DIR must name the source tree (for the default model and FLC)"
#endif

namespace quadfuzz::apps {

inline const std::string kDefaultModel = QF_SOURCE_DIR "/models/quadfuzz_ers7.urdf";
inline const std::string kDefaultFlc = QF_SOURCE_DIR "/config/approach_ball.fll";

/// Each prints "<program>: ..." errors to stderr and throws CLI::RuntimeError(2).
sim::Scenario load_scenario_or_exit(const std::string& program, const std::string& path);
sim::RobotDescription load_robot_or_exit(const std::string& program, const std::string& urdf);
behaviors::ApproachBall load_flc_or_exit(const std::string& program, const std::string& fll);
/// The controller for a scenario's task (attack or approach; the actuation delay).
runtime::RobotConfig robot_config_or_exit(const std::string& program, const sim::Scenario& s);

}  // namespace quadfuzz::apps
