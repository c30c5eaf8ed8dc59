// Team play (docs/match.md): what a robot tells its team-mates and hears from them, the
// team model it keeps, the roles (goalie, attacker, supporter, defender) it assigns from what
// it knows, and the command its role gives. It sees only what a real robot would: its own
// pose estimate and local map, and the team messages that reached it.
//
// Frames: the team's own field frame (+x toward the goal it attacks), the frame its robots'
// localisers work in. noexcept, no heap: the team layer runs in the controller's tick.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "quadfuzz/behaviors/attacker.hpp"

namespace quadfuzz::behaviors {

enum class Role : int8_t { kGoalie = 0, kAttacker = 1, kSupporter = 2, kDefender = 3 };
inline constexpr int kNumRoles = 4;
const char* to_string(Role r) noexcept;

enum class Intention : int8_t {
  kSearch = 0,
  kGoToBall = 1,
  kKick = 2,
  kPosition = 3,
  kWait = 4,
  kPass = 5  // at the ball, aiming it at a team-mate
};

/// The content of team_t (team frame, SI).
struct TeamMessage {
  int64_t utime = 0;
  int32_t seq = 0;
  int8_t team = 0, robot = 0;  // team 0 red / 1 blue; player number 1..kMaxTeam
  localisation::PoseEstimate pose;
  bool ball_known = false;
  double ball_x_m = 0, ball_y_m = 0, ball_age_s = 0;
  Role role = Role::kAttacker;
  Intention intention = Intention::kSearch;
  double cost_to_ball_s = 0;
};

/// Why a message was not taken into the team model.
enum class Rejection : uint8_t { kNone, kOtherTeam, kUnknownRobot, kOwnNumber, kStale, kBad };

struct TeamParams {
  int8_t team = 0;              // 0 red, 1 blue
  int8_t number = 2;            // 1..team_size; 1 is the goalie
  int team_size = 4;            // 1..kMaxTeam: numbers beyond are unknown robots
  bool coordinated = true;      // false: an independent attacker (the baseline team)
  double send_every_s = 0.2;    // a message five times a second
  double mate_timeout_s = 2.0;  // a team-mate not heard for this long is out of the model
  // Assignment: the time to the ball (distance / walk speed + turning / turn speed, more
  // behind the ball), the attacker's own cost lowered by the hysteresis bonus so that two
  // robots with about the same cost do not swap every decision.
  double walk_speed_m_s = 0.15, turn_speed_rad_s = 1.0;
  double behind_ball_penalty_s = 3.0;  // on the ball's far side from the goal it attacks
  double attacker_bonus_s = 2.0;
  double ball_age_penalty = 1.0;  // s of cost per s of the ball estimate's age
  // Alone (no team-mate heard): the number's role, but chase a ball within this distance.
  double alone_chase_m = 1.2;
  // Places (team frame, m) and how near counts as there.
  double field_length_m = 5.4, field_width_m = 3.6;
  double place_reached_m = 0.15, place_leave_m = 0.3;
  double place_clear_m = 0.5;  // places keep this far from the goal lines (the goalie's aside)
  // A positioning robot no nearer its place for this long backs off unstick_steps steps.
  double unstick_after_s = 4;
  int unstick_steps = 3;
  // The supporter's place from the ball: along x (+ toward the goal the team attacks; < 0
  // behind the ball) and across, toward the pitch's long axis.
  double supporter_x_m = -0.8, supporter_side_m = 0.7;
  double defender_share = 0.35;    // of the way from the own goal to the ball
  double defender_max_x_m = -0.5;  // never further up than this
  // > 0: the defender marks the ball instead, its place this far from the ball on the line
  // from the ball to the own goal's centre (still never further up than defender_max_x_m):
  // goal-side of the ball, in the way of a push toward that goal. 0: the share above.
  double defender_mark_m = 0;
  double goalie_x_m = 0.25;     // in front of the own goal line
  double goalie_clear_m = 0.7;  // a ball this near the goalie in its area: it clears it
  double goalie_area_x_m = 0.65, goalie_area_y_m = 1.0;  // its area, from the goal line
  // > 0: a goalie on its place that does not see a ball lying within this of it (its mates'
  // ball, or the last it knew, for up to goalie_search_s after it was known) turns toward it,
  // its head sweeping, and steps back from one ahead (under the chin), never over its goal
  // line, instead of standing facing the field: a ball beside it, behind it or at its paws is
  // out of the head's reach. 0: it stands.
  double goalie_search_m = 0;
  double goalie_search_s = 10;
  // > 0: a robot walking straight to its place further than this sprints (SPRINT, the
  // gait's sprint_m_s) instead of MF. 0: MF.
  double sprint_to_place_m = 0;
  double turn_to_place_deg = 35, arc_to_place_deg = 12, face_ball_deg = 25;
  // On the way to its place a robot walks round the ball when it lies in its path (within
  // this much of the straight line, nearer than the place and than avoid_within_m): it passes
  // avoid_ball_m beside it. 0: straight through (walking through the ball pushed it toward
  // the robot's own goal).
  double avoid_ball_m = 0.3, avoid_within_m = 1.2;
  // The defender plays a ball this near it when the ball is further from its own goal than it
  // is (playing it pushes the ball away from that goal), as the goalie clears its area.
  // 0: never.
  double defender_clear_m = 0.5;
  double supporter_clear_m = 0;  // the same for the supporter (0: never)
  // Passing: the attacker at the ball (within pass_near_m of it) aims it at a team-mate ahead
  // of it -- the mate nearer the goal the team attacks than the ball by pass_ahead_m, between
  // pass_min_m and pass_max_m from the ball, its pose's spread and the attacker's own within
  // pass_sigma_m -- unless the ball is within shoot_within_m of that goal's centre; of such
  // mates the one nearest that goal. The mate kept while it stays within pass_keep_m more of
  // those bounds (a mate at the edge would turn the aim to and fro). The aim is the mate's
  // place by the pose (Attacker::aim_at); the kick that follows is the pass. false: the attack
  // always aims at the goal.
  bool pass = false;
  double pass_near_m = 0.65;
  double pass_min_m = 0.6, pass_max_m = 1.6, pass_ahead_m = 0.4;
  double pass_sigma_m = 0.4;
  double shoot_within_m = 1.8;
  double pass_keep_m = 0.2;
  // No pass through an opponent: none the map remembers (LocalMap::obstacles) within this of
  // the ball's path to the mate (0: not looked at).
  double pass_lane_m = 0.25;
  // A supporter that hears a mate passing (Intention::kPass) stops where it is and faces the
  // ball, to meet it (its place, kept from the ball, would walk it away from the pass).
  bool pass_receive_wait = true;
};

/// The place of a positioning role (team frame, m) with the ball at (bx, by) when `ball`,
/// else where the role waits for one: the goalie before its goal, the defender between it
/// and the ball (or marking the ball, defender_mark_m), the supporter behind and inside the
/// ball; never in a goal nor against a line.
void role_place(Role r, const TeamParams& p, bool ball, double bx, double by, double& x_m,
                double& y_m) noexcept;

/// The team-mates as this robot last heard them.
class TeamModel {
 public:
  static constexpr int kMaxTeam = 5;
  explicit TeamModel(const TeamParams& p = {}) noexcept : p_(p) {}
  /// Takes a message heard at `utime` or says why not (counted).
  Rejection hear(const TeamMessage& m, int64_t utime) noexcept;
  /// A mate's last message while fresh (heard within mate_timeout_s), or null.
  const TeamMessage* mate(int number, int64_t utime) const noexcept;
  /// When (this robot's clock) the kept message of `number` was heard; 0 if none.
  int64_t heard_utime(int number) const noexcept {
    return number < 1 || number > kMaxTeam ? 0 : slots_[static_cast<size_t>(number)].heard_utime;
  }
  int fresh_mates(int64_t utime) const noexcept;
  int32_t heard() const noexcept { return heard_; }
  int32_t rejected() const noexcept { return rejected_; }

