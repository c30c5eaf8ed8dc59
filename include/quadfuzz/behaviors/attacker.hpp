// The deliberative layer (Hu & Gu's hybrid architecture): a finite-state machine whose
// states are the reactive behaviours LookForBall -> ApproachBall -> AlignToGoal -> Kick,
// with head tracking and the local map. One object, one step(in) -> out per controller
// tick: every tick it fuses the newest exposure, carries the map along the odometry and
// moves the head; on a decision tick (once per step) it runs the FSM and its behaviour and
// returns the one-step command. noexcept, no heap, no I/O.
//
// Transitions use hysteresis (different thresholds to enter and to leave) and are kept in
// a fixed ring of the most recent ones. Near the ball the head glances up at the goal
// when the map's goal is old, then returns to the ball from the map (the paper's
// behaviour), while the body keeps acting on the map.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/behaviors/localiser.hpp"

namespace quadfuzz::behaviors {

enum class State : int8_t {
  kLookForBall = 0,
  kApproachBall = 1,
  kAlignToGoal = 2,
  kKick = 3,
  kDribble = 4,
  kBlock = 5
};
inline constexpr int kNumStates = 6;
const char* to_string(State s) noexcept;

/// What the attacker is for: the whole play (score), only the approach of the paper's
/// FLC experiments (reach the ball facing the goal; done when the FLC says STOP there), or
/// dribbling the ball to a point on the pitch (LookForBall -> ApproachBall -> Dribble, the
/// approach's alpha then the target's direction from the pose: docs/behaviours.md), or
/// keeping a shot out of the own goal (the goalie: LookForBall, standing, -> Block), or
/// meeting a rolling ball (LookForBall -> ApproachBall toward where the ball will be:
/// meeting_point).
enum class Task : uint8_t { kAttack, kApproach, kDribble, kBlock, kIntercept, kPass };

struct AttackerParams {
  Task task = Task::kAttack;
  double ball_lost_s = 1.5;     // map ball older than this: back to LookForBall
  double ball_found_s = 0.1;    // LookForBall ends when the ball was seen this recently
  double near_m = 0.40;         // enter AlignToGoal / Kick within this distance ...
  double far_m = 0.65;          // ... and leave them beyond this one (hysteresis)
  double facing_ball_deg = 20;  // |theta| within this to align or kick
  double aligned_deg = 25;      // |alpha| within this: aligned, kick; beyond: align
  // Aiming at the goal's opening (attack): with aim_margin_m >= 0 the kick waits for |alpha|
  // within the angle, from the ball, of the goal's half width less the margin (the map's
  // goal and ball; shooting by the pose, half the angle between the posts moved in by the
  // margin, from the ball where the pose puts it), at least aim_min_deg and at most
  // aligned_deg; negative: aligned_deg (before 2026-12-25, last). 0.1 m: the ball's radius
  // (0.04) and a little for the push's error, set before it was measured.
  double aim_margin_m = 0.1;
  double aim_min_deg = 6;
  int kick_steps = 8;  // steps of a fast-walk kick
  // After this many decisions in a row standing within near_m (the approach FLC's STOP, or
  // no rule firing: the learned FLC's sets end before a ball under the chin) ApproachBall
  // hands over to AlignToGoal even when the ball is further off the axis than
  // facing_ball_deg. 0: never, the FSM waits for facing and an FLC that stops there stands
  // still (the earlier form; seen in ODE standing 70 s at the ball).
  int stand_hand_over_steps = 8;
  // After this many decisions in a row of ApproachBall's FLC standing (STOP, or no rule
  // firing) with the ball beyond near_m, the robot turns toward the ball instead (by theta's
  // sign) until the FLC answers otherwise. The learned FLC's theta sets end before the
  // head's pan does: a ball about 90 deg to the side fires no rule. 0: never (the earlier
  // form; seen in matches standing 10-14 s, 1.1-1.8 m from a ball at its side).
  int far_stand_turn_steps = 2;
  // ... but with the ball within far_stand_walk_deg of straight ahead it walks at it (MF)
  // instead: the learned FLC's alpha sets leave a gap (no rule for alpha below -163 deg, the
  // goal straight behind the robot as it faces the ball), and turning by theta's sign there,
  // each turn answered a step late, swung the robot +-35 deg about the ball for hundreds of
  // steps (docs/behaviours.md §1). 0: always turn (before 2026-12-25, later).
  double far_stand_walk_deg = 20;
  // ApproachBall's MF becomes SPRINT (the gait's sprint_m_s) while the map's ball is beyond
  // sprint_beyond_m and within sprint_within_deg of straight ahead: the walk to a far ball
  // at a longer stride, the approach's end game at MF's (docs/behaviours.md §1, "The
  // sprint"). 0: never (before 2026-12-25, latest).
  double sprint_beyond_m = 1.5, sprint_within_deg = 15.0;
  // The attack aims at the opponent goal's centre by the pose (Shoot by the pose: the
  // approach's alpha, AlignToGoal's and the kick's aim, as aim_at() does), not at the goal the
  // map remembers. false: the map's goal (the paper's).
  bool shoot_by_pose = true;
  // Shooting by the pose, a ball within corner_depth_m of the opponent goal line and outside
  // its posts (where no straight shot passes between them and a push runs out over the line)
  // is played back to the goal's front, corner_back_m before the line on its axis, instead;
  // 0: off (before 2026-12-24).
  double corner_depth_m = 0.3;
  double corner_back_m = 0.6;
  // Aiming by the pose, AlignToGoal orbits a ball within orbit_off_line_m of the opponent
  // goal line (where the pose puts it) the way round that does not pass between the ball and
  // that line: past the line stand the goal's posts and net, and a robot that circled into
  // the goal's mouth stood against a post orbiting (docs/behaviours.md §1). 0: off, the way
  // round from alpha's side (the paper's; before 2026-12-25, later).
  double orbit_off_line_m = 0.5;
  // The walk kick (the Kick state's MF into the ball, steering to keep it centred) ends when
  // the ball, where the pose puts it, is in the corner (corner_depth_m, beside the goal near
  // its line) and the kick is not lined up with the goal's front it is then aimed at: chasing
  // it there walks the robot into a post or pushes the ball out over the line; AlignToGoal
  // then plays it back to the front. false: the kick runs its steps.
  bool kick_leaves_corner = false;
  // > 0: the attack shoots (the paw kick, when the robot file's kick has it) only where the
  // pose puts the ball within this of the opponent goal's centre, and dribbles elsewhere:
  // the Kick state's walk kick (the paper's fast walk into the ball) walks it on toward the
  // goal. A pass (aim_at) is always kicked. 0: it shoots wherever the kick's set-up allows.
  double shoot_within_m = 0;
  // The actuation delay looked through (AttackerInput::pending): a decision is taken on the
  // map and the pose moved ahead by the motion of the commands still to execute before it
  // (the gait's velocities, times pending_gain: the trot makes about 0.8 of MF's), so a turn
  // decided a step ago is not turned again. predict_flc: the FLC's inputs too (the approach's;
  // Dribble's, Block's); false: the FSM's transitions, AlignToGoal and the kick only.
  // predict_pending false: decisions on the map as it is (the paper's; before 2026-12-24, latest:
  // config/no_predict.toml).
  bool predict_pending = true;
  bool predict_flc = true;
  double pending_gain = 0.8;
  // The FLC's alpha while the map has no goal (flc_inputs): 0, the paper's; 180: behind.
  double unknown_goal_alpha_deg = 0;
  double vision_timeout_s = 0.5;  // a decision on older vision counts as stale
  // Goal glances near the ball.
  double glance_within_m = 0.6;    // glance when the ball is this close ...
  double glance_goal_age_s = 3.0;  // ... and the map's goal is older than this
  double glance_max_s = 0.7;       // the longest look up
  double glance_min_s = 0.25;      // the shortest (time for the head to get there)
  double glance_search_s = 4.0;    // the longest sweep for a goal the map does not know
  // Landmark glances for the pose (docs/localisation.md): while tracking a ball further than
  // landmark_glance_beyond_m, when no landmark has reached the filter for
  // landmark_glance_after_s, look for at most landmark_glance_max_s at the landmark the pose
  // estimate puts nearest the head's pan (at least glance_min_s, or until one is used).
  // 0: never (the paper's attacker has no pose).
  double landmark_glance_after_s = 3.0;
  double landmark_glance_sigma_m = 0.3;  // ... or when the estimate's spread is wider than this
  double landmark_glance_beyond_m = 1.2;
  double landmark_glance_max_s = 0.6;
  // Beacons only: "no landmark" above means no beacon, and the glance looks at a beacon (a
  // goal and its posts alone can fit a wrong pose: docs/localisation.md, the kidnap).
  bool landmark_glance_beacons = true;
  // The task's target, field frame: where Task::kDribble walks the ball, the team-mate
  // Task::kPass kicks it to (its alpha, AlignToGoal's and the kick's aim: the target's
  // direction by the pose, as the dribble's).
  double target_x_m = 2.0, target_y_m = 0;
  BlockParams block;          // Task::kBlock's inputs
  InterceptParams intercept;  // Task::kIntercept's lead
  LookForBall::Params look;
  AlignToGoal::Params align;
  Kick::Params kick;
  HeadParams head;
  LocalMapParams map;
  LocaliserParams localiser;  // the pose on the pitch (its head geometry and focal: map's)
  friend bool operator==(const AttackerParams&, const AttackerParams&) = default;
};

struct Transition {
  int64_t utime = 0;
  State from = State::kLookForBall, to = State::kLookForBall;
};

/// The record of one decision (the content of behavior_t).
struct DecisionRecord {
  int64_t utime = 0;
  State state = State::kLookForBall, previous = State::kLookForBall;
  int32_t transitions = 0;
  double state_time_s = 0;
  FlcInputs flc;          // the FLC's inputs (also outside ApproachBall, for the log)
  bool flc_used = false;  // this decision came from the FLC
  bool rule_fired = false;
  double flc_output = 0;
  int num_fired = 0;
  std::array<double, ApproachBall::Flc::kMaxRules> rule_strength{};
  gait::StepCommand command = gait::StepCommand::kStop;
  HeadMode head = HeadMode::kScan;
  bool done = false;  // Task::kApproach: arrived (the FLC said STOP at the ball)
  // fault counters since start
  int32_t nan_inputs = 0, no_rule_fired = 0, stale_vision = 0, rejected_frames = 0;
  int32_t stale_frames = 0;  // frames out of sequence (LocalMap::kRestartFrames), ignored
  // The pose on the pitch at the decision (Localiser), and its sightings so far.
  localisation::PoseEstimate pose;
  int32_t landmarks_used = 0, landmarks_rejected = 0;
  int32_t landmark_glances = 0;  // glances begun for the pose (AttackerParams)
};

struct AttackerInput {
  int64_t utime = 0;
  std::optional<VisionFrame> vision;  // a new exposure since the last tick
  Odometry odometry;    // the body's motion since the last tick: the gait's paws on the ground
  Odometry commanded;   // the gait's commanded (blended) velocity over that tick: half a cycle
                        // ahead of the body in a trot (LocalMapParams::odometry chooses)
  bool decide = false;  // a step boundary: choose the next command
  // With decide: the body's motion, by the gait's velocities, over the commands decided
  // before and still to execute ahead of this decision (the actuation delay's queue), in the
  // body frame of now; unset without a delay.
  std::optional<Odometry> pending;
};

struct AttackerOutput {
  HeadAngles head;
  bool decided = false;  // command and record are this tick's decision
  gait::StepCommand command = gait::StepCommand::kStop;
};

class Attacker {
 public:
  static constexpr int kTransitionLog = 16;
  /// `approach`: the approach FLC -- in Task::kBlock the Block FLC (the task has no approach).
  /// `task_flc`: the task's second FLC (three inputs, one-step commands): the Dribble FLC for
  /// Task::kDribble (without one that task never leaves ApproachBall), the Shoot FLC for
  /// Task::kAttack and Task::kPass (the paw kick's set-up, with KickParams::paw; without one,
  /// the crisp set-up); copied, ignored by the other tasks.
  Attacker(const AttackerParams& p, const ApproachBall& approach,
           const ApproachBall* task_flc = nullptr) noexcept;
  AttackerOutput step(const AttackerInput& in) noexcept;
  /// A restart (a kick-off: the referee put the robot on its place): the pose believed is
  /// (x, y, heading) give or take 0.1 m and 0.1 rad, the map forgets the ball and the goal,
  /// and the FSM starts again from LookForBall.
  void restart(double x_m, double y_m, double heading_rad, int64_t utime) noexcept;

