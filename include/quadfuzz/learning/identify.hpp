// Step-model identification: the ODE robot executes random one-step commands, one
// per gait cycle, and every executed step's body displacement (in the body frame at the
// step's start) goes into a StepModel under (previous command, command), and with order 2
// also under (the command before that, previous, command). The robot walks
// from the scenario's start and is put back there every `steps_per_run` steps (so it stays
// clear of the goals), and after a fall (that step is dropped and counted).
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

struct IdentifyResult {
  StepModel model;
  int falls = 0;
  int runs = 0;
  double sim_time_s = 0, wall_time_s = 0;
};

/// Throws std::invalid_argument for options out of range, std::runtime_error (from
/// sim::physics_steps_per_tick) for a physics step that does not divide the gait's tick.
IdentifyResult identify(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                        const IdentifyOptions& options);

}  // namespace quadfuzz::learning
