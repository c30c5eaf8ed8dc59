#include "quadfuzz/match/game_controller.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace quadfuzz::match {

GameController::GameController(const MatchSpec& spec, std::vector<int> team_of,
                               std::vector<int> number_of, const sim::JointArray& stance)
    : spec_(spec),
      field_(spec.scenario.world.field),
      team_of_(std::move(team_of)),
      number_of_(std::move(number_of)),
      stance_(stance),
      fallen_since_(team_of_.size(), -1),
      falls_of_(team_of_.size(), 0),
      in_goal_since_(team_of_.size(), -1),
      removals_of_(team_of_.size(), 0),
      still_at_(team_of_.size(), Eigen::Vector3d::Zero()),
      caught_since_(team_of_.size(), -1),
      partings_of_(team_of_.size(), 0) {
  if (team_of_.size() != number_of_.size())
    throw std::invalid_argument("GameController: one team and one number per robot");
  for (size_t i = 0; i < team_of_.size(); ++i)
    if ((team_of_[i] != kRed && team_of_[i] != kBlue) || number_of_[i] < 1 ||
        number_of_[i] > kPlaces)
      throw std::invalid_argument("GameController: robot " + std::to_string(i) +
                                  ": expected team red or blue and a number 1.." +
                                  std::to_string(kPlaces));
}

sim::RobotPose2D GameController::place_of(int i) const {
  const size_t k = static_cast<size_t>(i);
  return kickoff_place(field_, number_of_[k], team_of_[k] == kickoff_team_);
}

void GameController::kick_off(sim::World& w, int team) {
  kickoff_team_ = team;
  for (size_t i = 0; i < team_of_.size(); ++i) {
    const sim::RobotPose2D own = place_of(static_cast<int>(i));
    w.stand_robot(static_cast<int>(i), to_team(team_of_[i], own), stance_);  // red's = sim's
    fallen_since_[i] = -1;
    in_goal_since_[i] = -1;
    caught_since_[i] = -1;
  }
  if (!w.place_ball(sim::Vec3(0, 0, 0)))
    throw std::runtime_error("kick-off: a robot's place is within 0.3 m of the centre spot");
  throw_in_points_.clear();
  state_ = game_state_t::SET;
  set_until_us_ = w.utime() + static_cast<int64_t>(std::llround(spec_.set_s * 1e6));
  kickoff_taken_ = false;
  ++kickoffs_;
  changed_ = true;
}

void GameController::start(sim::World& w) {
  kick_off(w, spec_.first_kickoff);
}

bool GameController::take_kickoff() {
  const bool k = !kickoff_taken_;
  kickoff_taken_ = true;
  return k;
}

// The league's throw-in: the ball back on the pitch 1 m from where it left, toward the goal
// of the team that touched it last, inside the lines; a point a robot stands on is tried
// again later, or the next one.
void GameController::throw_in(const sim::World& w) {
  const sim::Vec3 b = w.truth().ball;
  const int toucher = w.ball_last_touched_by();
  const double toward_own = toucher < 0                                      ? 0.0
                            : team_of_[static_cast<size_t>(toucher)] == kRed ? -1.0
                                                                             : 1.0;
  const double hx = field_.length_m / 2 - 0.6, hy = field_.width_m / 2 - 0.4;
  const double x = std::clamp(b.x() + toward_own * 1.0, -hx, hx);
  const double y = std::clamp(b.y(), -hy, hy);
  throw_in_points_ = {sim::Vec3(x, y, 0), sim::Vec3(std::clamp(x + 0.5, -hx, hx), y, 0),
                      sim::Vec3(std::clamp(x - 0.5, -hx, hx), y, 0), sim::Vec3(x, y * 0.5, 0),
                      sim::Vec3(0, 0, 0)};
  throw_in_next_ = 0;
  ++outs_;
  changed_ = true;
}

bool GameController::clear_for(size_t i, const Eigen::Vector2d& p,
                               const Eigen::Vector2d& ball) const {
  if ((p - ball).norm() < kBallClearM) return false;
  for (size_t j = 0; j < team_of_.size(); ++j)
    if (j != i && (truths_[j].body.translation().head<2>() - p).norm() < kRobotClearM) return false;
  return true;
}

