// The reactive behaviours (Hu & Gu's hybrid architecture): each a small object from the
// local map to one one-step command and a head mode, decided once per step. Angles in the
// map are SI; ApproachBall converts to the FLC's units (deg, px) at its edge.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/behaviors/head_control.hpp"
#include "quadfuzz/behaviors/local_map.hpp"
#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::behaviors {

struct Decision {
  gait::StepCommand command = gait::StepCommand::kStop;
  HeadMode head = HeadMode::kTrackBall;
};

/// The FLC's inputs in its own units: s1 = theta (deg, ball direction relative to the
/// body, which equals the head pan while the head tracks the ball), s2 = ball size (px),
/// s3 = alpha (deg, goal direction relative to the head, i.e. to the ball direction).
/// While the map knows no goal, alpha is `unknown_goal_alpha_deg`: 0 in the paper's form
/// (the ball alone is approached -- and a STOP at the ball may face any way), 180 to make
/// an FLC treat an unseen goal as behind it (go round the ball until it is seen).
struct FlcInputs {
  double theta_deg = 0, ball_px = 0, alpha_deg = 0;
};
FlcInputs flc_inputs(const LocalMap& map, double unknown_goal_alpha_deg = 0) noexcept;
/// Angle wrapped to (-pi, pi].
double wrap_angle(double a) noexcept;

/// LookForBall: scan with the head for one sweep, then turn the body toward the side the
/// ball was last seen on (left if never), still scanning. A ball lost very close is
/// likely under the camera or beside the body: back off first (back_off_s; the turn waits
/// for it). A ball glimpsed during the
/// search (seen since it began, but not in the last frames: the sweep went past it) is
/// looked at where the map carries it, for up to `glimpse_look_s` after the sighting,
/// rather than swept past again. A ball never seen, or last seen beyond `near_search_within_m`
/// (when that is > 0), is searched for with far sweeps only (HeadMode::kScanFar).
struct LookForBallParams {
  double scan_before_turn_s = 4.0;  // one head sweep
  double too_close_m = 0.35;        // lost this close: under the camera -- back off while scanning
  // How long that back-off lasts (the turn waits for it); 0: the first sweep's length.
  double back_off_s = 6;
  // The head during that back-off: the close sweep (HeadMode::kScanClose: a ball lost under
  // the chin comes back into view from about 0.23 m, beside where it was lost); false: the
  // search's sweeps (before 2026-12-25, last).
  bool back_off_close_scan = true;
  double glimpse_look_s = 0.0;      // look at a glimpsed ball this long (0: sweep on)
  double near_search_within_m = 0;  // last seen within this: near and far sweeps (0: always)
  friend bool operator==(const LookForBallParams&, const LookForBallParams&) = default;
};
class LookForBall {
 public:
  using Params = LookForBallParams;
  explicit LookForBall(const Params& p = {}) noexcept : p_(p) {}
  Decision decide(const LocalMap& map, double time_in_state_s) noexcept;
  /// The map was reset (a kick-off): the ball counts as never seen for the far search, and
  /// as not lost close (no back-off from where it lay before).
  void forget_sightings() noexcept {
    seen_ = false;
    last_seen_m_ = std::numeric_limits<double>::infinity();
  }

 private:
  Params p_;
  bool last_seen_left_ = true;
  bool seen_ = false;  // the ball was in the map since the start or the last kick-off
  double last_seen_m_ = std::numeric_limits<double>::infinity();  // where it was last
};

/// ApproachBall: the fuzzy controller. The result of the last decision is kept for the
/// behaviour record.
class ApproachBall {
 public:
  using Flc = fuzzy::ApproachFlc<double>;
  /// Builds from an FLL spec: three inputs of up to three sets; every singleton must be
  /// named after a one-step command (MF LF RF LT RT BACKWARD STOP ...), or with `kicks` also
  /// after a kick (KICK_LEFT KICK_RIGHT: the Shoot FLC). nullopt + errors.
  static std::optional<ApproachBall> build(const fuzzy::FlcSpec& spec,
                                           std::vector<std::string>* errors, bool kicks = false);
  /// A structure learner standing in for the rule table (host side: learning only). At
  /// every decision on which a rule fired it sees the inputs and the firing strengths and
  /// names the output singleton to execute (an index into the FLC's outputs; outside them:
  /// the FLC's own answer stands). Not owned: it must outlive every copy that points to it.
  class Chooser {
   public:
    virtual ~Chooser() = default;
    virtual int choose(const FlcInputs& in, const Flc::Result& firing, const Flc& flc) noexcept = 0;
  };
  void set_chooser(Chooser* chooser) noexcept { chooser_ = chooser; }

