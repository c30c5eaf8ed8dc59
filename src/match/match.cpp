#include "quadfuzz/match/match.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "bus_robots.hpp"
#include "match_robots.hpp"
#include "quadfuzz/config/robot_config.hpp"
#include "quadfuzz/config/toml_reader.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/lcmtypes/channels.hpp"
#include "quadfuzz/lcmtypes/validate.hpp"
#include "quadfuzz/match/game_controller.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/sim/camera.hpp"

namespace quadfuzz::match {

const char* team_name(int team) noexcept {
  return team == kRed ? "red" : "blue";
}

std::optional<int> team_of(const std::string& name) noexcept {
  for (int team : {kRed, kBlue})
    if (name == team_name(team)) return team;
  return std::nullopt;
}

// --- the file ------------------------------------------------------------------------------

namespace {

using config::Schema;

// A team's "robots": an array of distinct player numbers 1..kPlaces.
Schema::Reader numbers_reader(std::vector<int>& out, const std::string& preset) {
  return [&out, preset](const toml::node& n, const std::string& name, config::ReadContext& c) {
    const toml::array* a = n.as_array();
    if (!a || a->empty()) {
      c.error(n, name, "expected an array of player numbers, e.g. [1, 2, 3, 4]");
      return;
    }
    if (a->size() > static_cast<size_t>(kPlaces)) {
      c.error(n, name,
              "expected at most " + std::to_string(kPlaces) + " robots: the " + preset +
                  " field has start places for " + std::to_string(kPlaces) + " a team");
      return;
    }
    std::vector<int> v;
    for (const toml::node& e : *a) {
      const auto k = e.value<int64_t>();
      if (!k || !e.is_integer() || *k < 1 || *k > kPlaces) {
        c.error(e, name, "expected player numbers 1.." + std::to_string(kPlaces));
        return;
      }
      if (std::find(v.begin(), v.end(), static_cast<int>(*k)) != v.end()) {
        c.error(e, name, "robot number " + std::to_string(*k) + " twice (a duplicate robot id)");
        return;
      }
      v.push_back(static_cast<int>(*k));
    }
    out = std::move(v);
  };
}

}  // namespace

MatchLoad parse_match(const std::string& text, const std::string& source,
                      const std::string& base_dir, const std::string& default_model) {
  MatchLoad out;
  MatchSpec m;
  m.name = std::filesystem::path(source).stem().string();
  std::string scenario_path;
  double delay_ms = m.radio.delay_s * 1e3, jitter_ms = m.radio.jitter_s * 1e3;
  double send_hz = 1 / m.radio.send_every_s;
  std::array<std::string, 2> block_paths, robot_paths;
  auto team = [&](TeamSpec& t, std::string& block_path, std::string& robot_path) {
    return Schema()
        .custom("robots", numbers_reader(t.numbers, "legged2005"))
        .boolean("coordinated", t.coordinated)
        .number("supporter_x_mm", t.supporter_x_m, -3000, 3000, "mm", 1e-3)
        .number("avoid_ball_mm", t.avoid_ball_m, 0, 1000, "mm", 1e-3)
        .number("defender_clear_mm", t.defender_clear_m, 0, 3000, "mm", 1e-3)
        .number("defender_mark_mm", t.defender_mark_m, 0, 3000, "mm", 1e-3)
        .number("supporter_clear_mm", t.supporter_clear_m, 0, 3000, "mm", 1e-3)
        .number("defender_max_x_mm", t.defender_max_x_m, -2000, 2700, "mm", 1e-3)
        .boolean("pass", t.pass)
        .number("goalie_search_mm", t.goalie_search_m, 0, 3000, "mm", 1e-3)
        .number("goalie_search_s", t.goalie_search_s, 0, 60, "s")
        .number("sprint_to_place_mm", t.sprint_to_place_m, 0, 10000, "mm", 1e-3)
        .path("goalie_block_flc", block_path, base_dir)
        .path("robot_config", robot_path, base_dir);
  };
  Schema root;
  root.integer("seed", m.seed, 0, INT64_MAX)
      .table("match",
             Schema()
                 .path("scenario", scenario_path, base_dir)
                 .number("seconds", m.seconds, 1, 3600, "s")
                 .integer("halves", m.halves, 1, 2)
                 .number("set_s", m.set_s, 0, 60, "s")
                 .number("fallen_s", m.fallen_s, 0, 60, "s")
                 .number("in_goal_s", m.in_goal_s, 0, 60, "s")
                 .number("stuck_s", m.stuck_s, 0, 60, "s")
                 .choice("first_kickoff", m.first_kickoff, {{"red", kRed}, {"blue", kBlue}}))
      .table("radio", Schema()
                          .number("loss", m.radio.loss, 0, 1)
                          .number("delay_ms", delay_ms, 0, 5000, "ms")
                          .number("jitter_ms", jitter_ms, 0, 5000, "ms")
                          .number("send_hz", send_hz, 0.1, 50, "Hz"))
      .table("red", team(m.teams[kRed], block_paths[kRed], robot_paths[kRed]))
      .table("blue", team(m.teams[kBlue], block_paths[kBlue], robot_paths[kBlue]));
  out.errors = config::read_toml(text, source, root);
  if (scenario_path.empty())
    out.errors.push_back(source +
                         ": match.scenario: expected the scenario file the match is "
                         "played in (world, camera, controller)");
  for (int t : {kRed, kBlue}) {
    const std::string& path = block_paths[static_cast<size_t>(t)];
    if (path.empty()) continue;
    const std::string where = source + ": " + team_name(t) + ".goalie_block_flc: ";
    const fuzzy::FllResult fll = fuzzy::read_fll_file(path);
    for (const std::string& e : fll.errors)  // each names the file and the line
      out.errors.push_back(where + e);
    if (!fll.spec) continue;
    std::vector<std::string> errors;
    auto& block = m.teams[static_cast<size_t>(t)].goalie_block;
    block = behaviors::ApproachBall::build(*fll.spec, &errors);
    for (const std::string& e : errors)
      out.errors.push_back(where + path + ": " + e);
  }
  for (int t : {kRed, kBlue}) {
    const std::string& path = robot_paths[static_cast<size_t>(t)];
    if (path.empty()) continue;
    const std::string where = source + ": " + team_name(t) + ".robot_config: ";
    std::vector<std::string> errors;
    const std::optional<std::string> text = config::read_text_file(path, errors);
    if (text) {  // checked here, read over the base robot file at each robot's setup
      const config::RobotConfigLoad l = config::parse_robot_config(*text, path);
      errors.insert(errors.end(), l.errors.begin(), l.errors.end());
      TeamSpec& ts = m.teams[static_cast<size_t>(t)];
      ts.robot_config_text = *text;
      ts.robot_config_source = path;
    }
    for (const std::string& e : errors)  // each names the file and the line
      out.errors.push_back(where + e);
  }
  if (!out.errors.empty()) return out;
  scenario::ScenarioLoad sc = scenario::load_scenario(scenario_path, default_model);
  if (!sc.scenario) {
    for (const std::string& e : sc.errors)
      out.errors.push_back(source + ": match.scenario: " + e);
    return out;
  }
  m.scenario = *sc.scenario;
  m.scenario.world.seed = m.seed;
  m.radio.delay_s = delay_ms * 1e-3;
  m.radio.jitter_s = jitter_ms * 1e-3;
  m.radio.send_every_s = 1 / send_hz;
  out.match = std::move(m);
  return out;
}

MatchLoad load_match(const std::string& path, const std::string& default_model) {
  MatchLoad out;
  if (const auto text = config::read_text_file(path, out.errors))
    return parse_match(*text, path, std::filesystem::path(path).parent_path().string(),
                       default_model);
  return out;
}

// --- frames and places ---------------------------------------------------------------------

sim::RobotPose2D kickoff_place(const sim::FieldSpec& f, int number, bool kicking) {
  // legged2005's places, scaled to the field's size.
  const double sx = f.length_m / 5.4, sy = f.width_m / 3.6;
  switch (number) {
    case 1:
      return {-f.length_m / 2 + 0.25, 0, 0};
    case 2:
      return kicking ? sim::RobotPose2D{-0.35, 0, 0} : sim::RobotPose2D{-0.9 * sx, 0, 0};
    case 3:
      return {-1.5 * sx, 0.6 * sy, 0};
    default:
      return {-1.0 * sx, -0.9 * sy, 0};
  }
}

sim::FieldSpec turned_field(const sim::FieldSpec& f) {
  sim::FieldSpec t = f;
  std::swap(t.opponent_goal, t.own_goal);
  for (sim::Beacon& b : t.beacons) {
    b.x_m = -b.x_m;
    b.y_m = -b.y_m;
  }
  return t;
}

sim::RobotPose2D to_team(int team, const sim::RobotPose2D& p) {
  if (team == kRed) return p;
  return {-p.x_m, -p.y_m, std::remainder(p.heading_rad + M_PI, 2 * M_PI)};
}

sim::Vec3 to_team(int team, const sim::Vec3& p) {
  return team == kRed ? p : sim::Vec3(-p.x(), -p.y(), p.z());
}

sim::Pose to_team(int team, const sim::Pose& p) {
  if (team == kRed) return p;
  sim::Pose half = sim::Pose::Identity();
  half.linear() = Eigen::AngleAxisd(M_PI, sim::Vec3::UnitZ()).toRotationMatrix();
  return half * p;
}

// --- the wireless --------------------------------------------------------------------------

void TeamRadio::send(const team_t& m, const std::vector<int>& to, int64_t utime) {
  ++sent_;
  std::vector<unsigned char> bytes;
  if (msg::encode(m, bytes) <= 0) return;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int r : to) {
    ++copies_;
    // Two numbers per copy, lost or not, so that one loss does not shift the others' delays.
    const double lose = u01(rng_), jitter = u01(rng_);
    if (lose < spec_.loss) {
      ++lost_;
      continue;
    }
    const int64_t due =
        utime + static_cast<int64_t>(std::llround((spec_.delay_s + jitter * spec_.jitter_s) * 1e6));
    flight_.push_back({due, order_++, r, bytes});
  }
}

