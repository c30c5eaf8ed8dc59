// quadfuzz-robot: the controller as a program -- behaviours (the attacker FSM with the FLC)
// and the gait -- on LCM: vision_t in; step_command_t, joint_targets_t and behavior_t out;
// paced by the fixed-rate loop at the gait's tick (125 Hz). The same RobotController the
// lockstep runtime drives. Prints its counters and timing as JSON when it ends. On the host
// it can also play in a distributed match (--match, --team, --number: docs/match.md): its
// channels carry its team and number, it hears the game controller and its team-mates
// through the simulated wireless, and sends its own team messages.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <quadfuzz/lcmtypes/channels.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/lcm_robot_transport.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "robot_setup.hpp"
#ifdef QF_ROBOT_READS_SCENARIOS
#include "quadfuzz/match/match.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#endif

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}

// The counters and timing printed when the program ends.
nlohmann::json summary(const quadfuzz::runtime::TimingStats& s,
                       const quadfuzz::runtime::RobotController& ctl,
                       const quadfuzz::runtime::LcmRobotTransport& transport, int32_t game_states,
                       const std::array<int32_t, 6>& refused) {
  const auto& r = ctl.attacker().record();
  nlohmann::json j = {
      {"ticks", s.ticks},
      {"overruns", s.overruns},
      {"runtime_p99_us", s.runtime.percentile(0.99) / 1e3},
      {"runtime_max_us", s.runtime.max_ns() / 1e3},
      {"decisions", ctl.decisions()},
      {"state", quadfuzz::behaviors::to_string(ctl.attacker().state())},
      {"transitions", ctl.attacker().num_transitions()},
      {"frames_received", transport.frames_received()},
      {"bad_messages", transport.bad_messages()},  // refused by decoding
      {"rejected_frames", r.rejected_frames},      // decoded, refused by the local map
      {"stale_frames", r.stale_frames},            // out of sequence, ignored
      {"published", transport.published()},
      {"stale_vision_decisions", r.stale_vision},
      {"no_rule_fired", r.no_rule_fired},
      {"tilt_trips", ctl.tilt_trips()},
      {"body_holds", ctl.body_holds()},  // the body watchdog: silences of the trunk's readings
      {"held_ticks", ctl.held_ticks()}};
  if (const quadfuzz::behaviors::TeamPlayer* t = ctl.team())  // a match's
    j["team_layer"] = {{"role", quadfuzz::behaviors::to_string(t->role())},
                       {"role_switches", t->role_switches()},
                       {"messages_sent", t->messages_sent()},
                       {"messages_heard", t->model().heard()},
                       {"messages_rejected", t->model().rejected()},
                       // why (the team model's reasons)
                       {"rejected_other_team", refused[1]},
                       {"rejected_unknown_robot", refused[2]},
                       {"rejected_own_number", refused[3]},
                       {"rejected_stale", refused[4]},
                       {"rejected_bad", refused[5]},
                       {"messages_dropped", transport.team_dropped()},  // the loop was behind
                       {"game_states", game_states}};
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quadfuzz;
  CLI::App app{
      "quadfuzz-robot: the robot controller (behaviours + gait) on LCM. Consumes vision_t; "
      "publishes step_command_t, joint_targets_t and behavior_t; paced in real time."};
  std::string url = channels::kDefaultLcmUrl, flc = apps::default_flc(), task = "attack",
              config_path, gait_path;
  double seconds = 0;
  int delay_steps = 1;
  app.add_option("--lcm-url", url, "LCM URL (default: this host only, TTL 0)");
  auto* flc_opt = app.add_option("--flc", flc, "approach-ball FLC (FLL)")->check(CLI::ExistingFile);
  auto* task_opt =
      app.add_option("--task", task, "attack (score) or approach (reach the ball facing the goal)")
          ->check(CLI::IsMember({"attack", "approach"}));
  auto* delay_opt = app.add_option("--delay-steps", delay_steps, "actuation delay, steps")
                        ->check(apps::number_in(0, runtime::ActuationDelay::kMaxSteps));
  apps::add_robot_config_option(app, config_path);
  apps::add_gait_option(app, gait_path);
#ifdef QF_ROBOT_READS_SCENARIOS
  std::string scenario_path;
  app.add_option("--scenario", scenario_path,
                 "take the task, the delay, the FLC and the world's facts (ball diameter, goal "
                 "width, focal length) from a scenario file, as `quadfuzz sim` does; --task, "
                 "--delay-steps and --flc given on the command line override it (host build)")
      ->check(CLI::ExistingFile);
  std::string match_path, team_name = "red";
  int number = 2;
  auto* match_opt =
      app.add_option("--match", match_path,
                     "play in a distributed match (quadfuzz match --lcm-url with the same file): "
                     "the match's scenario gives the delay, the FLC and the world's facts, its "
                     "teams the team layer; --flc and --delay-steps override (host build)")
          ->check(CLI::ExistingFile)
          ->excludes("--scenario")
          ->excludes(task_opt);
  auto* team_opt =
      app.add_option("--team", team_name, "the match's team this robot plays for: red or blue")
          ->check(CLI::IsMember({"red", "blue"}))
          ->needs(match_opt);
  auto* number_opt =
      app.add_option("--number", number, "its player number in the team, 1..4 (1: the goalie)")
          ->check(CLI::Range(1, 4))
          ->needs(match_opt);
  match_opt->needs(team_opt)->needs(number_opt);
#endif
  app.add_option("--seconds", seconds, "stop after this long (0: run until a signal)")
      ->check(apps::non_negative_number());
  try {
    app.parse(argc, argv);
    runtime::RobotConfig base = apps::load_robot_config_or_exit("quadfuzz-robot", config_path);
    base.motion.gait = apps::load_gait_or_exit("quadfuzz-robot", gait_path);
#ifdef QF_ROBOT_READS_SCENARIOS
    if (!scenario_path.empty()) {
      const auto r = scenario::load_scenario(scenario_path, "");
      if (!r.scenario) apps::fail_and_exit("quadfuzz-robot", r.errors);
      base = scenario::controller_config(*r.scenario, base);
      if (task_opt->count() == 0) task = scenario::to_string(r.scenario->task.kind);
      if (const char* why = scenario::lockstep_only_reason(r.scenario->task.kind))
        apps::fail_and_exit("quadfuzz-robot", {scenario_path + ": task.kind: \"" +
                                               scenario::to_string(r.scenario->task.kind) +
                                               "\" is not in the distributed mode yet (" + why +
                                               "); quadfuzz sim runs it in lockstep"});
      if (delay_opt->count() == 0) delay_steps = r.scenario->task.delay_steps;
      if (flc_opt->count() == 0 && !r.scenario->task.flc_path.empty())
        flc = r.scenario->task.flc_path;
    }
    std::optional<match::MatchSpec> match;
    const int team = match::team_of(team_name).value_or(match::kRed);  // CLI-checked
    if (!match_path.empty()) {
      match::MatchLoad r = match::load_match(match_path, "");
      if (!r.match) apps::fail_and_exit("quadfuzz-robot", r.errors);
      const auto& numbers = r.match->teams[static_cast<size_t>(team)].numbers;
      if (std::find(numbers.begin(), numbers.end(), number) == numbers.end())
        apps::fail_and_exit("quadfuzz-robot",
                            {match_path + ": " + team_name + ".robots: has no number " +
                             std::to_string(number) + " (--number)"});
      match = std::move(r.match);
      base = scenario::controller_config(match->scenario, base);
      if (delay_opt->count() == 0) delay_steps = match->scenario.task.delay_steps;
      if (flc_opt->count() == 0 && !match->scenario.task.flc_path.empty())
        flc = match->scenario.task.flc_path;
    }
#else
    (void)task_opt, (void)delay_opt, (void)flc_opt;
#endif
    runtime::RobotConfig cfg = apps::robot_config_or_exit(
        "quadfuzz-robot",
        task == "approach" ? behaviors::Task::kApproach : behaviors::Task::kAttack, delay_steps,
        base);
    const behaviors::ApproachBall approach = apps::load_flc_or_exit("quadfuzz-robot", flc);
    runtime::RobotChannels channels = runtime::RobotChannels::single();
    std::unique_ptr<behaviors::TeamPlayer> team_layer;
#ifdef QF_ROBOT_READS_SCENARIOS
    std::optional<match::RefereeListener> referee;
    if (match) {
      if (const auto errors = match::team_config_errors(*match, cfg); !errors.empty())
        apps::fail_and_exit("quadfuzz-robot", errors);  // a team's own robot file
      const match::PlayerSetup s = match::player_setup(*match, cfg, team, number);
      cfg = s.config;
      team_layer = std::make_unique<behaviors::TeamPlayer>(s.team_params, s.goalie_block);
      referee.emplace(s.field, team, number);
      channels = runtime::RobotChannels::match(team, number);
    }
#endif
    runtime::LcmRobotTransport transport(url, channels);
    if (!transport.good()) apps::cannot_open_lcm_and_exit("quadfuzz-robot", url);
    auto ctl = std::make_unique<runtime::RobotController>(cfg, approach);
    ctl->set_team(team_layer.get());
    std::array<int32_t, 6> refused{};  // team messages by behaviors::Rejection
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    transport.start();
    const double tick_s = cfg.motion.gait.tick_s;
    runtime::FixedRateLoop loop(static_cast<int64_t>(tick_s * 1e9 + 0.5));
    const uint64_t max_ticks = static_cast<uint64_t>(seconds / tick_s + 0.5);
    const int64_t t0 = runtime::monotonic_ns();
    loop.run(
        [&](uint64_t i) {
          runtime::RobotInput in;
          in.utime = (runtime::monotonic_ns() - t0) / 1000;
          behaviors::VisionFrame v;
          if (transport.poll_vision(v)) in.vision = v;
          std::array<double, 3> accel;
          if (transport.poll_accel(accel)) in.accel_m_s2 = accel;
#ifdef QF_ROBOT_READS_SCENARIOS
          if (referee) {  // a match: the game controller says when to play, the mates talk
            game_state_t gs;
            sim::RobotPose2D place;
            if (transport.poll_game_state(gs) && referee->hear(gs, place))
              ctl->restart(place.x_m, place.y_m, place.heading_rad, in.utime);
            in.stand = referee->stand();
          }
#endif
          behaviors::TeamMessage heard;
          while (team_layer && transport.poll_team(heard))  // judged by the team model
            ++refused[static_cast<size_t>(team_layer->hear(heard, in.utime))];
          const runtime::RobotOutput out = ctl->step(in);
          if (team_layer && team_layer->params().coordinated && team_layer->message_due(in.utime))
            transport.post_team(
                runtime::to_message(team_layer->message(ctl->attacker(), in.utime)));
          runtime::TargetsOut t;
          t.utime = in.utime;
          t.seq = static_cast<int32_t>(i);
          t.position_rad = out.motion.walk.joints;
          t.clipped = out.motion.walk.clipped;
          transport.post_targets(t);
          if (!out.held) transport.post_command(out.sent);
          if (out.decided)
            transport.post_behavior(
                runtime::behavior_message(*ctl, static_cast<int32_t>(transport.bad_messages())));
        },
        g_stop, max_ticks);
    transport.stop();
    int32_t game_states = 0;  // heard from the game controller (a match's)
#ifdef QF_ROBOT_READS_SCENARIOS
    if (referee) game_states = referee->messages();
#endif
    const nlohmann::json j = summary(loop.stats(), *ctl, transport, game_states, refused);
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    return apps::exit_status(app, e);
  }
}
