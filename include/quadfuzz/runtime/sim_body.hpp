// The simulated robot as a controller sees it: joint targets in; vision_t, joint_state_t and
// truth_t out. One object owns the ODE world and the camera and advances them a controller
// tick at a time, in one order for every runtime -- per physics step: the exposure due now,
// at the tick's first step the joint state and then the tick's targets, the physics step,
// the ground truth folded into the run's result and published on its cadence, the
// divergence check. The lockstep runner (the controller in the same process, the
// simulator is the clock) and the distributed simulator node (targets from the bus, paced
// by the wall clock) both drive it, so the two cannot drift apart. Host side.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>

#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/runtime/faults.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::runtime {

/// What a tick's driver answers at the tick's start.
enum class TickTargets : uint8_t {
  kKeep,  // keep the targets the servos have
  kSet,   // the driver wrote new ones
  kEnd,   // end the run here, before this tick's physics
};

class SimBody {
 public:
  /// The scenario's world with the robot at its start in `stance`, the camera on its seed.
  SimBody(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
          const gait::JointArray& stance, double tick_s);

  /// Advances one controller tick, through the scenario's faults (runtime/faults.hpp).
  /// `Driver` has
  ///   void vision(const vision_t&)           an exposure (before the step it precedes)
  ///   TickTargets targets(const joint_state_t&, gait::JointArray& targets)
  ///                                          at the tick's start, after the joint state
  ///   void truth(const truth_t&)             ground truth on its cadence (about 100 Hz)
  ///   bool ended(const RunResult&)           after each physics step: the task is over
  /// Returns false when the run is over: the scenario's time is up, the driver ended it, or
  /// the simulation diverged (finish() then throws).
  template <class Driver>
  bool tick(Driver& d) {
    bool silent = false;  // the controller, for this tick (faults)
    for (int i = 0; i < per_tick_; ++i) {
      if (k_ >= steps_) return false;
      const int64_t now = world_->utime();
      if (i == 0) silent = faults_.controller_silent(now);
      if (now >= camera_.frame_utime(result_.vision_frames)) {
        const vision_t frame = capture_vision(camera_, *world_, result_.vision_frames++);
        faults_.vision(frame, [&](const vision_t& m) {
          if (!silent) d.vision(m);  // a silent controller takes no frames
        });
      }
      faults_.servo(*world_, now);
      if (i == 0 && !silent) {  // silent: the servos hold the last targets
        const TickTargets t = d.targets(joint_state_message(now, world_->joints()), targets_);
        if (t == TickTargets::kEnd) return false;
        if (t == TickTargets::kSet) world_->set_targets(targets_);
      }
      const bool truth_due = step();
      if (truth_due) d.truth(truth_message(truth_));
      if (world_->diverged()) return false;
      if (d.ended(result_)) return false;
    }
    return k_ < steps_;
  }

  /// The run so far (start, falls, goals, first motion, frames); `finish` completes it.
  const RunResult& result() const { return result_; }
  /// The result with the end state: the final truth, the simulated time and the wall time
  /// since `started`, the heading change, the final state. Throws std::runtime_error (with
  /// the time) if the simulation diverged.
  RunResult finish(std::chrono::steady_clock::time_point started) const;
  const sim::World& world() const { return *world_; }
  /// The ground truth after the last physics step (world().truth(), kept).
  const sim::Truth& truth() const { return truth_; }
  double heading_change_rad() const { return heading_.change_rad(); }

 private:
  bool step();  // one physics step; true when truth_t is due
  // task.kickoffs: count a new goal or a ball out of play, put the ball back on its spot.
  void kick_off_when_due();

  sim::FieldSpec field_;
  bool kickoffs_;
  sim::Vec3 kickoff_spot_;
  bool kickoff_due_ = false;  // a goal was counted; the ball waits for its spot to be clear
  std::unique_ptr<sim::World> world_;
  sim::Camera camera_;
  FaultInjector faults_;
  int per_tick_, truth_every_;
  int64_t steps_, k_ = 0;
  gait::JointArray targets_{};
  sim::Truth truth_;
  RunResult result_;
  HeadingUnwrap heading_;
  // The steady half: from step steady_from_ on, the path along the heading.
  int64_t steady_from_;
  double steady_path_m_ = 0, steady_side_m_ = 0, steady_heading0_ = 0;
  int64_t steady_utime0_ = 0;
  // [faults] kidnap: when (us; < 0 never) and where to.
  int64_t kidnap_at_us_ = -1;
  sim::RobotPose2D kidnap_to_;
};

}  // namespace quadfuzz::runtime