void TeamRadio::deliver(int64_t utime, const std::function<void(int, const team_t&)>& take) {
  std::vector<InFlight> due;
  auto it = std::stable_partition(flight_.begin(), flight_.end(),
                                  [&](const InFlight& f) { return f.due > utime; });
  due.assign(std::make_move_iterator(it), std::make_move_iterator(flight_.end()));
  flight_.erase(it, flight_.end());
  std::sort(due.begin(), due.end(), [](const InFlight& a, const InFlight& b) {
    return a.due != b.due ? a.due < b.due : a.order < b.order;
  });
  for (const InFlight& f : due) {
    team_t m{};
    if (msg::decode(f.bytes.data(), static_cast<int>(f.bytes.size()), m)) take(f.to, m);
  }
}

// --- the players ---------------------------------------------------------------------------

PlayerSetup player_setup(const MatchSpec& spec, const runtime::RobotConfig& base, int team,
                         int number) {
  const sim::FieldSpec& f = spec.scenario.world.field;
  const TeamSpec& t = spec.teams[static_cast<size_t>(team)];
  PlayerSetup s;
  s.team = team;
  s.number = number;
  s.field = team == kRed ? f : turned_field(f);
  s.config = base;
  if (!t.robot_config_text.empty()) {  // checked when the match file was read
    const config::RobotConfigLoad l =
        config::parse_robot_config(t.robot_config_text, t.robot_config_source, base);
    // The world's facts win over the team's file too (as over --config's); the task and the
    // actuation delay stay the caller's (quadfuzz-robot's --delay).
    if (l.config) s.config = scenario::with_world_facts(spec.scenario, *l.config);
  }
  s.config.behavior.task = behaviors::Task::kAttack;
  s.config.behavior.localiser.field = scenario::field_map(s.field);
  behaviors::TeamParams& tp = s.team_params;
  tp.team = static_cast<int8_t>(team);
  tp.number = static_cast<int8_t>(number);
  tp.team_size = kPlaces;
  tp.coordinated = t.coordinated;
  tp.supporter_x_m = t.supporter_x_m;
  tp.avoid_ball_m = t.avoid_ball_m;
  tp.defender_clear_m = t.defender_clear_m;
  tp.defender_mark_m = t.defender_mark_m;
  tp.supporter_clear_m = t.supporter_clear_m;
  tp.defender_max_x_m = t.defender_max_x_m;
  tp.pass = t.pass;
  tp.goalie_search_m = t.goalie_search_m;
  tp.goalie_search_s = t.goalie_search_s;
  tp.sprint_to_place_m = t.sprint_to_place_m;
  tp.send_every_s = spec.radio.send_every_s;
  tp.field_length_m = f.length_m;
  tp.field_width_m = f.width_m;
  s.goalie_block = t.goalie_block ? &*t.goalie_block : nullptr;
  return s;
}

