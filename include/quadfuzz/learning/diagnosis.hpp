// Why a run ended as it did: the failure taxonomy of the approach and the attack. From a
// lockstep run's per-step samples (RunOptions::record_samples) and its ground truth, one
// primary class per run and the counters behind it: time in each FSM state, transitions,
// the ball lost after it was found, pushes (the ball moved by the robot), dithering
// (a command followed by its opposite), how close the ball was when it was lost, and
// whether the run passed through the success region without ending there. Host side.
#pragma once

#include <array>
#include <string>

#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/scenario/scenario.hpp"

namespace quadfuzz::learning {

/// The primary class of a run, the first that applies in this order.
enum class RunClass : uint8_t {
  kSuccess,     // approach: ended within the success test; attack: scored
  kFell,        // the body fell
  kOutOfPlay,   // attack only: the ball went out of play, which ended the run
  kLostBall,    // ended in LookForBall: the ball was out of sight and memory
  kFar,         // ended farther from the ball than the success distance
  kFarPushed,   // ... and the robot had pushed the ball far away (pushed_m > 0.5 m)
  kNotFacing,   // near the ball, but |theta| beyond the success test
  kWrongSide,   // near and facing the ball, but not behind it: |alpha| beyond the test
  kOutOfSteps,  // attack only: the step budget ran out with none of the above
};
inline constexpr int kNumRunClasses = 9;
const char* to_string(RunClass c) noexcept;

struct Diagnosis {
  RunClass run_class = RunClass::kSuccess;
  std::array<int, behaviors::kNumStates> steps_in_state{};
  int transitions = 0;          // FSM state changes over the run
  int ball_lost = 0;            // returns to LookForBall after the ball was first found
  double ball_moved_m = 0;      // the ball's start to end, m
  double pushed_m = 0;          // the ball's path while the robot was within 0.3 m of it
  int reversals = 0;            // a command followed at the next step by its opposite
  double lost_at_m = -1;        // the body's distance to the ball at the last loss (-1: none)
  int steps_in_success = 0;     // steps that began inside the success region
  bool passed_success = false;  // was inside the success region at some step, ended outside
  double closest_m = 0;         // the closest the body came to the ball
  std::array<int, gait::kNumStepCommands> commands{};  // how often each command was decided
};

/// The state relative to ball and goal at one recorded step (as runtime::final_state).
runtime::FinalState state_at(const runtime::StepSample& s, const sim::FieldSpec& field) noexcept;

/// The run's class and counters. Needs the run's samples for the counters (without them,
/// the class alone is right).
Diagnosis diagnose(const runtime::RunResult& run, const scenario::Scenario& scenario);

}  // namespace quadfuzz::learning