// A robot whose body is behind a goal line between the goal's walls cannot turn there, and
// the paper's attacker has no way out (robots sat in a goal for over a minute): after
// in_goal_s the referee takes it out, 0.5 m in front of the line, facing the field, clear of
// the ball and of the other robots.
void GameController::take_out_of_goals(sim::World& w, int64_t now) {
  if (spec_.in_goal_s <= 0) return;
  const double line = field_.length_m / 2, mouth = field_.goal_width_m / 2 + 0.1;
  for (size_t i = 0; i < team_of_.size(); ++i) {
    const sim::Truth& t = truths_[i];
    const Eigen::Vector2d at = t.body.translation().head<2>();
    const bool inside = std::fabs(at.x()) > line && std::fabs(at.y()) < mouth;
    if (!inside || fallen_since_[i] >= 0) {
      in_goal_since_[i] = -1;
      continue;
    }
    if (in_goal_since_[i] < 0) in_goal_since_[i] = now;
    if (static_cast<double>(now - in_goal_since_[i]) < spec_.in_goal_s * 1e6) continue;
    const double side = at.x() > 0 ? 1.0 : -1.0;
    const double x = side * (line - 0.5);
    const double y = std::clamp(at.y(), -field_.goal_width_m / 2, field_.goal_width_m / 2);
    const Eigen::Vector2d ball = t.ball.head<2>();
    const std::array<Eigen::Vector2d, 5> tries = {
        Eigen::Vector2d(x, y), Eigen::Vector2d(x, y + 0.45), Eigen::Vector2d(x, y - 0.45),
        Eigen::Vector2d(x - side * 0.45, y), Eigen::Vector2d(x, y + (y > 0 ? -0.9 : 0.9))};
    Eigen::Vector2d place = tries[0];
    for (const Eigen::Vector2d& p : tries)
      if (clear_for(i, p, ball)) {
        place = p;
        break;
      }
    w.stand_robot(static_cast<int>(i), {place.x(), place.y(), side > 0 ? M_PI : 0.0}, stance_);
    truths_[i] = w.truth(static_cast<int>(i));
    in_goal_since_[i] = -1;
    ++removals_of_[i];
  }
}

// Robots lock together (seen: two back to back, their centres 110 mm apart, both turning on
// the spot without turning for 55 s) or stand over the ball with it under the chin (47 s in
// LookForBall, the ball out of sight), and neither has a way out; a referee's hands part
// them. A robot that has not moved 0.1 m nor turned 15 deg for stuck_s while another robot's
// centre is within kNearRobotM of its own (closer than a body's length: in contact) or the
// ball within kOverBallM, is moved kPartM away from them (the other robot, the ball), facing
// as it did, to the first of five directions clear of the ball (0.35 m) and of the other
// robots (0.3 m), inside the lines.
void GameController::part_stuck_robots(sim::World& w, int64_t now) {
  constexpr double kNearRobotM = 0.25, kOverBallM = 0.15, kPartM = 0.3;
  constexpr double kMovedM = 0.1, kTurnedRad = 15 * M_PI / 180;
  if (spec_.stuck_s <= 0) return;
  const Eigen::Vector2d ball = w.truth().ball.head<2>();
  const double hx = field_.length_m / 2 - 0.2, hy = field_.width_m / 2 - 0.2;
  // First who is due, and away from what (the other robots near it, the ball under it), all
  // from where they stand now: two robots stuck together are parted both, each from the other.
  std::vector<std::pair<size_t, Eigen::Vector2d>> due;
  for (size_t i = 0; i < team_of_.size(); ++i) {
    const sim::Truth& t = truths_[i];
    const Eigen::Vector2d at = t.body.translation().head<2>();
    const bool moved =
        (at - still_at_[i].head<2>()).norm() > kMovedM ||
        std::fabs(std::remainder(t.heading_rad - still_at_[i].z(), 2 * M_PI)) > kTurnedRad;
    if (moved || fallen_since_[i] >= 0) {
      still_at_[i] = {at.x(), at.y(), t.heading_rad};
      caught_since_[i] = -1;
      continue;
    }
    Eigen::Vector2d away = Eigen::Vector2d::Zero();
    bool caught = false;
    for (size_t j = 0; j < team_of_.size(); ++j) {
      const Eigen::Vector2d d = at - truths_[j].body.translation().head<2>();
      if (j == i || d.norm() >= kNearRobotM) continue;
      caught = true;
      away += d.norm() > 1e-6 ? d.normalized() : Eigen::Vector2d(1, 0);
    }
    if ((at - ball).norm() < kOverBallM) {
      caught = true;
      away += (at - ball).norm() > 1e-6 ? (at - ball).normalized() : Eigen::Vector2d(1, 0);
    }
    if (!caught) {
      caught_since_[i] = -1;
      continue;
    }
    if (caught_since_[i] < 0) caught_since_[i] = now;
    if (static_cast<double>(now - caught_since_[i]) < spec_.stuck_s * 1e6) continue;
    if (away.norm() < 1e-6)  // held from both sides alike: backwards
      away = Eigen::Vector2d(-std::cos(t.heading_rad), -std::sin(t.heading_rad));
    due.emplace_back(i, away.normalized());
  }
  for (const auto& [i, away] : due) {
    const sim::Truth& t = truths_[i];
    const Eigen::Vector2d at = t.body.translation().head<2>();
    // Over the ball, far enough that the ball is clear of it.
    const double part = std::max(kPartM, kBallClearM + 0.05 - (at - ball).norm());
    std::optional<Eigen::Vector2d> place;
    for (const double turn : {0.0, M_PI / 3, -M_PI / 3, 2 * M_PI / 3, -2 * M_PI / 3}) {
      const Eigen::Vector2d dir = Eigen::Rotation2Dd(turn) * away;
      const Eigen::Vector2d p(std::clamp(at.x() + part * dir.x(), -hx, hx),
                              std::clamp(at.y() + part * dir.y(), -hy, hy));
      if (clear_for(i, p, ball)) {
        place = p;
        break;
      }
    }
    if (!place) continue;  // nowhere clear now: the next step tries again
    const double heading = t.heading_rad;
    w.stand_robot(static_cast<int>(i), {place->x(), place->y(), heading}, stance_);
    truths_[i] = w.truth(static_cast<int>(i));
    still_at_[i] = {place->x(), place->y(), heading};
    caught_since_[i] = -1;
    ++partings_of_[i];
  }
}