std::vector<std::string> team_config_errors(const MatchSpec& spec,
                                            const runtime::RobotConfig& base) {
  std::vector<std::string> out;
  for (int team : {kRed, kBlue}) {
    const TeamSpec& t = spec.teams[static_cast<size_t>(team)];
    if (t.robot_config_text.empty()) continue;
    // Read over this base, the file is checked whole (RobotConfig::validate too), as
    // player_setup reads it; each error names the file.
    const config::RobotConfigLoad l =
        config::parse_robot_config(t.robot_config_text, t.robot_config_source, base);
    out.insert(out.end(), l.errors.begin(), l.errors.end());
  }
  return out;
}

bool RefereeListener::hear(const game_state_t& m, sim::RobotPose2D& place) noexcept {
  ++messages_;
  if (messages_ > 1 && m.seq < seq_) kickoffs_ = -1;  // a new game controller: a new game
  seq_ = m.seq;
  const bool held = team_ >= 0 && team_ < 2 && number_ >= 1 && number_ <= kPlaces &&
                    m.held[team_][number_ - 1] != 0;
  stand_ = m.state != game_state_t::PLAYING || held;
  if (m.kickoffs == kickoffs_) return false;
  kickoffs_ = m.kickoffs;
  place = kickoff_place(field_, number_, m.kickoff_team == team_);
  return true;
}

