// The game controller and referee of a simulated match (docs/match.md): kick-offs (the
// robots put on their places, the ball on the centre spot, SET for a while, then PLAYING),
// goals for either side (sim::ball_in_goal at both ends), the ball out of play put back at
// its throw-in point, halves, the score, and fallen robots stood up where they lie (clear of
// the ball), robots wedged inside a goal taken out, and robots stuck on another robot or
// over the ball parted. It acts
// on the world as the league's referees did with their hands, and tells the robots the
// game's state (game_state_t). Host side.
#pragma once

#include <quadfuzz/game_state_t.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "quadfuzz/match/match.hpp"

namespace quadfuzz::match {

class GameController {
 public:
  /// `team_of`/`number_of`: each of the world's robots' team and player number; `stance`:
  /// the joints a placed robot stands in.
  GameController(const MatchSpec& spec, std::vector<int> team_of, std::vector<int> number_of,
                 const sim::JointArray& stance);

  /// The first kick-off (red's): every robot on its place, the ball on the spot, SET.
  void start(sim::World& w);
  /// After each physics step: the clock, goals, the ball out of play, falls, robots inside a
  /// goal (taken out after in_goal_s), the halves.
  void after_step(sim::World& w);

  bool playing() const { return state_ == game_state_t::PLAYING; }
  bool finished() const { return state_ == game_state_t::FINISHED; }
  /// The robots were placed for a kick-off since the last call (their controllers restart
  /// from their places), and clears it.
  bool take_kickoff();
  int kickoff_team() const { return kickoff_team_; }
  /// Robot i's kick-off place in its team's frame: the last kick-off's (red's first one before
  /// start()).
  sim::RobotPose2D place_of(int i) const;
  /// Robot i is down and waiting to be stood up.
  bool fallen(int i) const { return fallen_since_[static_cast<size_t>(i)] >= 0; }

  game_state_t message(int64_t utime);
  /// A change of state since the last message (send one now).
  bool changed() const { return changed_; }

  const std::array<int, 2>& goals() const { return goals_; }
  int outs() const { return outs_; }
  int falls() const { return falls_; }
  int falls_of(int i) const { return falls_of_[static_cast<size_t>(i)]; }
  const std::vector<double>& goal_times_s() const { return goal_times_s_; }
  const std::vector<int>& goal_teams() const { return goal_teams_; }
  /// For each goal, the half it was scored in (1-based; the first half's kick-off is
  /// MatchSpec::first_kickoff's, the second's the other team's).
  const std::vector<int>& goal_halves() const { return goal_halves_; }
  /// For each goal, the robot (world index) that touched the ball last before it went in, -1
  /// if none did.
  const std::vector<int>& goal_touchers() const { return goal_touchers_; }
  /// Times robot i was taken out of a goal (see after_step).
  int goal_removals_of(int i) const { return removals_of_[static_cast<size_t>(i)]; }
  /// Times robot i was parted from a robot or the ball it was stuck on (see after_step).
  int partings_of(int i) const { return partings_of_[static_cast<size_t>(i)]; }

 private:
  void kick_off(sim::World& w, int team);
  void throw_in(const sim::World& w);
  void take_out_of_goals(sim::World& w, int64_t now);
  void part_stuck_robots(sim::World& w, int64_t now);
  /// Whether robot i can be put at `p`: kBallClearM from the ball, kRobotClearM from every
  /// other robot (this step's truths).
  bool clear_for(size_t i, const Eigen::Vector2d& p, const Eigen::Vector2d& ball) const;
  static constexpr double kBallClearM = 0.35, kRobotClearM = 0.3;

  MatchSpec spec_;
  sim::FieldSpec field_;
  std::vector<int> team_of_, number_of_;
  sim::JointArray stance_;
  int8_t state_ = game_state_t::INITIAL;
  int half_ = 1;
  int kickoff_team_ = kRed;
  int64_t set_until_us_ = 0;
  double half_played_s_ = 0;
  bool kickoff_taken_ = true, changed_ = true;
  std::array<int, 2> goals_{};
  int outs_ = 0, falls_ = 0, kickoffs_ = 0;
  int32_t seq_ = 0;
  std::vector<double> goal_times_s_;
  std::vector<int> goal_teams_, goal_touchers_, goal_halves_;
  std::vector<int64_t> fallen_since_;
  std::vector<int> falls_of_;
  std::vector<sim::Truth> truths_;      // every robot's, this step (after_step)
  std::vector<int64_t> in_goal_since_;  // -1: not inside a goal
  std::vector<int> removals_of_;
  // Stuck robots: where each last moved (x, y, heading) and since when it has stood caught.
  std::vector<Eigen::Vector3d> still_at_;
  std::vector<int64_t> caught_since_;  // -1: moving, or not caught
  std::vector<int> partings_of_;
  // A throw-in waiting for its point to be clear of robots: the points to try, in order.
  std::vector<sim::Vec3> throw_in_points_;
  size_t throw_in_next_ = 0;
};

}  // namespace quadfuzz::match
