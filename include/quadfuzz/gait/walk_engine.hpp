// The walking layer's tick (docs/architecture.md §3): command -> gait parameters -> pattern
// generator -> four paw trajectories -> inverse kinematics -> clipping -> joint targets. One
// object, one step(in) -> out; noexcept, no heap, no I/O: the same object the lockstep simulation
// and the fixed-rate motion node call.
//
// Commands take effect at phase boundaries: each leg latches the commanded stroke when it
// lifts off (its swing then leads to the new stance), and the body velocity moves toward
// the command by a bounded step once per cycle, so joint targets never jump. If the plan of
// a tick is unreachable for any leg, the whole plan is rejected and the previous safe
// targets are held (counted in `unreachable_ticks`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/gait/joint_clipper.hpp"
#include "quadfuzz/gait/leg_kinematics.hpp"
#include "quadfuzz/gait/pattern_generator.hpp"
#include "quadfuzz/gait/paw_trajectory.hpp"

namespace quadfuzz::gait {

struct WalkInput {
  /// A one-step command, or a general velocity when `velocity` is set (it wins).
  StepCommand command = StepCommand::kStop;
  std::optional<BodyVelocity> velocity;
  /// Head targets (tilt, pan, nod), rad; they pass through the same clipping.
  std::array<double, 3> head_rad = {0, 0, 0};
};

struct WalkOutput {
  JointArray joints{};                 // clipped targets, rad, project joint order
  int clipped = 0;                     // joints clipped this tick
  bool plan_rejected = false;          // an IK failure this tick: the previous targets were held
  IkStatus ik_status = IkStatus::kOk;  // why, for the first failing leg
  BodyVelocity velocity;               // the body velocity being executed (blended command)
  BodyVelocity stance_velocity;        // what the paws on the ground do: the gait's odometry
  std::array<bool, kNumLegs> on_ground{};
  int64_t tick = 0;
};

/// The body velocity the paws in stance move the body with at tick `t` (0 .. cycle - 1) of
/// a cycle whose start blended the executed velocity from `before` to `now`: the mean over
/// the legs in stance of the velocity each latched at its lift-off (WalkEngine::step: a leg
/// that lifted off in this cycle walks with `now`, one that lifted off before with
/// `before`). The gait's odometry: a new velocity reaches the ground only when the legs that
/// latched it touch down, half a cycle after the blend in a trot. Lift-off is at tick
/// round(duty x cycle) of a leg's own cycle.
BodyVelocity stance_velocity(const PatternGenerator& pattern, double duty, int t,
                             const BodyVelocity& before, const BodyVelocity& now) noexcept;

class WalkEngine {
 public:
  /// Configuration check, before the loop: the model's and the parameters' validate() and
  /// the stance (every paw at home) reachable within the joint limits. Empty: fine.
  static std::vector<std::string> check(const RobotModel& model, const GaitParams& params);

  /// model and params should pass check(): an invalid one is replaced by the defaults, and
  /// an unreachable stance makes every tick a rejected plan (the joints hold still).
  WalkEngine(const RobotModel& model, const GaitParams& params) noexcept;

  WalkOutput step(const WalkInput& in) noexcept;

  /// The stance pose (all paws at home) as joint values, for start-up and tests.
  JointArray stance_pose() const noexcept;
  const GaitParams& params() const noexcept { return params_; }
  const PatternGenerator& pattern() const noexcept { return pattern_; }
  const ClipStats& clip_stats() const noexcept { return clipper_.stats(); }
  uint32_t unreachable_ticks() const noexcept { return unreachable_ticks_; }
  const std::array<Vec3, kNumLegs>& homes() const noexcept { return home_; }
  /// The paw trajectory each leg is following (body frame), for tests and logs.
  PawState paw(Leg l) const noexcept;

 private:
  LocusParams locus_for(Leg l, const BodyVelocity& v, bool lift) const noexcept;

  RobotModel model_;
  GaitParams params_;
  PatternGenerator pattern_;
  std::array<LegKinematics, kNumLegs> kin_;
  std::array<Vec3, kNumLegs> home_;
  JointClipper clipper_;
  BodyVelocity velocity_{};  // executed (blended) body velocity
  BodyVelocity before_{};    // ... and the one before this cycle's blend
  std::array<LocusParams, kNumLegs> current_{}, next_{};
  JointArray last_safe_{};
  uint32_t unreachable_ticks_ = 0;
};

}  // namespace quadfuzz::gait