// --- the match -----------------------------------------------------------------------------

namespace {

// The simulator's side of a robot: its camera, its figures, what its last decision said.
struct Player {
  int team = 0, number = 0;
  sim::FieldSpec field;  // as the robot's team sees it
  std::unique_ptr<sim::Camera> camera;
  RobotFigures fig;
  // idle: where it was when it last moved (or waited on purpose), and when
  double anchor_x = 0, anchor_y = 0, anchor_heading = 0;
  int64_t anchor_utime = 0;
  double last_x = 0, last_y = 0;
  std::string truth_channel, team_channel;
  runtime::PoseJudge pose_judge;  // its estimates against the truth, team frame
  // From its last decision (behavior_t): the team layer's role and intention, the FSM's
  // state, the command it decided, the tilt guard's trips, its team layer's counters.
  behavior_t last = [] {
    behavior_t b{};
    b.command = static_cast<int8_t>(gait::StepCommand::kStop);
    return b;
  }();
  behaviors::Role role = behaviors::Role::kAttacker;
  behaviors::Intention intention = behaviors::Intention::kSearch;
};

// The other robots as `self`'s camera sees them: cylinders in its team's frame, from every
// robot's body position (red's frame, this frame's).
std::vector<sim::RobotObstacle> obstacles_for(const std::vector<sim::Vec3>& bodies,
                                              const std::vector<Player>& ps, size_t self) {
  std::vector<sim::RobotObstacle> out;
  for (size_t j = 0; j < ps.size(); ++j) {
    if (j == self) continue;
    const sim::Vec3 p = to_team(ps[self].team, bodies[j]);
    out.push_back({p.x(), p.y(), static_cast<int8_t>(ps[j].team)});
  }
  return out;
}

// The robots' controllers in this process (lockstep): each a RobotController with its team
// layer, stepped by the simulator's clock.
class InProcessRobots final : public detail::MatchRobots {
 public:
  InProcessRobots(const MatchSpec& spec, const runtime::RobotConfig& config,
                  const behaviors::ApproachBall& approach) {
    for (int team : {kRed, kBlue})
      for (int number : spec.teams[static_cast<size_t>(team)].numbers) {
        const PlayerSetup s = player_setup(spec, config, team, number);
        Robot r;
        r.ctl = std::make_unique<runtime::RobotController>(s.config, approach);
        r.team = std::make_unique<behaviors::TeamPlayer>(s.team_params, s.goalie_block);
        r.ctl->set_team(r.team.get());
        rs_.push_back(std::move(r));
      }
  }
  gait::JointArray stance() const { return rs_.front().ctl->motion().walk().stance_pose(); }

