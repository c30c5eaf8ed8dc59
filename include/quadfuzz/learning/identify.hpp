// Step-model identification: the ODE robot executes random one-step commands, one
// per gait cycle, and every executed step's body displacement (in the body frame at the
// step's start) goes into a StepModel under (previous command, command), and with order 2
// also under (the command before that, previous, command). The robot walks
// from the scenario's start and is put back there every `steps_per_run` steps (so it stays
// clear of the goals), and after a fall (that step is dropped and counted). Each step's
// two odometries (the paws on the ground and the commanded velocity, integrated as the robot
// does) are recorded beside its true displacement: how well each follows the body
// (OdometryFit).
#pragma once

#include <cstdint>

#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/learning/step_model.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/robot_description.hpp"

namespace quadfuzz::learning {

struct IdentifyOptions {
  int steps = 2000;         // steps recorded
  int steps_per_run = 100;  // back to the start after this many
  int settle_cycles = 2;    // STOP cycles after each (re)start, not recorded
  uint64_t seed = 1;        // the command sequence (and the physics' seed)
  int order = 1;            // 2: also the (before, previous, command) triples
  gait::GaitParams gait;    // the gait the model is of
};

/// How well an odometry follows the body: the least-squares matrix A with (true step) ~ A
/// (odometry's step), both [dx_m, dy_m, dtheta_rad] over one gait cycle in the body frame
/// at its start, the odometry a velocity of the gait integrated tick by tick as the robot
/// does (behaviors::odometry_over), and the residuals' RMS as it is (A = I) and scaled by A,
/// per component.
struct OdometryFit {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rms_raw = Eigen::Vector3d::Zero(), rms_fitted = Eigen::Vector3d::Zero();
  int steps = 0;
};

struct IdentifyResult {
  StepModel model;
  OdometryFit stance_odometry;     // the paws on the ground (WalkOutput::stance_velocity)
  OdometryFit commanded_odometry;  // the commanded velocity (WalkOutput::velocity)
  int falls = 0;
  int runs = 0;
  double sim_time_s = 0, wall_time_s = 0;
};

/// Throws std::invalid_argument for options out of range, std::runtime_error (from
/// sim::physics_steps_per_tick) for a physics step that does not divide the gait's tick.
IdentifyResult identify(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                        const IdentifyOptions& options);

}  // namespace quadfuzz::learning
