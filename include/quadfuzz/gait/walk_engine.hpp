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
//
// A kick command (KICK_LEFT, KICK_RIGHT) asks for the paw kick (KickParams): the walk is
// brought to a stand (the command means STOP meanwhile), and at the first cycle boundary at
// which every paw stands at its neutral point -- the executed velocity zero for a whole
// cycle -- the kick runs, ignoring commands, for its ticks rounded up to whole cycles; then
// the walk resumes from standing. A walking command other than STOP before it starts
// cancels it; one kick per request: a kick command still held when the kick ends does not
// kick again until another command came between.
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
  bool kicking = false;  // the paw kick is running (its standing tail included)
  int64_t tick = 0;
};

/// The paws' targets (body frame) at tick k (0 .. params.ticks() - 1) of a kick with the left
/// (or right) front paw, from every paw standing at its neutral point `homes`, and whether
/// each paw is on the ground then. The phases: KickParams.
struct KickPose {
  std::array<Vec3, kNumLegs> paws{};
  std::array<bool, kNumLegs> on_ground{};
};
KickPose kick_pose(const KickParams& params, const std::array<Vec3, kNumLegs>& homes, bool left,
                   int k) noexcept;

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
  /// the stance (every paw at home) reachable within the joint limits. Empty: fine. (A kick
  /// that does not fit the gait is no error: kick_problem() says why, and the engine answers
  /// a kick command with STOP.)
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
  uint32_t kicks() const noexcept { return kicks_; }  // kicks started
  /// Why this gait cannot kick (a tick of a kick out of reach), or empty; counted: the kick
  /// requests answered with STOP for it.
  std::string kick_problem() const;
  uint32_t kicks_refused() const noexcept { return kicks_refused_; }
  const std::array<Vec3, kNumLegs>& homes() const noexcept { return home_; }
  /// The paw trajectory each leg is following (body frame), for tests and logs.
  PawState paw(Leg l) const noexcept;

 private:
  LocusParams locus_for(Leg l, const BodyVelocity& v, bool lift) const noexcept;
  WalkOutput kick_step(const WalkInput& in, int t, int cycle) noexcept;
  /// The tick's paw positions (and the head's targets) to clipped joint targets in `out`; an
  /// unreachable paw holds the last safe targets.
  void plan(const std::array<Vec3, kNumLegs>& paws, const WalkInput& in, WalkOutput& out) noexcept;
  struct KickFit {  // the first tick of a kick out of reach, if any
    bool ok = true, left = true;
    int tick = 0, leg = 0;
    IkStatus status = IkStatus::kOk;
  };
  static KickFit kick_fit(const std::array<LegKinematics, kNumLegs>& kin,
                          const std::array<Vec3, kNumLegs>& homes, const KickParams& kick) noexcept;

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
  // The kick: ticks into it (-1: walking), its side, a request waiting for the stand, and
  // whether a kick command may start one (false from a kick's start until a command that is
  // not a kick).
  int kick_tick_ = -1;
  bool kick_left_ = true;
  bool kick_pending_ = false;
  bool kick_armed_ = true;
  uint32_t kicks_ = 0, kicks_refused_ = 0;
  KickFit kick_fit_;
};

}  // namespace quadfuzz::gait