  void begin_tick(int64_t) override {}
  void game_state(const game_state_t&) override {}  // the referee tells them directly
  void kickoff(int i, const sim::RobotPose2D& place, int64_t utime) override {
    at(i).ctl->restart(place.x_m, place.y_m, place.heading_rad, utime);
  }
  void vision(int i, const behaviors::VisionFrame& f) override { at(i).pending = f; }
  bool tick(int i, const sim::JointState& js, bool stand, int64_t utime,
            gait::JointArray& targets) override {
    Robot& r = at(i);
    runtime::RobotInput in;
    in.utime = utime;
    in.vision = r.pending;
    r.pending.reset();
    in.accel_m_s2 = js.accel_m_s2;
    in.stand = stand;
    const runtime::RobotOutput out = r.ctl->step(in);
    targets = out.motion.walk.joints;
    r.decided = out.decided;
    r.due = r.team->params().coordinated && r.team->message_due(utime);
    return true;
  }
  std::optional<behavior_t> decision(int i) override {
    Robot& r = at(i);
    if (!r.decided) return std::nullopt;
    r.decided = false;
    return runtime::behavior_message(*r.ctl, 0);
  }
  void sent(int64_t utime, const std::function<void(int, const team_t&)>& take) override {
    for (size_t i = 0; i < rs_.size(); ++i)
      if (rs_[i].due) {
        rs_[i].due = false;
        take(static_cast<int>(i),
             runtime::to_message(rs_[i].team->message(rs_[i].ctl->attacker(), utime)));
      }
  }
  void hear(int i, const team_t& m, int64_t utime) override {
    at(i).team->hear(runtime::from_message(m), utime);  // counted
  }

 private:
  struct Robot {
    std::unique_ptr<runtime::RobotController> ctl;
    std::unique_ptr<behaviors::TeamPlayer> team;
    std::optional<behaviors::VisionFrame> pending;
    bool decided = false, due = false;
  };
  Robot& at(int i) { return rs_[static_cast<size_t>(i)]; }
  std::vector<Robot> rs_;
};

// One match: the world, the game controller, the wireless and the figures, a controller
// tick at a time, whoever the robots are.
class Play {
 public:
  Play(const MatchSpec& spec, const sim::RobotDescription& robot, const gait::JointArray& stance,
       double tick_s, detail::MatchRobots& robots, const MatchOptions& opt)
      : sc_(spec.scenario),
        opt_(opt),
        robots_(robots),
        world_(robot, sc_.world, spec.robots()),
        radio_(spec.radio, sc_.world.seed ^ 0x5eed7ea3ull),
        log_(opt.log_path, nullptr),
        tick_s_(tick_s),
        per_tick_(sim::physics_steps_per_tick(sc_.world.physics.step_s, tick_s)),
        paths_every_us_(static_cast<int64_t>(std::llround(opt.paths_every_s * 1e6))),
        end_us_(static_cast<int64_t>(std::llround(
            (spec.seconds + (spec.halves + 8) * spec.set_s + 600) * 1e6))) {  // never reached
    std::vector<int> team_of, number_of;
    for (int team : {kRed, kBlue})
      for (int number : spec.teams[static_cast<size_t>(team)].numbers) {
        Player p;
        p.team = team;
        p.number = number;
        p.field = team == kRed ? sc_.world.field : turned_field(sc_.world.field);
        // Every robot's camera its own stream: the run's seed mixed with its index.
        p.camera = std::make_unique<sim::Camera>(
            sc_.camera,
            sim::Camera::seed_for(sc_.world.seed + 0x100 * static_cast<uint64_t>(ps_.size())));
        p.fig.team = team;
        p.fig.number = number;
        p.fig.coordinated = spec.teams[static_cast<size_t>(team)].coordinated;
        p.truth_channel = channels::robot_channel(channels::kTruth, team, number);
        p.team_channel = channels::robot_channel(channels::kTeam, team, number);
        mates_[static_cast<size_t>(team)].push_back(static_cast<int>(ps_.size()));
        team_of.push_back(team);
        number_of.push_back(number);
        ps_.push_back(std::move(p));
      }
    game_ = std::make_unique<GameController>(spec, team_of, number_of, stance);
    std::vector<sim::RobotPose2D> starts;  // the first kick-off's places
    for (size_t i = 0; i < ps_.size(); ++i)
      starts.push_back(to_team(ps_[i].team, game_->place_of(static_cast<int>(i))));
    world_.reset(starts, stance, sim::Vec3(0, 0, 0));
    game_->start(world_);
    if (!opt.paths_path.empty()) {
      paths_.open(opt.paths_path);
      if (!paths_) throw std::runtime_error(opt.paths_path + ": cannot open for writing");
      paths_ << "time_s,who,team,number,x_mm,y_mm,heading_deg,role,state,command,tilt_trips\n";
    }
  }

  /// One controller tick; false when the match is over.
  bool tick();
  MatchResult finish(std::chrono::steady_clock::time_point started);

 private:
  void decisions(int64_t t);
  void physics_step();
  void tick_figures();

