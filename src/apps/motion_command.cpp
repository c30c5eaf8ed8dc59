#include "motion_command.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/lcm_motion_transport.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "robot_setup.hpp"

namespace quadfuzz::apps {
namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}

nlohmann::json histogram_us(const runtime::Histogram& h) {
  return {{"p50_us", h.percentile(0.50) / 1e3},
          {"p99_us", h.percentile(0.99) / 1e3},
          {"max_us", h.max_ns() / 1e3},
          {"count", h.count()}};
}

nlohmann::json timing_json(const runtime::TimingStats& s) {
  return {{"nominal_period_us", s.nominal_period_ns / 1e3},
          {"ticks", s.ticks},
          {"overruns", s.overruns},
          {"missed_periods", s.missed_periods},
          {"period", histogram_us(s.period)},
          {"jitter", histogram_us(s.jitter)},
          {"runtime", histogram_us(s.runtime)}};
}

}  // namespace

void add_motion_command(CLI::App& app) {
  struct Options {
    std::string url = channels::kDefaultLcmUrl, gait;
    double rate_hz = 125, seconds = 0, timeout_s = 0.5;
    bool realtime = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "motion",
      "Run the motion node: step_command_t in (QF_STEP_COMMAND), joint_targets_t out "
      "(QF_JOINT_TARGETS) at a fixed rate; stops the robot when commands stop arriving. "
      "Prints its timing statistics as JSON when it ends (SIGINT/SIGTERM or --seconds).");
  cmd->add_option("--lcm-url", o->url, "LCM URL (default: this host only, TTL 0)");
  cmd->add_option("--rate-hz", o->rate_hz, "control rate: 125 (the AIBO's 8 ms frame) or 500")
      ->check(CLI::IsMember({125.0, 500.0}));
  cmd->add_option("--seconds", o->seconds, "stop after this long (0: run until a signal)")
      ->check(non_negative_number());
  cmd->add_option("--timeout-s", o->timeout_s, "watchdog: no command for this long stops the robot")
      ->check(positive_number());
  add_gait_option(*cmd, o->gait);
  cmd->add_flag("--realtime", o->realtime,
                "run the loop at SCHED_FIFO priority 80 with memory locked (root or "
                "CAP_SYS_NICE + CAP_IPC_LOCK); the LCM I/O thread stays at normal priority");
  cmd->callback([o] {
    runtime::MotionConfig cfg;
    cfg.gait = load_gait_or_exit("quadfuzz motion", o->gait);
    // Keep the gait's cycle duration at either rate.
    cfg.gait.cycle_ticks = static_cast<int>(cfg.gait.cycle_s() * o->rate_hz + 0.5);
    cfg.gait.tick_s = 1.0 / o->rate_hz;
    cfg.command_timeout_us = static_cast<int64_t>(o->timeout_s * 1e6);
    if (const auto errors = cfg.validate(); !errors.empty()) {
      for (const auto& e : errors)
        std::cerr << "quadfuzz motion: " << e << "\n";
      throw CLI::RuntimeError(2);
    }
    runtime::LcmMotionTransport transport(o->url);
    if (!transport.good()) cannot_open_lcm_and_exit("quadfuzz motion", o->url);
    auto node = std::make_unique<runtime::MotionNode>(cfg);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    transport.start();  // before raising the priority: the I/O thread keeps the default policy
    if (o->realtime) {
      if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        std::cerr << "quadfuzz motion: --realtime: mlockall failed: " << std::strerror(errno)
                  << "\n";
        throw CLI::RuntimeError(2);
      }
      sched_param sp{};
      sp.sched_priority = 80;
      if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); rc != 0) {
        std::cerr << "quadfuzz motion: --realtime: SCHED_FIFO refused: " << std::strerror(rc)
                  << "\n";
        throw CLI::RuntimeError(2);
      }
    }
    const auto period_ns = static_cast<int64_t>(1e9 / o->rate_hz);
    runtime::FixedRateLoop loop(period_ns);
    const uint64_t max_ticks = static_cast<uint64_t>(o->seconds * o->rate_hz);
    const int64_t t0 = runtime::monotonic_ns();
    runtime::TargetsOut out;
    loop.run(
        [&](uint64_t i) {
          runtime::MotionInput in;
          in.utime = (runtime::monotonic_ns() - t0) / 1000;
          runtime::StepCommandIn c;
          if (transport.poll_command(c)) in.command = c;
          const runtime::MotionOutput m = node->step(in);
          out.utime = in.utime;
          out.seq = static_cast<int32_t>(i);
          out.position_rad = m.walk.joints;
          out.clipped = m.walk.clipped;
          transport.post_targets(out);
        },
        g_stop, max_ticks);
    transport.stop();
    const auto& c = node->counters();
    nlohmann::json j = timing_json(loop.stats());
    j["rate_hz"] = o->rate_hz;
    j["realtime"] = o->realtime;
    j["commands"] = c.commands;
    j["lost_commands"] = c.lost;
    j["superseded_commands"] = transport.superseded();
    j["received_commands"] = transport.received();
    j["reordered_commands"] = c.reordered;
    j["invalid_commands"] = c.invalid;
    j["bad_messages"] = transport.bad_messages();
    j["watchdog_trips"] = c.watchdog_trips;
    j["published"] = transport.published();
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace quadfuzz::apps
