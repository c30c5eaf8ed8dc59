// A scenario file (TOML): the pitch, the physics, the ball, the camera's noise, the robot's
// and the ball's start, the seed and the duration -- every simulator parameter in one file.
// Host side. Errors name the file, the line and the key, and what was expected; unknown
// keys are errors too (a typo must not silently fall back to a default).
//
//   seconds = 20.0                  # simulated time, s
//   seed = 1
//   model = "models/quadfuzz_ers7.urdf"   # relative to the scenario file's folder
//   [field]   preset = "legged2005"
//   [robot]   x_mm = -1800.0  y_mm = 680.0  heading_deg = 80.0
//   [ball]    x_mm = 1200.0  y_mm = -300.0  radius_m, mass_kg, ground_friction, ...
//   [physics] step_s, quickstep_iterations, erp, cfm, paw_friction, servo_gain_1_s, ...
//   [camera]  rate_hz, focal_px, ball_px_sigma_rel, bearing_sigma_rad, ball_dropout, ...
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::sim {

struct Scenario {
  std::string name;        // the file's stem
  std::string model_path;  // resolved
  WorldSpec world;
  CameraSpec camera;
  RobotPose2D robot;  // field frame, SI
  Vec3 ball = Vec3(1, 0, 0);
  double seconds = 10;
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;
  std::vector<std::string> errors;  // "FILE:LINE: key: expected ..."
};

/// `default_model` is used when the file names none.
ScenarioLoad load_scenario(const std::string& path, const std::string& default_model);
ScenarioLoad parse_scenario(const std::string& toml_text, const std::string& source,
                            const std::string& base_dir, const std::string& default_model);

}  // namespace quadfuzz::sim
