#include "quadfuzz/match/match.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "quadfuzz/config/toml_reader.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/lcmtypes/channels.hpp"
#include "quadfuzz/lcmtypes/validate.hpp"
#include "quadfuzz/match/game_controller.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/sim/camera.hpp"

namespace quadfuzz::match {

const char* team_name(int team) noexcept {
  return team == kRed ? "red" : "blue";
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
  std::array<std::string, 2> block_paths;
  auto team = [&](TeamSpec& t, std::string& block_path) {
    return Schema()
        .custom("robots", numbers_reader(t.numbers, "legged2005"))
        .boolean("coordinated", t.coordinated)
        .number("supporter_x_mm", t.supporter_x_m, -3000, 3000, "mm", 1e-3)
        .number("avoid_ball_mm", t.avoid_ball_m, 0, 1000, "mm", 1e-3)
        .number("defender_clear_mm", t.defender_clear_m, 0, 3000, "mm", 1e-3)
        .path("goalie_block_flc", block_path, base_dir);
  };
  Schema root;
  root.integer("seed", m.seed, 0, INT64_MAX)
      .table("match", Schema()
                          .path("scenario", scenario_path, base_dir)
                          .number("seconds", m.seconds, 1, 3600, "s")
                          .integer("halves", m.halves, 1, 2)
                          .number("set_s", m.set_s, 0, 60, "s")
                          .number("fallen_s", m.fallen_s, 0, 60, "s")
                          .number("in_goal_s", m.in_goal_s, 0, 60, "s"))
      .table("radio", Schema()
                          .number("loss", m.radio.loss, 0, 1)
                          .number("delay_ms", delay_ms, 0, 5000, "ms")
                          .number("jitter_ms", jitter_ms, 0, 5000, "ms")
                          .number("send_hz", send_hz, 0.1, 50, "Hz"))
      .table("red", team(m.teams[kRed], block_paths[kRed]))
      .table("blue", team(m.teams[kBlue], block_paths[kBlue]));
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

// --- the match -----------------------------------------------------------------------------

namespace {

struct Player {
  int team = 0, number = 0;
  sim::FieldSpec field;  // as the robot's team sees it
  std::unique_ptr<runtime::RobotController> ctl;
  std::unique_ptr<behaviors::TeamPlayer> team_layer;
  std::unique_ptr<sim::Camera> camera;
  std::optional<behaviors::VisionFrame> pending;
  RobotFigures fig;
  // idle: where it was when it last moved (or waited on purpose), and when
  double anchor_x = 0, anchor_y = 0, anchor_heading = 0;
  int64_t anchor_utime = 0;
  double last_x = 0, last_y = 0;
  std::string truth_channel;
  std::vector<double> loc_err_m;
  gait::StepCommand decided = gait::StepCommand::kStop;  // the last decision, the team's
};

std::string robot_channel(const char* base, int team, int number) {
  return std::string(base) + "_" + (team == kRed ? "R" : "B") + std::to_string(number);
}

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

runtime::RobotConfig config_for(const runtime::RobotConfig& base, const sim::FieldSpec& field) {
  runtime::RobotConfig c = base;
  c.behavior.task = behaviors::Task::kAttack;
  c.behavior.localiser.field = scenario::field_map(field);
  return c;
}

}  // namespace

MatchResult run_match(const MatchSpec& spec, const sim::RobotDescription& robot,
                      const runtime::RobotConfig& config, const behaviors::ApproachBall& approach,
                      const MatchOptions& opt) {
  const auto started = std::chrono::steady_clock::now();
  const scenario::Scenario& sc = spec.scenario;
  const int n = spec.robots();
  sim::World world(robot, sc.world, n);
  std::vector<Player> ps;
  std::vector<int> team_of, number_of;
  for (int team : {kRed, kBlue})
    for (int number : spec.teams[static_cast<size_t>(team)].numbers) {
      Player p;
      p.team = team;
      p.number = number;
      p.field = team == kRed ? sc.world.field : turned_field(sc.world.field);
      p.ctl = std::make_unique<runtime::RobotController>(config_for(config, p.field), approach);
      behaviors::TeamParams tp;
      tp.team = static_cast<int8_t>(team);
      tp.number = static_cast<int8_t>(number);
      tp.team_size = kPlaces;
      tp.coordinated = spec.teams[static_cast<size_t>(team)].coordinated;
      tp.supporter_x_m = spec.teams[static_cast<size_t>(team)].supporter_x_m;
      tp.avoid_ball_m = spec.teams[static_cast<size_t>(team)].avoid_ball_m;
      tp.defender_clear_m = spec.teams[static_cast<size_t>(team)].defender_clear_m;
      tp.send_every_s = spec.radio.send_every_s;
      tp.field_length_m = sc.world.field.length_m;
      tp.field_width_m = sc.world.field.width_m;
      const auto& block = spec.teams[static_cast<size_t>(team)].goalie_block;
      p.team_layer = std::make_unique<behaviors::TeamPlayer>(tp, block ? &*block : nullptr);
      p.ctl->set_team(p.team_layer.get());
      // Every robot's camera its own stream: the run's seed mixed with its index.
      p.camera = std::make_unique<sim::Camera>(
          sc.camera,
          sim::Camera::seed_for(sc.world.seed + 0x100 * static_cast<uint64_t>(ps.size())));
      p.fig.team = team;
      p.fig.number = number;
      p.fig.coordinated = tp.coordinated;
      p.truth_channel = robot_channel(channels::kTruth, team, number);
      team_of.push_back(team);
      number_of.push_back(number);
      ps.push_back(std::move(p));
    }
  const sim::JointArray stance = ps.front().ctl->motion().walk().stance_pose();
  GameController game(spec, team_of, number_of, stance);
  std::vector<sim::RobotPose2D> starts;  // the first kick-off's places
  for (size_t i = 0; i < ps.size(); ++i)
    starts.push_back(to_team(ps[i].team, game.place_of(static_cast<int>(i))));
  world.reset(starts, stance, sim::Vec3(0, 0, 0));
  game.start(world);
  TeamRadio radio(spec.radio, sc.world.seed ^ 0x5eed7ea3ull);
  runtime::LogPublisher log(opt.log_path, nullptr);
  std::ofstream paths;
  if (!opt.paths_path.empty()) {
    paths.open(opt.paths_path);
    if (!paths) throw std::runtime_error(opt.paths_path + ": cannot open for writing");
    paths << "time_s,who,team,number,x_mm,y_mm,heading_deg,role,state,command,tilt_trips\n";
  }
  const double tick_s = config.motion.gait.tick_s;
  const int per_tick = sim::physics_steps_per_tick(sc.world.physics.step_s, tick_s);
  const int64_t paths_every_us = static_cast<int64_t>(std::llround(opt.paths_every_s * 1e6));
  const int64_t truth_every_us = 40000;  // 25 Hz per robot in the log
  int64_t frames = 0, next_paths_us = 0, next_truth_us = 0, next_state_us = 0;
  const int64_t end_us = static_cast<int64_t>(std::llround(
      (spec.seconds + (spec.halves + 8) * spec.set_s + 600) * 1e6));  // a bound, never reached
  std::array<double, 2> chase_run_s{};
  std::array<std::vector<int>, 2> mates;  // each team's robots' indices
  for (size_t i = 0; i < ps.size(); ++i)
    mates[static_cast<size_t>(ps[i].team)].push_back(static_cast<int>(i));
  MatchResult res;
  int64_t tick = 0;
  while (!game.finished() && world.utime() < end_us) {
    const int64_t now = world.utime();
    if (game.take_kickoff())
      for (size_t i = 0; i < ps.size(); ++i) {
        const sim::RobotPose2D place = game.place_of(static_cast<int>(i));
        ps[i].ctl->restart(place.x_m, place.y_m, place.heading_rad, now);
      }
    if (game.changed() || now >= next_state_us) {
      log.publish(channels::kGameState, game.message(now));
      next_state_us = now + 500000;
    }
    // The wireless: what is due reaches its receivers before their decisions.
    radio.deliver(now, [&](int to, const team_t& m) {
      ps[static_cast<size_t>(to)].team_layer->hear(runtime::from_message(m), now);  // counted
    });
    for (int step = 0; step < per_tick; ++step) {
      const int64_t t = world.utime();
      if (t >= ps.front().camera->frame_utime(frames)) {
        std::vector<sim::Vec3> bodies;
        for (size_t i = 0; i < ps.size(); ++i)
          bodies.push_back(world.truth(static_cast<int>(i)).body.translation());
        for (size_t i = 0; i < ps.size(); ++i) {
          Player& p = ps[i];
          const int r = static_cast<int>(i);
          const sim::VisionReading v = p.camera->observe(
              to_team(p.team, world.frame_pose(r, "camera")), to_team(p.team, world.truth(r).ball),
              sc.world.ball.radius_m, p.field, t, obstacles_for(bodies, ps, i));
          p.pending = runtime::vision_frame(v, runtime::head_angles(world.joints(r)), frames);
        }
        ++frames;
      }
      if (step == 0) {
        for (size_t i = 0; i < ps.size(); ++i) {
          Player& p = ps[i];
          const int r = static_cast<int>(i);
          const sim::JointState js = world.joints(r);
          runtime::RobotInput in;
          in.utime = t;
          in.vision = p.pending;
          p.pending.reset();
          in.accel_m_s2 = js.accel_m_s2;
          in.stand = !game.playing() || game.fallen(r);
          const runtime::RobotOutput out = p.ctl->step(in);
          world.set_targets(r, out.motion.walk.joints);
          if (out.decided) {
            ++p.fig.decisions;
            p.decided = out.decided_command;
            const localisation::PoseEstimate e = p.ctl->attacker().localiser().pose();
            const sim::Vec3 truth = to_team(p.team, sim::Vec3(world.truth(r).body.translation()));
            p.loc_err_m.push_back(std::hypot(e.x_m - truth.x(), e.y_m - truth.y()));
          }
          if (p.fig.coordinated && p.team_layer->message_due(t)) {
            const team_t m = runtime::to_message(p.team_layer->message(p.ctl->attacker(), t));
            log.publish(channels::kTeam, m);
            std::vector<int> to;
            for (int j : mates[static_cast<size_t>(p.team)])
              if (j != r) to.push_back(j);
            radio.send(m, to, t);
          }
        }
      }
      world.step();
      if (world.diverged())
        throw std::runtime_error("the simulation diverged at " +
                                 std::to_string(static_cast<double>(world.utime()) * 1e-6) + " s");
      const size_t goals_before = game.goal_touchers().size();
      game.after_step(world);
      if (game.goal_touchers().size() > goals_before) {  // the role it held when it touched
        const int by = game.goal_touchers().back();
        res.goal_toucher_roles.push_back(by < 0 ? behaviors::Role::kAttacker
                                                : ps[static_cast<size_t>(by)].team_layer->role());
      }
      // Team-mates touching.
      for (int team : {kRed, kBlue}) {
        const std::vector<int>& m = mates[static_cast<size_t>(team)];
        bool touch = false;
        for (size_t a = 0; a < m.size() && !touch; ++a)
          for (size_t b = a + 1; b < m.size() && !touch; ++b)
            touch = world.touching(m[a], m[b]);
        if (touch) res.mates_touching_s[static_cast<size_t>(team)] += sc.world.physics.step_s;
      }
    }
    ++tick;
    const int64_t after = world.utime();
    // Per tick: roles, chasing together, idleness, distance.
    std::array<int, 2> attackers{};
    for (size_t i = 0; i < ps.size(); ++i) {
      Player& p = ps[i];
      const sim::Truth tr = world.truth(static_cast<int>(i));
      const double x = tr.body.translation().x(), y = tr.body.translation().y();
      if (tick > 1) p.fig.distance_m += std::hypot(x - p.last_x, y - p.last_y);
      p.last_x = x;
      p.last_y = y;
      if (!game.playing()) {
        p.anchor_utime = after;
        continue;
      }
      const behaviors::Role role = p.team_layer->role();
      p.fig.role_s[static_cast<size_t>(role)] += tick_s;
      if (role == behaviors::Role::kAttacker && !game.fallen(static_cast<int>(i)))
        ++attackers[static_cast<size_t>(p.team)];
      const bool moved =
          std::hypot(x - p.anchor_x, y - p.anchor_y) > 0.1 ||
          std::fabs(std::remainder(tr.heading_rad - p.anchor_heading, 2 * M_PI)) > 15 * M_PI / 180;
      // Not idle: moving, waiting at its place on purpose, or down (the referee stands it up).
      if (moved || p.team_layer->intention() == behaviors::Intention::kWait ||
          game.fallen(static_cast<int>(i))) {
        p.anchor_x = x;
        p.anchor_y = y;
        p.anchor_heading = tr.heading_rad;
        p.anchor_utime = after;
      }
      p.fig.idle_max_s =
          std::max(p.fig.idle_max_s, static_cast<double>(after - p.anchor_utime) * 1e-6);
    }
    for (int team : {kRed, kBlue}) {
      double& run = chase_run_s[static_cast<size_t>(team)];
      run = game.playing() && attackers[static_cast<size_t>(team)] >= 2 ? run + tick_s : 0.0;
      res.chase_together_max_s[static_cast<size_t>(team)] =
          std::max(res.chase_together_max_s[static_cast<size_t>(team)], run);
    }
    if (!opt.log_path.empty() && after >= next_truth_us) {
      for (size_t i = 0; i < ps.size(); ++i)
        log.publish(ps[i].truth_channel.c_str(),
                    runtime::truth_message(world.truth(static_cast<int>(i))));
      next_truth_us = after + truth_every_us;
    }
    if (paths.is_open() && after >= next_paths_us) {
      const double ts = static_cast<double>(after) * 1e-6;
      const sim::Vec3 b = world.truth().ball;
      paths << ts << ",ball,,," << b.x() * 1e3 << ',' << b.y() * 1e3 << ",,,,,\n";
      for (size_t i = 0; i < ps.size(); ++i) {
        const sim::Truth tr = world.truth(static_cast<int>(i));
        paths << ts << ",robot," << team_name(ps[i].team) << ',' << ps[i].number << ','
              << tr.body.translation().x() * 1e3 << ',' << tr.body.translation().y() * 1e3 << ','
              << tr.heading_rad * 180 / M_PI << ','
              << behaviors::to_string(ps[i].team_layer->role()) << ','
              << behaviors::to_string(ps[i].ctl->attacker().state()) << ','
              << gait::to_string(ps[i].decided) << ',' << ps[i].ctl->tilt_trips() << '\n';
      }
      next_paths_us = after + paths_every_us;
    }
  }
  log.publish(channels::kGameState, game.message(world.utime()));
  res.goals = game.goals();
  res.outs = game.outs();
  res.falls = game.falls();
  res.goal_times_s = game.goal_times_s();
  res.goal_teams = game.goal_teams();
  res.goal_touchers = game.goal_touchers();
  res.sim_time_s = static_cast<double>(world.utime()) * 1e-6;
  res.messages_sent = radio.sent();
  res.message_copies = radio.copies();
  res.messages_lost = radio.lost();
  for (size_t i = 0; i < ps.size(); ++i) {
    RobotFigures f = ps[i].fig;
    f.role_switches = ps[i].team_layer->role_switches();
    f.unsticks = ps[i].team_layer->unsticks();
    f.messages_heard = ps[i].team_layer->model().heard();
    f.messages_rejected = ps[i].team_layer->model().rejected();
    f.falls = game.falls_of(static_cast<int>(i));
    f.goal_removals = game.goal_removals_of(static_cast<int>(i));
    f.blocks = ps[i].team_layer->blocks();
    std::vector<double> e = ps[i].loc_err_m;
    if (!e.empty()) {
      std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
      f.loc_median_m = e[e.size() / 2];
    }
    res.robots.push_back(f);
  }
  res.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return res;
}

}  // namespace quadfuzz::match