  State state() const noexcept { return state_; }
  const DecisionRecord& record() const noexcept { return record_; }
  const LocalMap& map() const noexcept { return map_; }
  const Localiser& localiser() const noexcept { return loc_; }
  /// The head targets of the last tick, and the mode that moved them.
  const HeadAngles& head_targets() const noexcept { return head_.target(); }
  HeadMode head_mode() const noexcept { return head_mode_; }
  /// Transitions since start, and the i-th most recent one (0: the last; i < the
  /// smaller of num_transitions() and kTransitionLog).
  int32_t num_transitions() const noexcept { return num_transitions_; }
  /// Decisions ApproachBall turned to a ball far away where its FLC stood (far_stand_turn_steps).
  int32_t far_stand_turns() const noexcept { return far_stand_turns_; }
  /// AlignToGoal's orbits turned the other way for being blocked (its reverse_after_s).
  int32_t align_reversals() const noexcept { return align_.reversals(); }
  /// Landmark glances begun since start.
  int32_t landmark_glances() const noexcept { return landmark_glances_; }
  Transition recent_transition(int i) const noexcept;
  const AttackerParams& params() const noexcept { return p_; }
  /// The attack's aim (Task::kAttack): a point on the pitch (a team-mate, field frame), by the
  /// pose, as Task::kPass aims at its target -- the approach's alpha, AlignToGoal's and the
  /// kick's aim -- until aim_at_goal(). The team layer sets it for a pass (docs/match.md).
  void aim_at(double x_m, double y_m) noexcept {
    aim_point_ = true;
    aim_x_m_ = x_m;
    aim_y_m_ = y_m;
  }
  void aim_at_goal() noexcept { aim_point_ = false; }
  /// Aiming at a point (Task::kPass's target, or the attack's aim_at), not at the goal.
  bool aims_at_point() const noexcept {
    return p_.task == Task::kPass || (p_.task == Task::kAttack && (aim_point_ || p_.shoot_by_pose));
  }