 private:
  TeamParams p_;
  struct Slot {
    bool valid = false;
    int64_t heard_utime = 0;
    TeamMessage m;
  };
  std::array<Slot, kMaxTeam + 1> slots_{};  // by number
  int32_t heard_ = 0, rejected_ = 0;
};

/// The roles of the team from what one robot knows: one cost per number (negative: not
/// available -- not heard), the current attacker (0: none). Number 1 is the goalie;
/// the cheapest other is the attacker (with the bonus for the current one); of the rest the
/// one nearer the own goal (smaller x) defends, the others support. Ties go to the smaller
/// number. Every robot computes the same roles from the same messages.
struct RoleInputs {
  std::array<double, TeamModel::kMaxTeam + 1> cost_s{};  // index = number; < 0: absent
  std::array<double, TeamModel::kMaxTeam + 1> x_m{};
  int current_attacker = 0;
};
std::array<Role, TeamModel::kMaxTeam + 1> assign_roles(const RoleInputs& in,
                                                       const TeamParams& p) noexcept;

/// Whether an opponent of `team` the map remembers lies within `lane_m` of the segment from
/// the ball to (x_m, y_m) (body frame, m).
bool lane_blocked(const LocalMap& map, int8_t team, double x_m, double y_m, double lane_m) noexcept;

/// The bearing to walk on (robot frame) to a place `d_m` away at `bearing_rad`: the place's
/// own, or, when `ball` (the robot's map's, fresh within 1 s) lies in the way (TeamParams
/// avoid_ball_m, avoid_within_m), toward a point avoid_ball_m beside the ball on the side
/// away from it.
double path_bearing(const Landmark& ball, double bearing_rad, double d_m,
                    const TeamParams& p) noexcept;

/// One robot's team layer: it turns the attacker's decision into its role's, keeps the team
/// model and writes the messages it sends.
class TeamPlayer {
 public:
  /// `goalie_block`: the Block FLC (behaviors::block_inputs; copied; may be null) the goalie
  /// plays while a shot comes at it; without one it keeps to its place.
  explicit TeamPlayer(const TeamParams& p, const ApproachBall* goalie_block = nullptr) noexcept
      : p_(p),
        model_(p),
        block_(goalie_block ? std::optional<ApproachBall>(*goalie_block) : std::nullopt) {}
  /// The command of this decision: the attacker's own when it attacks (or is not
  /// coordinated), its role's otherwise.
  gait::StepCommand decide(const Attacker& a, gait::StepCommand attacker_command,
                           int64_t utime) noexcept;
  /// A message is due at `utime` (every send_every_s).
  bool message_due(int64_t utime) const noexcept;
  /// The message to send now (and counts it).
  TeamMessage message(const Attacker& a, int64_t utime) noexcept;
  Rejection hear(const TeamMessage& m, int64_t utime) noexcept { return model_.hear(m, utime); }
  using Pose = localisation::PoseEstimate;
  /// The ball in the team frame from the robot's own map and `pose` (false: unknown).
  static bool own_ball(const Attacker& a, const Pose& pose, double& x_m, double& y_m) noexcept;
  /// Its time to the ball from `pose` (TeamParams), s; 1000 while it has not seen the ball.
  double cost_to_ball(const Attacker& a, const Pose& pose) const noexcept;

