// A simulated match (docs/match.md): two teams of up to four robots in one ODE world, each
// robot its own controller (the attacker with its team layer), camera and noise stream;
// team messages (team_t) between team-mates through a simulated wireless with loss and
// delay; a game controller that starts and restarts play, counts goals and puts the ball
// back when it leaves the pitch. Lockstep (run_match): one process, the simulator is the
// clock, deterministic for a seed. Distributed (run_match_node): the world, the game
// controller and the wireless in one process paced by the wall clock, every robot's
// controller its own program on LCM (quadfuzz-robot --match; RefereeListener). Host side.
//
// Frames: the simulator's field frame is red's (+x toward the goal red attacks, the
// sky-blue one); blue's robots work in their own frame, turned 180 deg (+x toward the
// yellow goal): their cameras, maps, localisers and messages never see red's frame.
#pragma once

#include <lcm/lcm.h>
#include <quadfuzz/game_state_t.hpp>
#include <quadfuzz/team_t.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/behaviors/team.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::match {

inline constexpr int kRed = 0, kBlue = 1;
const char* team_name(int team) noexcept;
/// The team a name names ("red", "blue"); nullopt for any other.
std::optional<int> team_of(const std::string& name) noexcept;

struct TeamSpec {
  std::vector<int> numbers = {1, 2, 3, 4};  // player numbers (1: the goalie's place)
  bool coordinated = true;  // false: independent attackers, no messages (the baseline)
  double supporter_x_m = behaviors::TeamParams{}.supporter_x_m;  // its place along x from the ball
  double avoid_ball_m = behaviors::TeamParams{}.avoid_ball_m;    // 0: positioning walks through
  double defender_clear_m = behaviors::TeamParams{}.defender_clear_m;    // 0: never plays it
  double defender_mark_m = behaviors::TeamParams{}.defender_mark_m;      // 0: the share's place
  double supporter_clear_m = behaviors::TeamParams{}.supporter_clear_m;  // 0: never plays it
  double defender_max_x_m = behaviors::TeamParams{}.defender_max_x_m;    // never further up
  bool pass = behaviors::TeamParams{}.pass;  // the attacker passes to a mate ahead of the ball
  double goalie_search_m = behaviors::TeamParams{}.goalie_search_m;  // 0: the goalie stands
  double goalie_search_s = behaviors::TeamParams{}.goalie_search_s;
  double sprint_to_place_m = behaviors::TeamParams{}.sprint_to_place_m;  // 0: MF to a place
  // The Block FLC the team's goalie plays while a shot comes at it (goalie_block_flc, read
  // and checked with the file; none: the goalie keeps to its place).
  std::optional<behaviors::ApproachBall> goalie_block;
  // The team's own robot file (robot_config, read and checked with the match file): its keys
  // over the robot configuration every robot plays with (quadfuzz match --config's, or the
  // defaults). Empty: that one alone.
  std::string robot_config_text, robot_config_source;
};

struct RadioSpec {
  double loss = 0;         // the chance a message does not reach one team-mate
  double delay_s = 0.05;   // every message's delay ...
  double jitter_s = 0.03;  // ... plus a uniform share of this
  double send_every_s = 0.2;
};

struct MatchSpec {
  std::string name;
  scenario::Scenario scenario;  // world, camera, controller, FLC (the [match] scenario)
  double seconds = 120;         // of play, both halves
  int halves = 2;
  double set_s = 2;          // robots stand still this long before each kick-off
  double fallen_s = 3;       // a fallen robot is stood up where it lies after this long
  double in_goal_s = 2;      // a robot inside a goal is taken out after this long (0: never)
  double stuck_s = 5;        // a robot stuck on another or over the ball is parted after this long
                             // (0: never)
  int first_kickoff = kRed;  // the first half's kick-off (the second's is the other team's)
  RadioSpec radio;
  std::array<TeamSpec, 2> teams;
  uint64_t seed = 1;
  int robots() const { return static_cast<int>(teams[0].numbers.size() + teams[1].numbers.size()); }
};