  Decision decide(const LocalMap& map) noexcept;
  /// The decision on inputs given directly (decide() passes the map's flc_inputs()).
  Decision decide(const FlcInputs& inputs) noexcept;
  const Flc::Result& last() const noexcept { return last_; }
  const FlcInputs& last_inputs() const noexcept { return inputs_; }
  const Flc& flc() const noexcept { return flc_; }
  uint32_t no_rule_fired() const noexcept { return no_rule_fired_; }
  uint32_t faults() const noexcept { return faults_; }

 private:
  ApproachBall(const Flc& flc, const std::array<gait::StepCommand, Flc::kMaxOutputs>& map)
      : flc_(flc), command_of_(map) {}
  Flc flc_;
  std::array<gait::StepCommand, Flc::kMaxOutputs> command_of_{};
  Flc::Result last_;
  FlcInputs inputs_;
  uint32_t no_rule_fired_ = 0, faults_ = 0;
  Chooser* chooser_ = nullptr;
};

/// AlignToGoal: orbit the ball -- side steps away from the goal's side, turning to keep the
/// ball ahead and stepping in when it drifts away -- until ball and goal line up. With
/// reverse_after_s > 0, an orbit that does not turn alpha (the aim's direction relative to the
/// ball's, which a turn on the spot leaves alone) by reverse_progress_deg for that long is
/// blocked -- by a goal post, a wall, a robot -- and circles the other way, that way until
/// the state is left or it is blocked again.
struct AlignToGoalParams {
  double face_ball_deg = 20;         // turn to the ball first when it is further off than this
  double close_in_m = 0.45;          // walk in when the ball is further than this
  double back_off_m = 0.30;          // step back when it is closer than this (out of sight below)
  double reverse_after_s = 6;        // blocked this long: circle the other way (0: never)
  double reverse_progress_deg = 10;  // ... blocked: alpha moved less than this
  friend bool operator==(const AlignToGoalParams&, const AlignToGoalParams&) = default;
};
class AlignToGoal {
 public:
  using Params = AlignToGoalParams;
  explicit AlignToGoal(const Params& p = {}) noexcept : p_(p) {}
  /// A new orbit (the FSM enters the state): the way round from alpha's side again.
  void begin() noexcept {
    forced_ = gait::StepCommand::kStop;
    tracking_ = false;
  }
  /// Aligning ball and the aim (the attack's: the map's goal; the pass's: the team-mate): `in`
  /// with its alpha (the aim's direction relative to the ball's), known or not; `t_s` the
  /// time since begin(). `way`: SIDE_LEFT or SIDE_RIGHT to circle that way round instead of
  /// from alpha's side (the attacker's rule near the goal line); a blocked orbit's reversal
  /// still comes first.
  Decision decide(const LocalMap& map, const FlcInputs& in, bool aim_known, double t_s,
                  gait::StepCommand way = gait::StepCommand::kStop) noexcept;
  /// Orbits turned the other way for being blocked, since construction.
  int32_t reversals() const noexcept { return reversals_; }

 private:
  Params p_;
  gait::StepCommand forced_ = gait::StepCommand::kStop;  // the way round once reversed
  bool tracking_ = false;                                // anchor_* hold alpha and its time
  double anchor_alpha_deg_ = 0, anchor_t_s_ = 0;
  int32_t reversals_ = 0;
};

/// Block (the goalie's save): the Block FLC's three inputs, from the map's ball and its
/// motion (LocalMap::ball_motion), in the FLC's units, in this order:
///   cross  where the ball's path crosses the robot's frontal line (body x = 0), mm, + left;
///          the ball's lateral place now when it is not coming (or its motion is unknown)
///   time   until it gets there, s; `never_s` when it is not coming
///   dist   the ball's distance, mm
/// A ball "comes" when it closes faster than `min_closing_m_s` along the body's x.
struct BlockParams {
  double min_closing_m_s = 0.12;
  double never_s = 10;
  double max_cross_m = 2.0;  // |cross| clamped to this
  friend bool operator==(const BlockParams&, const BlockParams&) = default;
};
/// The Block FLC's inputs carried in FlcInputs' three slots: theta_deg = cross (mm),
/// ball_px = time (s), alpha_deg = dist (mm) -- the order of the FLL file's inputs.
FlcInputs block_inputs(const LocalMap& map, const BlockParams& p = {}) noexcept;