 private:
  /// The state for this decision, from the decision's FLC inputs (inputs()).
  State next_state(State s, const FlcInputs& in) const noexcept;
  /// The FLC's inputs: the map's, with alpha toward the dribble target (by `pose`) in
  /// Task::kDribble, the Block FLC's (block_inputs) in Task::kBlock.
  FlcInputs inputs(const localisation::PoseEstimate& pose) const noexcept;
  void enter(State s, int64_t utime) noexcept;
  HeadMode head_mode(HeadMode wanted, int64_t utime) noexcept;
  /// The |alpha| within which the attack kicks (aligned_deg, or the goal's opening).
  double aim_deg() const noexcept;
  /// Whether the kick's aim is known: the attack aims at the map's goal, the pass at the
  /// team-mate, whose place the pose always gives.
  bool aim_known() const noexcept { return aims_at_point() || map_.goal().known; }
  /// The point aimed at (aims_at_point()), field frame.
  double aim_x_m() const noexcept {
    return p_.task == Task::kPass ? p_.target_x_m
           : aim_point_           ? aim_x_m_
           : aims_at_corner()     ? p_.localiser.field.length_m / 2 - p_.corner_back_m
                                  : p_.localiser.field.length_m / 2;  // shoot_by_pose
  }
  /// Shooting by the pose with the ball in the corner (in_corner()): the aim is the goal's
  /// front, corner_back_m before its line, not the goal.
  bool aims_at_corner() const noexcept {
    return aims_at_point() && p_.task != Task::kPass && !aim_point_ && in_corner();
  }
  double aim_y_m() const noexcept {
    return p_.task == Task::kPass ? p_.target_y_m : aim_point_ ? aim_y_m_ : 0.0;
  }
  /// Shooting by the pose: the ball, where the pose puts it, beside the opponent goal within
  /// corner_depth_m of its line (corner_depth_m > 0).
  bool in_corner() const noexcept;
  /// AlignToGoal's way round near the opponent goal line (orbit_off_line_m): SIDE_LEFT or
  /// SIDE_RIGHT, or STOP where alpha's side decides.
  gait::StepCommand orbit_way(const localisation::PoseEstimate& pose) const noexcept;
  /// Whether the Kick state may shoot (shoot_within_m): not a dribble.
  bool shoots_here() const noexcept;
  bool landmark_glance(HeadMode wanted, int64_t utime) noexcept;
  /// The pose the decision is taken on: the localiser's, moved ahead by the pending motion
  /// while a decision looks through the delay (predict_pending).
  localisation::PoseEstimate pose() const noexcept;