  const scenario::Scenario& sc_;
  const MatchOptions& opt_;
  detail::MatchRobots& robots_;
  sim::World world_;
  std::vector<Player> ps_;
  std::array<std::vector<int>, 2> mates_;  // each team's robots' indices
  std::unique_ptr<GameController> game_;
  TeamRadio radio_;
  runtime::LogPublisher log_;
  std::ofstream paths_;
  double tick_s_;
  int per_tick_;
  int64_t paths_every_us_, end_us_;
  static constexpr int64_t kTruthEveryUs = 40000;  // 25 Hz per robot in the log
  int64_t frames_ = 0, next_paths_us_ = 0, next_truth_us_ = 0, next_state_us_ = 0, ticks_ = 0;
  std::array<double, 2> chase_run_s_{};
  // A pass on its way (its passer's index, -1: none): once the passer has touched the ball
  // (the kick), the next robot to touch it within kPassWindowUs of the pass's start receives
  // it (a team-mate) or takes it (an opponent).
  static constexpr int64_t kPassWindowUs = 8'000'000;
  int pass_from_ = -1;
  bool pass_kicked_ = false;
  int64_t pass_utime_ = 0;
  MatchResult res_;
};

bool Play::tick() {
  if (game_->finished() || world_.utime() >= end_us_) return false;
  const int64_t now = world_.utime();
  robots_.begin_tick(now);
  if (game_->take_kickoff())
    for (size_t i = 0; i < ps_.size(); ++i)
      robots_.kickoff(static_cast<int>(i), game_->place_of(static_cast<int>(i)), now);
  if (game_->changed() || now >= next_state_us_) {
    const game_state_t m = game_->message(now);
    log_.publish(channels::kGameState, m);
    robots_.game_state(m);
    next_state_us_ = now + 500000;
  }
  // The wireless: what is due reaches its receivers before their decisions.
  radio_.deliver(now, [&](int to, const team_t& m) { robots_.hear(to, m, now); });
  for (int step = 0; step < per_tick_; ++step) {
    const int64_t t = world_.utime();
    if (t >= ps_.front().camera->frame_utime(frames_)) {
      std::vector<sim::Vec3> bodies;
      for (size_t i = 0; i < ps_.size(); ++i)
        bodies.push_back(world_.truth(static_cast<int>(i)).body.translation());
      for (size_t i = 0; i < ps_.size(); ++i) {
        Player& p = ps_[i];
        const int r = static_cast<int>(i);
        const sim::VisionReading v = p.camera->observe(
            to_team(p.team, world_.frame_pose(r, "camera")), to_team(p.team, world_.truth(r).ball),
            sc_.world.ball.radius_m, p.field, t, obstacles_for(bodies, ps_, i));
        robots_.vision(r,
                       runtime::vision_frame(v, runtime::head_angles(world_.joints(r)), frames_));
      }
      ++frames_;
    }
    if (step == 0) {
      for (size_t i = 0; i < ps_.size(); ++i) {
        const int r = static_cast<int>(i);
        gait::JointArray targets;
        if (robots_.tick(r, world_.joints(r), !game_->playing() || game_->fallen(r), t, targets))
          world_.set_targets(r, targets);
      }
      decisions(t);
    }
    physics_step();
  }
  ++ticks_;
  tick_figures();
  return true;
}

// The robots' decisions (their figures) and their team messages onto the wireless.
void Play::decisions(int64_t t) {
  for (size_t i = 0; i < ps_.size(); ++i)
    while (const std::optional<behavior_t> b = robots_.decision(static_cast<int>(i))) {
      Player& p = ps_[i];
      ++p.fig.decisions;
      if (b->passes > p.last.passes) {  // a pass kick begun: who touches the ball next?
        pass_from_ = static_cast<int>(i);
        pass_kicked_ = world_.ball_last_touched_by() == pass_from_;
        pass_utime_ = t;
      }
      p.last = *b;
      if (b->role >= 0) p.role = static_cast<behaviors::Role>(b->role);
      if (b->intention >= 0) p.intention = static_cast<behaviors::Intention>(b->intention);
      if (!b->pose_valid) continue;
      const sim::Truth t = world_.truth(static_cast<int>(i));
      const sim::RobotPose2D truth = to_team(
          p.team,
          sim::RobotPose2D{t.body.translation().x(), t.body.translation().y(), t.heading_rad});
      p.pose_judge.judge(b->x_m, b->y_m, b->heading_rad, truth, -1, t.utime);
    }
  robots_.sent(t, [&](int from, const team_t& m) {
    log_.publish(ps_[static_cast<size_t>(from)].team_channel.c_str(), m);
    std::vector<int> to;
    for (int j : mates_[static_cast<size_t>(ps_[static_cast<size_t>(from)].team)])
      if (j != from) to.push_back(j);
    radio_.send(m, to, t);
  });
}

void Play::physics_step() {
  world_.step();
  if (world_.diverged())
    throw std::runtime_error("the simulation diverged at " +
                             std::to_string(static_cast<double>(world_.utime()) * 1e-6) + " s");
  if (pass_from_ >= 0) {
    const int by = world_.ball_last_touched_by();
    if (world_.utime() - pass_utime_ > kPassWindowUs || !game_->playing()) {
      pass_from_ = -1;
    } else if (by == pass_from_) {
      pass_kicked_ = true;
    } else if (pass_kicked_ && by >= 0) {
      RobotFigures& f = ps_[static_cast<size_t>(pass_from_)].fig;
      ++(ps_[static_cast<size_t>(by)].team == ps_[static_cast<size_t>(pass_from_)].team
             ? f.passes_received
             : f.passes_taken);
      pass_from_ = -1;
    }
  }
  const size_t goals_before = game_->goal_touchers().size();
  game_->after_step(world_);
  if (game_->goal_touchers().size() > goals_before) {  // the role it held when it touched
    const int by = game_->goal_touchers().back();
    res_.goal_toucher_roles.push_back(by < 0 ? behaviors::Role::kAttacker
                                             : ps_[static_cast<size_t>(by)].role);
  }
  // Team-mates touching.
  for (int team : {kRed, kBlue}) {
    const std::vector<int>& m = mates_[static_cast<size_t>(team)];
    bool touch = false;
    for (size_t a = 0; a < m.size() && !touch; ++a)
      for (size_t b = a + 1; b < m.size() && !touch; ++b)
        touch = world_.touching(m[a], m[b]);
    if (touch) res_.mates_touching_s[static_cast<size_t>(team)] += sc_.world.physics.step_s;
  }
}

// Per tick: roles, chasing together, idleness, distance; the log's truth and the paths.
void Play::tick_figures() {
  const int64_t after = world_.utime();
  std::array<int, 2> attackers{};
  for (size_t i = 0; i < ps_.size(); ++i) {
    Player& p = ps_[i];
    const sim::Truth tr = world_.truth(static_cast<int>(i));
    const double x = tr.body.translation().x(), y = tr.body.translation().y();
    if (ticks_ > 1) p.fig.distance_m += std::hypot(x - p.last_x, y - p.last_y);
    p.last_x = x;
    p.last_y = y;
    if (!game_->playing()) {
      p.anchor_utime = after;
      continue;
    }
    p.fig.role_s[static_cast<size_t>(p.role)] += tick_s_;
    if (p.role == behaviors::Role::kAttacker && !game_->fallen(static_cast<int>(i)))
      ++attackers[static_cast<size_t>(p.team)];
    const bool moved =
        std::hypot(x - p.anchor_x, y - p.anchor_y) > 0.1 ||
        std::fabs(std::remainder(tr.heading_rad - p.anchor_heading, 2 * M_PI)) > 15 * M_PI / 180;
    // Not idle: moving, waiting at its place on purpose, or down (the referee stands it up).
    if (moved || p.intention == behaviors::Intention::kWait || game_->fallen(static_cast<int>(i))) {
      p.anchor_x = x;
      p.anchor_y = y;
      p.anchor_heading = tr.heading_rad;
      p.anchor_utime = after;
    }
    p.fig.idle_max_s =
        std::max(p.fig.idle_max_s, static_cast<double>(after - p.anchor_utime) * 1e-6);
  }
  for (int team : {kRed, kBlue}) {
    double& run = chase_run_s_[static_cast<size_t>(team)];
    run = game_->playing() && attackers[static_cast<size_t>(team)] >= 2 ? run + tick_s_ : 0.0;
    res_.chase_together_max_s[static_cast<size_t>(team)] =
        std::max(res_.chase_together_max_s[static_cast<size_t>(team)], run);
  }
  if (!opt_.log_path.empty() && after >= next_truth_us_) {
    for (size_t i = 0; i < ps_.size(); ++i)
      log_.publish(ps_[i].truth_channel.c_str(),
                   runtime::truth_message(world_.truth(static_cast<int>(i))));
    next_truth_us_ = after + kTruthEveryUs;
  }
  if (paths_.is_open() && after >= next_paths_us_) {
    const double ts = static_cast<double>(after) * 1e-6;
    const sim::Vec3 b = world_.truth().ball;
    paths_ << ts << ",ball,,," << b.x() * 1e3 << ',' << b.y() * 1e3 << ",,,,,\n";
    for (size_t i = 0; i < ps_.size(); ++i) {
      const Player& p = ps_[i];
      const sim::Truth tr = world_.truth(static_cast<int>(i));
      paths_ << ts << ",robot," << team_name(p.team) << ',' << p.number << ','
             << tr.body.translation().x() * 1e3 << ',' << tr.body.translation().y() * 1e3 << ','
             << tr.heading_rad * 180 / M_PI << ',' << behaviors::to_string(p.role) << ','
             << behaviors::to_string(static_cast<behaviors::State>(p.last.state)) << ','
             << gait::to_string(static_cast<gait::StepCommand>(p.last.command)) << ','
             << p.last.tilt_trips << '\n';
    }
    next_paths_us_ = after + paths_every_us_;
  }
}

MatchResult Play::finish(std::chrono::steady_clock::time_point started) {
  log_.publish(channels::kGameState, game_->message(world_.utime()));
  MatchResult res = res_;
  res.goals = game_->goals();
  res.outs = game_->outs();
  res.falls = game_->falls();
  res.goal_times_s = game_->goal_times_s();
  res.goal_teams = game_->goal_teams();
  res.goal_halves = game_->goal_halves();
  res.goal_touchers = game_->goal_touchers();
  res.sim_time_s = static_cast<double>(world_.utime()) * 1e-6;
  res.messages_sent = radio_.sent();
  res.message_copies = radio_.copies();
  res.messages_lost = radio_.lost();
  for (size_t i = 0; i < ps_.size(); ++i) {
    const Player& p = ps_[i];
    RobotFigures f = p.fig;
    f.role_switches = p.last.role_switches;
    f.unsticks = p.last.unsticks;
    f.messages_heard = p.last.team_heard;
    f.messages_rejected = p.last.team_rejected;
    f.blocks = p.last.blocks;
    f.passes = p.last.passes;
    f.falls = game_->falls_of(static_cast<int>(i));
    f.goal_removals = game_->goal_removals_of(static_cast<int>(i));
    f.partings = game_->partings_of(static_cast<int>(i));
    f.loc_median_m = p.pose_judge.result().median_m;
    res.robots.push_back(f);
  }
  res.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return res;
}

}  // namespace