  Role role() const noexcept { return role_; }
  Intention intention() const noexcept { return intention_; }
  const TeamModel& model() const noexcept { return model_; }
  const TeamParams& params() const noexcept { return p_; }
  int32_t role_switches() const noexcept { return role_switches_; }
  /// Times a positioning role found itself stuck and backed off.
  int32_t unsticks() const noexcept { return unsticks_; }
  /// The goalie's decisions taken by the Block FLC (a shot coming).
  int32_t blocks() const noexcept { return blocks_; }
  /// Its messages so far (message() calls).
  int32_t messages_sent() const noexcept { return seq_; }
  /// The pass this decision chose (TeamParams::pass): the mate's number (0: none, aim at the
  /// goal) and its place, team frame. The controller hands it to the attacker (aim_at).
  int pass_to() const noexcept { return pass_to_; }
  double pass_x_m() const noexcept { return pass_x_m_; }
  double pass_y_m() const noexcept { return pass_y_m_; }
  /// Kicks begun while aiming at a mate (the attacker entering Kick with a pass chosen).
  int32_t passes() const noexcept { return passes_; }
  /// Searches the goalie began for a ball lost near it (TeamParams::goalie_search_m).
  int32_t searches() const noexcept { return searches_; }

 private:
  Role default_role() const noexcept;
  // Each of a decision's steps takes the decision's one pose estimate.
  Role choose_role(const Attacker& a, const Pose& pose, int64_t utime) noexcept;
  gait::StepCommand go_to(const Attacker& a, const Pose& pose, double x_m, double y_m,
                          int64_t utime) noexcept;
  /// Waiting (Intention::kWait): turn toward `bearing_rad` (robot frame) beyond
  /// face_ball_deg, else stand.
  gait::StepCommand wait_facing(double bearing_rad) noexcept;
  bool team_ball(const Attacker& a, const Pose& pose, int64_t utime, double& x_m,
                 double& y_m) const noexcept;
  /// The attacker's pass for this decision (pass_to_ and its place).
  void choose_pass(const Attacker& a, const Pose& pose, int64_t utime) noexcept;

  TeamParams p_;
  TeamModel model_;
  std::optional<ApproachBall> block_;
  int32_t blocks_ = 0;
  Role role_ = Role::kAttacker;
  bool started_ = false;
  Intention intention_ = Intention::kSearch;
  bool at_place_ = false;
  int64_t last_sent_utime_ = INT64_MIN / 2;
  int32_t seq_ = 0;
  int32_t role_switches_ = 0;
  double best_place_m_ = 0;  // the nearest to the place since progress_utime_
  int64_t progress_utime_ = 0;
  int backing_ = 0;
  int32_t unsticks_ = 0;
  int pass_to_ = 0;
  double pass_x_m_ = 0, pass_y_m_ = 0;
  int32_t passes_ = 0;
  // The ball as last known (team frame; goalie_search_m) and the goalie's search's way.
  bool last_ball_ = false;
  double last_ball_x_m_ = 0, last_ball_y_m_ = 0;
  int64_t last_ball_utime_ = 0;
  bool searching_ = false, search_left_ = true;
  int32_t searches_ = 0;
  State last_state_ = State::kLookForBall;
};

}  // namespace quadfuzz::behaviors