  AttackerParams p_;
  LocalMap map_;
  Localiser loc_;
  HeadController head_;
  LookForBall look_;
  ApproachBall approach_;
  std::optional<ApproachBall> task_flc_;  // Dribble's, or the Shoot FLC
  AlignToGoal align_;
  Kick kick_;
  State state_ = State::kLookForBall, previous_ = State::kLookForBall;
  int64_t entered_utime_ = 0;
  bool started_ = false;
  int kick_steps_done_ = 0;
  int approach_stands_ = 0;      // the approach FLC's decisions in a row to stand near the ball
  int far_stands_ = 0;           // ... to stand far from it (AttackerParams::far_stand_turn_steps)
  int32_t far_stand_turns_ = 0;  // decisions turned to the ball for it
  int64_t last_vision_utime_ = 0;
  bool have_vision_ = false;
  // head mode bookkeeping (for the scan phase and the glances)
  HeadMode head_mode_ = HeadMode::kScan;
  int64_t head_mode_utime_ = 0;
  bool glancing_ = false, glance_for_unknown_ = false;
  int64_t glance_utime_ = 0, glance_end_utime_ = INT64_MIN / 2;
  bool landmark_glancing_ = false;
  int64_t landmark_glance_utime_ = 0, landmark_glance_end_utime_ = INT64_MIN / 2;
  int64_t last_landmark_utime_ = INT64_MIN / 2;  // the last frame a landmark reached the filter
  int64_t last_beacon_utime_ = INT64_MIN / 2;    // ... a beacon did
  int32_t beacon_frames_ = 0;                    // the localiser's frames with a beacon then
  int32_t landmark_frames_ = 0;                  // the localiser's frame count then
  int32_t landmark_glances_ = 0;
  int64_t last_utime_ = 0;
  bool predicting_ = false;  // a decision on the map and pose moved ahead (predict_pending)
  Odometry predicted_;
  bool aim_point_ = false;  // aim_at()
  double aim_x_m_ = 0, aim_y_m_ = 0;
  HeadMode wanted_head_ = HeadMode::kScan;
  DecisionRecord record_;
  std::array<Transition, kTransitionLog> ring_{};
  int32_t num_transitions_ = 0;
};

}  // namespace quadfuzz::behaviors