MatchResult run_match(const MatchSpec& spec, const sim::RobotDescription& robot,
                      const runtime::RobotConfig& config, const behaviors::ApproachBall& approach,
                      const MatchOptions& opt) {
  const auto started = std::chrono::steady_clock::now();
  InProcessRobots robots(spec, config, approach);
  Play play(spec, robot, robots.stance(), config.motion.gait.tick_s, robots, opt);
  while (play.tick()) {
  }
  return play.finish(started);
}

MatchResult run_match_node(const MatchSpec& spec, const sim::RobotDescription& robot,
                           const gait::GaitParams& gait, lcm_t* bus, const MatchOptions& opt,
                           const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::pair<int, int>> who;
  for (int team : {kRed, kBlue})
    for (int number : spec.teams[static_cast<size_t>(team)].numbers)
      who.emplace_back(team, number);
  detail::BusRobots robots(bus, who);
  Play play(spec, robot, gait::WalkEngine(gait::RobotModel{}, gait).stance_pose(), gait.tick_s,
            robots, opt);
  runtime::FixedRateLoop loop(static_cast<int64_t>(std::llround(gait.tick_s * 1e9)));
  std::atomic<bool> over{false};
  std::exception_ptr failed;  // the loop runs its tick noexcept: an error ends it, then throws
  loop.run(
      [&](uint64_t) {
        try {
          if (!play.tick() || (stop && stop->load(std::memory_order_relaxed))) over = true;
        } catch (...) {
          failed = std::current_exception();
          over = true;
        }
      },
      over);
  if (failed) std::rethrow_exception(failed);
  MatchResult res = play.finish(started);
  res.distributed = true;
  res.overruns = static_cast<int64_t>(loop.stats().overruns);
  robots.figures(res.robots);
  return res;
}

}  // namespace quadfuzz::match
