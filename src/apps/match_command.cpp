#include "match_command.hpp"

#include <lcm/lcm.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/match/match.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {
namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}

struct MatchOptions {
  std::string scenario, flc, robot_config, gait, log, paths, lcm_url;
  double seconds = 0;
  uint64_t seed = 1;
  double loss = -1;
  std::string first_kickoff;  // empty: the match file's
  bool json = false, seconds_given = false, seed_given = false;
};

nlohmann::json robot_json(const match::RobotFigures& f, bool distributed) {
  nlohmann::json roles;
  for (int r = 0; r < behaviors::kNumRoles; ++r)
    roles[behaviors::to_string(static_cast<behaviors::Role>(r))] = f.role_s[static_cast<size_t>(r)];
  nlohmann::json j = {{"team", match::team_name(f.team)},
                      {"number", f.number},
                      {"coordinated", f.coordinated},
                      {"role_s", roles},
                      {"role_switches", f.role_switches},
                      {"unsticks", f.unsticks},
                      {"falls", f.falls},
                      {"goal_removals", f.goal_removals},
                      {"partings", f.partings},
                      {"blocks", f.blocks},
                      {"passes", f.passes},
                      {"passes_received", f.passes_received},
                      {"passes_taken", f.passes_taken},
                      {"distance_m", f.distance_m},
                      {"idle_max_s", f.idle_max_s},
                      {"messages_heard", f.messages_heard},
                      {"messages_rejected", f.messages_rejected},
                      {"decisions", f.decisions},
                      {"loc_median_error_mm", f.loc_median_m * 1e3}};
  if (distributed)
    j["bus"] = {{"targets_received", f.targets_received},
                {"targets_rejected", f.targets_rejected},
                {"behaviors_rejected", f.behaviors_rejected},
                {"team_rejected", f.team_rejected}};
  return j;
}

nlohmann::json match_json(const match::MatchSpec& m, const match::MatchResult& r,
                          const std::string& flc) {
  nlohmann::json robots = nlohmann::json::array();
  for (const match::RobotFigures& f : r.robots)
    robots.push_back(robot_json(f, r.distributed));
  // Who touched the ball last before each goal: an own goal when its team conceded it.
  nlohmann::json touches = nlohmann::json::array();
  for (size_t g = 0; g < r.goal_touchers.size(); ++g) {
    const int by = r.goal_touchers[g];
    if (by < 0) {
      touches.push_back(nullptr);
      continue;
    }
    const match::RobotFigures& f = r.robots[static_cast<size_t>(by)];
    touches.push_back({{"team", match::team_name(f.team)},
                       {"number", f.number},
                       {"role", behaviors::to_string(r.goal_toucher_roles[g])},
                       {"own_goal", f.team != r.goal_teams[g]}});
  }
  return {{"match", m.name},
          {"mode", r.distributed ? "distributed" : "lockstep"},
          {"seed", m.seed},
          {"flc", flc},
          {"robots", robots},
          {"goals", {r.goals[0], r.goals[1]}},
          {"teams", {"red", "blue"}},
          {"coordinated", {m.teams[0].coordinated, m.teams[1].coordinated}},
          {"goal_times_s", r.goal_times_s},
          {"goal_teams", r.goal_teams},
          {"goal_halves", r.goal_halves},
          {"first_kickoff", match::team_name(m.first_kickoff)},
          {"goal_last_touch", touches},
          {"outs", r.outs},
          {"sim_time_s", r.sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"real_time_factor", r.sim_time_s / r.wall_time_s},
          {"falls", r.falls},
          {"messages_sent", r.messages_sent},
          {"message_copies", r.message_copies},
          {"messages_lost", r.messages_lost},
          {"radio_loss", m.radio.loss},
          {"mates_touching_s", {r.mates_touching_s[0], r.mates_touching_s[1]}},
          {"chase_together_max_s", {r.chase_together_max_s[0], r.chase_together_max_s[1]}},
          {"overruns", r.overruns}};
}