struct MatchLoad {
  std::optional<MatchSpec> match;
  std::vector<std::string> errors;  // "FILE:LINE: key: expected ..."
};
/// Reads a match file (docs/match.md); its [match] scenario is read too (relative to the
/// match file). A team naming more robots than the field has start places, a duplicate
/// number or one outside 1..kPlaces is an error naming the key.
MatchLoad load_match(const std::string& path, const std::string& default_model);
MatchLoad parse_match(const std::string& toml_text, const std::string& source,
                      const std::string& base_dir, const std::string& default_model);

/// The start places of a field: one per player number, in the team's own frame.
inline constexpr int kPlaces = 4;
/// Player `number`'s kick-off place (team frame): the kicking team's number 2 stands behind
/// the ball, the other team's outside the centre circle.
sim::RobotPose2D kickoff_place(const sim::FieldSpec& field, int number, bool kicking);

/// The field as blue sees it: goals' colours swapped, beacons turned 180 deg about the spot.
sim::FieldSpec turned_field(const sim::FieldSpec& f);
/// Red's frame to `team`'s and back (a half turn for blue; red's is the simulator's).
sim::RobotPose2D to_team(int team, const sim::RobotPose2D& p);
sim::Vec3 to_team(int team, const sim::Vec3& p);
sim::Pose to_team(int team, const sim::Pose& p);

/// What robot `number` of `team` plays with: its team's view of the field, the controller's
/// configuration (`base` with the attack task and that field's landmarks), its team layer's
/// parameters and its goalie's Block FLC (in `spec`; null if none). Both modes build their
/// robots with it.
struct PlayerSetup {
  int team = kRed, number = 2;
  sim::FieldSpec field;  // as the robot's team sees it
  runtime::RobotConfig config;
  behaviors::TeamParams team_params;
  const behaviors::ApproachBall* goalie_block = nullptr;
};
PlayerSetup player_setup(const MatchSpec& spec, const runtime::RobotConfig& base, int team,
                         int number);
/// The errors of each team's own robot file read over `base` (RobotConfig::validate's too,
/// such as the paw kick with a gait it does not fit), each naming that file; empty: every
/// robot plays as player_setup sets it up (which, given a file with errors, would keep `base`).
std::vector<std::string> team_config_errors(const MatchSpec& spec,
                                            const runtime::RobotConfig& base);

/// A robot's side of the game controller (the distributed mode's robots): from the
/// game_state_t it hears, whether to stand (before the first one, while play is not on and
/// while the referee holds it) and, when the kick-offs grow, its kick-off place to restart
/// from (its team's frame). No heap.
class RefereeListener {
 public:
  RefereeListener(const sim::FieldSpec& field, int team, int number) noexcept
      : field_(field), team_(team), number_(number) {}
  /// Takes a validated message; true and `place` when the robot is to restart from it.
  bool hear(const game_state_t& m, sim::RobotPose2D& place) noexcept;
  bool stand() const noexcept { return stand_; }
  int32_t messages() const noexcept { return messages_; }

 private:
  sim::FieldSpec field_;
  int team_, number_;
  bool stand_ = true;
  int32_t kickoffs_ = 0, messages_ = 0, seq_ = 0;
};

/// The league's wireless between team-mates: each message reaches each team-mate unless lost,
/// after its delay; encoded as team_t on the wire. Deterministic for a seed.
class TeamRadio {
 public:
  TeamRadio(const RadioSpec& spec, uint64_t seed) : spec_(spec), rng_(seed) {}
  /// Sends `m` to every robot of `to` (the receivers' indices).
  void send(const team_t& m, const std::vector<int>& to, int64_t utime);
  /// The messages due by `utime`, each with its receiver, in the order they are due.
  void deliver(int64_t utime, const std::function<void(int to, const team_t&)>& take);
  int64_t sent() const { return sent_; }
  int64_t copies() const { return copies_; }
  int64_t lost() const { return lost_; }

 private:
  struct InFlight {
    int64_t due = 0;
    int64_t order = 0;
    int to = 0;
    std::vector<unsigned char> bytes;
  };
  RadioSpec spec_;
  std::mt19937_64 rng_;
  std::vector<InFlight> flight_;
  int64_t sent_ = 0, copies_ = 0, lost_ = 0, order_ = 0;
};