void GameController::after_step(sim::World& w) {
  const int64_t now = w.utime();
  const double dt = spec_.scenario.world.physics.step_s;
  if (state_ == game_state_t::FINISHED) return;
  if (state_ == game_state_t::SET && now >= set_until_us_) {
    state_ = game_state_t::PLAYING;
    changed_ = true;
  }
  // Falls: a robot down for fallen_s is stood up where it lies, facing as it did -- but not
  // over the ball: within kBallClearM of it, it is moved out to kBallClearM along the line
  // from the ball (stood over the ball it rested on it, its paws off the ground, for 50 s).
  // Every robot's truth once a step (falls and goals read it), again only for one moved.
  truths_.resize(team_of_.size());
  for (size_t i = 0; i < team_of_.size(); ++i)
    truths_[i] = w.truth(static_cast<int>(i));
  for (size_t i = 0; i < team_of_.size(); ++i) {
    const sim::Truth& t = truths_[i];
    if (t.fell && fallen_since_[i] < 0) {
      fallen_since_[i] = now;
      ++falls_;
      ++falls_of_[i];
      changed_ = true;  // game_state_t.held
    }
    if (fallen_since_[i] >= 0 &&
        static_cast<double>(now - fallen_since_[i]) >= spec_.fallen_s * 1e6) {
      Eigen::Vector2d at = t.body.translation().head<2>();
      const Eigen::Vector2d ball = t.ball.head<2>();
      if ((at - ball).norm() < kBallClearM) {
        const Eigen::Vector2d away =
            (at - ball).norm() > 1e-6 ? (at - ball).normalized() : Eigen::Vector2d(-1, 0);
        at = ball + kBallClearM * away;
      }
      w.stand_robot(static_cast<int>(i), {at.x(), at.y(), t.heading_rad}, stance_);
      truths_[i] = w.truth(static_cast<int>(i));
      fallen_since_[i] = -1;
      changed_ = true;
    }
  }
  if (state_ != game_state_t::PLAYING) return;
  take_out_of_goals(w, now);
  part_stuck_robots(w, now);
  half_played_s_ += dt;
  const sim::Vec3 ball = w.truth().ball;
  const double r = spec_.scenario.world.ball.radius_m;
  const sim::Vec3 turned = to_team(kBlue, ball);  // the yellow goal's tests are the turned ball's
  int scorer = -1;
  if (sim::ball_in_goal(field_, r, ball)) scorer = kRed;  // the sky-blue goal, at +x
  if (sim::ball_in_goal(field_, r, turned)) scorer = kBlue;
  if (scorer >= 0) {
    ++goals_[static_cast<size_t>(scorer)];
    goal_times_s_.push_back(static_cast<double>(now) * 1e-6);
    goal_teams_.push_back(scorer);
    goal_halves_.push_back(half_);
    goal_touchers_.push_back(w.ball_last_touched_by());
    kick_off(w, 1 - scorer);
    return;
  }
  const bool out =
      sim::ball_out_of_play(field_, r, ball) && sim::ball_out_of_play(field_, r, turned);
  if (out && throw_in_points_.empty()) throw_in(w);
  if (!throw_in_points_.empty()) {
    if (w.place_ball(throw_in_points_[throw_in_next_])) {
      throw_in_points_.clear();
    } else {
      throw_in_next_ = (throw_in_next_ + 1) % throw_in_points_.size();
    }
  }
  if (half_played_s_ >= spec_.seconds / spec_.halves) {
    if (half_ < spec_.halves) {
      ++half_;
      half_played_s_ = 0;
      kick_off(w, 1 - spec_.first_kickoff);  // the other team's
    } else {
      state_ = game_state_t::FINISHED;
      changed_ = true;
    }
  }
}

game_state_t GameController::message(int64_t utime) {
  game_state_t m{};
  m.utime = utime;
  m.seq = seq_++;
  m.state = state_;
  m.half = static_cast<int8_t>(half_);
  m.seconds_left = std::max(0.0, spec_.seconds / spec_.halves - half_played_s_);
  m.kickoff_team = static_cast<int8_t>(kickoff_team_);
  m.score[0] = static_cast<int16_t>(goals_[0]);
  m.score[1] = static_cast<int16_t>(goals_[1]);
  m.goals = goals_[0] + goals_[1];
  m.outs = outs_;
  m.kickoffs = kickoffs_;
  for (size_t i = 0; i < team_of_.size(); ++i)
    m.held[team_of_[i]][number_of_[i] - 1] = fallen(static_cast<int>(i));
  changed_ = false;
  return m;
}

}  // namespace quadfuzz::match