void run(const MatchOptions& o) {
  const char* program = "quadfuzz match";
  match::MatchLoad load = match::load_match(o.scenario, default_model());
  if (!load.match) {
    for (const std::string& e : load.errors)
      std::cerr << program << ": " << e << "\n";
    throw CLI::RuntimeError(2);
  }
  match::MatchSpec m = *load.match;
  if (o.seconds_given) m.seconds = o.seconds;
  if (o.seed_given) m.seed = m.scenario.world.seed = o.seed;
  if (o.loss >= 0) m.radio.loss = o.loss;
  if (!o.first_kickoff.empty())
    m.first_kickoff = match::team_of(o.first_kickoff).value_or(m.first_kickoff);  // CLI-checked
  check_scenario_or_exit(program, m.scenario, o.scenario);
  const sim::RobotDescription robot = load_robot_or_exit(program, m.scenario.model_path);
  runtime::RobotConfig base = load_robot_config_or_exit(program, o.robot_config);
  base.motion.gait = load_gait_or_exit(program, o.gait);
  const runtime::RobotConfig cfg = robot_config_or_exit(program, m.scenario, base);
  if (const auto errors = match::team_config_errors(m, cfg); !errors.empty())
    fail_and_exit(program, errors);
  const std::string flc_path = flc_path_for(o.flc, m.scenario);
  const behaviors::ApproachBall flc = load_flc_or_exit(program, flc_path);
  match::MatchOptions mo;
  mo.log_path = o.log;
  mo.paths_path = o.paths;
  // The distributed mode's bus, opened before the run (an unopenable one is a set-up error).
  LcmBus bus(nullptr, &lcm_destroy);
  if (!o.lcm_url.empty()) {
    bus = open_lcm_or_exit(program, o.lcm_url);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
  }
  match::MatchResult r;
  try {
    r = bus ? match::run_match_node(m, robot, cfg.motion.gait, bus.get(), mo, &g_stop)
            : match::run_match(m, robot, cfg, flc, mo);
  } catch (const std::runtime_error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    throw CLI::RuntimeError(3);
  }
  if (o.json) {
    std::cout << match_json(m, r, flc_path).dump(2) << "\n";
    return;
  }
  std::cout << program << ": " << m.name << (r.distributed ? " (distributed)" : "") << " seed "
            << m.seed << ": red " << r.goals[0] << " - " << r.goals[1] << " blue after "
            << r.sim_time_s << " s simulated (" << r.wall_time_s << " s wall, "
            << r.sim_time_s / r.wall_time_s << " x real time); " << r.falls << " falls, " << r.outs
            << " outs, " << r.messages_sent << " team messages (" << r.messages_lost << " of "
            << r.message_copies << " copies lost)\n";
}

}  // namespace

void add_match_command(CLI::App& app) {
  auto o = std::make_shared<MatchOptions>();
  auto* cmd = app.add_subcommand(
      "match",
      "Play a simulated match headless in lockstep: two teams of up to four robots in one ODE "
      "world, team messages over a simulated wireless, a game controller (docs/match.md). "
      "Positions in the JSON and the paths file in mm and degrees, red's field frame (+x "
      "toward the goal red attacks).");
  cmd->add_option("--scenario", o->scenario,
                  "match file (TOML: [match] scenario, seconds, halves; [radio] loss, delay; "
                  "[red] and [blue] robots and coordinated)")
      ->required();
  auto* flc_opt = cmd->add_option("--flc", o->flc,
                                  "approach-ball FLC (FLL); default: the match scenario's, else "
                                  "config/approach_learned.fll");
  add_robot_config_option(*cmd, o->robot_config);
  add_gait_option(*cmd, o->gait);
  auto* seconds = cmd->add_option("--seconds", o->seconds, "time of play, s (both halves)")
                      ->check(number_in(1, 3600));
  auto* seed = cmd->add_option("--seed", o->seed, "seed of the physics, the cameras and the radio")
                   ->check(seed_number());
  cmd->add_option("--loss", o->loss, "the share of team messages lost (overrides [radio] loss)")
      ->check(number_in(0, 1));
  cmd->add_option("--first-kickoff", o->first_kickoff,
                  "the team that kicks off the first half, red | blue (overrides [match] "
                  "first_kickoff; the second half's is the other team's)")
      ->check(CLI::IsMember({"red", "blue"}));
  cmd->add_option("--log", o->log,
                  "write an LCM log (game_state_t, team_t, every robot's truth_t; lcm-logplayer "
                  "replays it)");
  cmd->add_option("--paths", o->paths,
                  "write every robot's and the ball's path as CSV (tools/plot-match draws it)");
  cmd->add_option("--lcm-url", o->lcm_url,
                  "distributed mode: this process the world, the cameras, the game controller "
                  "and the wireless, paced in real time; every robot's controller its own "
                  "program on this LCM bus (quadfuzz-robot --match FILE --team T --number N, "
                  "which takes the FLC; tools/match-distributed starts them all)")
      ->excludes(flc_opt);
  cmd->add_flag("--json", o->json, "print a JSON summary");
  cmd->callback([o, seconds, seed] {
    o->seconds_given = seconds->count() > 0;
    o->seed_given = seed->count() > 0;
    run(*o);
  });
}

}  // namespace quadfuzz::apps