/// Intercept: meet a rolling ball where it will be. The ball rolls on from the local map's
/// fit (LocalMap::ball_motion) slowing at ball_decel_m_s2 (the rolling resistance) until it
/// stops; the meeting point is its place at the first time t (in steps of lead_step_s, up to
/// max_lead_s) at which the robot, walking at walk_speed_m_s, could be there: |ball(t)| <=
/// walk_speed t; none by max_lead_s: its place then. A ball rolling slower than
/// min_speed_m_s or than min_speed_se standard errors of its fitted velocity (a still ball
/// seen from afar moves in the fit by its sightings' noise), or of unknown motion, is met
/// where it is.
struct InterceptParams {
  double min_speed_m_s = 0.1;
  double min_speed_se = 3;
  double walk_speed_m_s = 0.15;   // about the trot's MF
  double ball_decel_m_s2 = 0.33;  // the default ball's (5/7 rho g / r)
  // 0 (the default): never lead, the plain approach to where the ball is. Leading loses on a
  // walking robot (docs/behaviours.md §4: the commanded-walk odometry makes a still ball
  // seem to roll); config/intercept_lead.toml sets 4 s.
  double max_lead_s = 0;
  double lead_step_s = 0.1;
  friend bool operator==(const InterceptParams&, const InterceptParams&) = default;
};
/// The meeting point (body frame, m); the map's ball when not leading. Unknown when the
/// map's ball is.
Landmark meeting_point(const LocalMap& map, const InterceptParams& p = {}) noexcept;
/// The approach FLC's inputs toward `point` (theta its bearing, the ball's size there, alpha
/// the goal's direction from it as flc_inputs gives it).
FlcInputs flc_inputs_toward(const LocalMap& map, const Landmark& point,
                            double unknown_goal_alpha_deg = 0) noexcept;

/// The Shoot FLC's inputs (config/shoot.fll), for a ball on the robot's left: theta_deg holds
/// the ball's centre ahead of the body centre (mm), ball_px its distance beside the axis (mm,
/// |y|), alpha_deg the aim's bearing off the axis (deg) toward the ball's side. A ball on the
/// right is the mirror image: `mirrored` is then true and the FLC's command is to be
/// mirrored back (gait::mirror()).
FlcInputs shoot_inputs(const LocalMap& map, double aim_bearing_rad, bool& mirrored) noexcept;

/// Kick: a fast-walk kick -- full speed into the ball, steering to keep it centred.
struct KickParams {
  double steer_deg = 12;  // steer (LF/RF) when the ball is further off centre
  // The paw kick (the gait's KICK_LEFT / KICK_RIGHT), with `paw`: with the goal known within
  // paw_aim_deg of straight ahead and the ball nearer than paw_setup_m, the robot stands
  // (STOP for paw_stand_steps decisions: the walk comes to rest), then kicks with the paw the
  // map puts the ball in front of -- its centre paw_x_min_m..paw_x_max_m ahead of the body
  // centre and paw_y_min_m..paw_y_max_m beside the axis -- and stands paw_wait_steps
  // decisions while the kick runs; a ball outside that box is stepped to (one MF, BACKWARD or
  // side step, then standing again), for at most paw_setup_steps decisions, after which the
  // fast-walk kick plays on. Off: the paper's fast-walk kick only.
  bool paw = false;
  double paw_setup_m = 0.35;
  int paw_stand_steps = 1;
  double paw_x_min_m = 0.13, paw_x_max_m = 0.165;
  double paw_y_min_m = 0.02, paw_y_max_m = 0.065;
  double paw_aim_deg = 20;
  int paw_wait_steps = 4;
  int paw_setup_steps = 9;
  friend bool operator==(const KickParams&, const KickParams&) = default;
};
class Kick {
 public:
  using Params = KickParams;
  explicit Kick(const Params& p = {}) noexcept : p_(p) {}
  /// Aiming at the map's goal.
  Decision decide(const LocalMap& map) noexcept;
  /// Aiming at a target `aim_bearing_rad` off the body's axis (when `aim_known`). With
  /// `shoot` (the Shoot FLC, shoot_inputs) the paw kick's set-up asks it instead of the crisp
  /// box and aim: its LF or RF means no shot (the fast-walk kick plays). `may_shoot` false:
  /// no paw kick is set up (a dribble: the fast-walk kick walks the ball on).
  Decision decide(const LocalMap& map, bool aim_known, double aim_bearing_rad,
                  ApproachBall* shoot = nullptr, bool may_shoot = true) noexcept;
  /// A new kick (the state entered): forget the last one's standing and stepping.
  void begin() noexcept { wait_ = stood_ = setup_ = 0; }
  /// Setting up or running a paw kick (the state should not end meanwhile).
  bool busy() const noexcept { return wait_ > 0 || (setup_ > 0 && setup_ < p_.paw_setup_steps); }
  uint32_t paw_kicks() const noexcept { return paw_kicks_; }  // decided

 private:
  Params p_;
  int wait_ = 0;   // decisions left standing for the kick decided
  int stood_ = 0;  // STOPs in a row while setting up
  int setup_ = 0;  // decisions spent setting up this kick
  uint32_t paw_kicks_ = 0;
};

}  // namespace quadfuzz::behaviors
