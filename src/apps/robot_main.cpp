// quadfuzz-robot: the controller as a program -- behaviours (the attacker FSM with the FLC)
// and the gait -- on LCM: vision_t in; step_command_t, joint_targets_t and behavior_t out;
// paced by the fixed-rate loop at the gait's tick (125 Hz). The same RobotController the
// lockstep runtime drives. Prints its counters and timing as JSON when it ends.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/lcm_robot_transport.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "robot_setup.hpp"
#ifdef QF_ROBOT_READS_SCENARIOS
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
                       const quadfuzz::runtime::LcmRobotTransport& transport) {
  const auto& r = ctl.attacker().record();
  return {{"ticks", s.ticks},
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
#else
    (void)task_opt, (void)delay_opt, (void)flc_opt;
#endif
    const runtime::RobotConfig cfg = apps::robot_config_or_exit(
        "quadfuzz-robot",
        task == "approach" ? behaviors::Task::kApproach : behaviors::Task::kAttack, delay_steps,
        base);
    const behaviors::ApproachBall approach = apps::load_flc_or_exit("quadfuzz-robot", flc);
    runtime::LcmRobotTransport transport(url);
    if (!transport.good()) {
      std::cerr << "quadfuzz-robot: cannot open LCM at '" << url
                << "' (no multicast route? sudo ip route add 239.0.0.0/8 dev lo)\n";
      return 2;
    }
    auto ctl = std::make_unique<runtime::RobotController>(cfg, approach);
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
          const runtime::RobotOutput out = ctl->step(in);
          runtime::TargetsOut t;
          t.utime = in.utime;
          t.seq = static_cast<int32_t>(i);
          t.position_rad = out.motion.walk.joints;
          t.clipped = out.motion.walk.clipped;
          transport.post_targets(t);
          if (!out.held) transport.post_command(out.sent);
          if (out.decided)
            transport.post_behavior(runtime::to_message(
                ctl->attacker().record(), static_cast<int32_t>(transport.bad_messages())));
        },
        g_stop, max_ticks);
    transport.stop();
    const nlohmann::json j = summary(loop.stats(), *ctl, transport);
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    return apps::exit_status(app, e);
  }
}