/// Per robot over a match.
struct RobotFigures {
  int team = 0, number = 0;
  bool coordinated = true;
  std::array<double, behaviors::kNumRoles> role_s{};  // time in each role, s
  int32_t role_switches = 0;
  int32_t unsticks = 0;  // times it backed off, stuck on the way to its place
  int32_t falls = 0;
  int32_t goal_removals = 0;  // times the referee took it out of a goal
  int32_t partings = 0;  // times the referee parted it from a robot or the ball it was stuck on
  int32_t blocks = 0;    // the goalie's decisions by its Block FLC
  int32_t passes = 0;    // kicks begun aiming at a team-mate
  // Of them, those whose ball the next robot to touch it (other than the passer, within 8 s)
  // was a team-mate, and those an opponent touched first.
  int32_t passes_received = 0, passes_taken = 0;
  double distance_m = 0;  // walked
  // The longest stretch without moving 0.1 m or turning 15 deg while play was on, not counting
  // the time waiting at its place on purpose (Intention::kWait) or lying fallen.
  double idle_max_s = 0;
  int32_t messages_heard = 0, messages_rejected = 0;
  int32_t decisions = 0;
  double loc_median_m = 0;  // its pose estimate against the truth (its team's frame), per decision
  // The distributed mode's bus, per robot: its joint targets taken and refused (decoding or
  // sequence), its behavior_t refused, its team messages refused (a sender other than the
  // robot on its channel, or bad encoding).
  int64_t targets_received = 0, targets_rejected = 0;
  int32_t behaviors_rejected = 0, team_rejected = 0;
};

struct MatchResult {
  std::array<int, 2> goals{};
  int outs = 0;
  double sim_time_s = 0, wall_time_s = 0;
  std::vector<RobotFigures> robots;
  int64_t messages_sent = 0, message_copies = 0, messages_lost = 0;
  // Per team: physics steps in which two team-mates touched (s), and the longest stretch
  // with two or more of them attacking at once while play was on (s).
  std::array<double, 2> mates_touching_s{}, chase_together_max_s{};
  std::vector<double> goal_times_s;
  std::vector<int> goal_teams;
  std::vector<int> goal_halves;  // 1-based; MatchSpec::first_kickoff kicks off the first half
  // For each goal, the robot that touched the ball last (index into `robots`, -1: none) and
  // the role it held then.
  std::vector<int> goal_touchers;
  std::vector<behaviors::Role> goal_toucher_roles;
  int falls = 0;
  bool distributed = false;  // run_match_node's
  int64_t overruns = 0;      // the distributed mode's: ticks that ran past their period
};

struct MatchOptions {
  std::string log_path;    // an LCM log (game_state_t, team_t, every robot's truth_t)
  std::string paths_path;  // CSV of every robot's and the ball's path (tools/plot-match)
  double paths_every_s = 0.2;
};

/// Plays the match. Throws std::runtime_error if the simulation diverges or a file cannot be
/// written.
MatchResult run_match(const MatchSpec& spec, const sim::RobotDescription& robot,
                      const runtime::RobotConfig& config, const behaviors::ApproachBall& approach,
                      const MatchOptions& options = {});

/// The distributed mode: plays the match with every robot's controller a program on `bus`
/// (quadfuzz-robot --match FILE --team T --number N; lcmtypes/channels.hpp names each
/// robot's channels), this process the world, the cameras, the game controller and the
/// wireless (the robots' team_t relayed to their team-mates with the match's loss and
/// delay), paced in real time at the gait's tick. The robots start in `gait`'s stance (the
/// controllers'). A robot with no program stands where it was put. Stops early when `stop`
/// is set. Throws as run_match does.
MatchResult run_match_node(const MatchSpec& spec, const sim::RobotDescription& robot,
                           const gait::GaitParams& gait, lcm_t* bus,
                           const MatchOptions& options = {},
                           const std::atomic<bool>* stop = nullptr);

}  // namespace quadfuzz::match
