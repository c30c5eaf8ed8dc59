// A soak of the trot in ODE: for each seed, 30 s (default) of one-step commands drawn at
// random from a range, every step, with the head held at a tilt or swept at a given rate;
// counts falls (and the paw kicks begun, when codes 9 and 10, KICK_LEFT and KICK_RIGHT, are
// drawn). The walking tests run single commands for seconds; this is the long run.
//
//   gait_soak [--seeds N] [--seconds S] [--first-cmd C] [--last-cmd C] [--tilt RAD]
//             [--head-rate RAD_S] [--urdf FILE] [--gait FILE | --stance-height M ...]
//
// Findings (docs/benchmarks.md): with QuickStep at 1 ms and the paws' friction at 1.0, MF with
// the head held at tilt -0.3 rad fell in 10 of 10 seeds within 30 s; with the shipped physics
// (friction 0.6, the exact solver at 8 ms) no condition falls.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <random>

#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/sim/world.hpp"

using namespace quadfuzz;

int main(int argc, char** argv) {
  CLI::App app{"gait_soak: falls of the ODE trot under random one-step commands"};
  int seeds = 10, first = 0, last = 0;
  double seconds = 30, tilt = -0.3, head_rate = 0;
  std::string urdf = QF_SOURCE_DIR "/models/quadfuzz_ers7.urdf";
  app.add_option("--seeds", seeds)->check(CLI::PositiveNumber);
  app.add_option("--seconds", seconds)->check(CLI::PositiveNumber);
  app.add_option("--first-cmd", first,
                 "first step_command_t code drawn (9, 10: the kicks; 11: SPRINT)")
      ->check(CLI::Range(0, gait::kNumCommands - 1));
  app.add_option("--last-cmd", last, "last code drawn")
      ->check(CLI::Range(0, gait::kNumCommands - 1));
  app.add_option("--tilt", tilt, "head tilt held (or the start of the sweep), rad");
  app.add_option("--head-rate", head_rate, "head sweep slew rate, rad/s (0: held)");
  app.add_option("--urdf", urdf)->check(CLI::ExistingFile);
  gait::GaitParams gp;
  std::string gait_file;
  auto* gait_opt = app.add_option("--gait", gait_file, "gait file (TOML, config/gait.toml's keys)")
                       ->check(CLI::ExistingFile);
  app.add_option("--stance-height", gp.stance_height_m, "gait parameter, m");
  app.add_option_function<double>(
      "--home-dx", [&gp](double v) { gp.home_dx_front_m = gp.home_dx_hind_m = v; },
      "gait parameter (front and hind paws), m");
  app.add_option("--home-dy", gp.home_dy_m, "gait parameter, m");
  app.add_option("--step-height", gp.step_height_m, "gait parameter, m");
  app.add_option("--duty", gp.duty, "gait parameter");
  app.add_option("--cycle-ticks", gp.cycle_ticks, "gait parameter");
  sim::PhysicsSpec phys;
  app.add_option("--servo-gain", phys.servo_gain_1_s, "physics parameter, 1/s");
  // defaults: the shipped physics (sim::PhysicsSpec)
  std::string solver = phys.solver == sim::PhysicsSpec::Solver::kDantzig ? "dantzig" : "quickstep";
  app.add_option("--solver", solver, "physics parameter")
      ->check(CLI::IsMember({"quickstep", "dantzig"}));
  app.add_option("--step", phys.step_s, "physics parameter, s (divides the 8 ms tick)")
      ->check(CLI::Range(1e-4, 0.008));
  app.add_option("--iterations", phys.quickstep_iterations, "physics parameter");
  app.add_option("--contact-cfm", phys.contact_cfm, "physics parameter");
  app.add_option("--contact-erp", phys.contact_erp, "physics parameter");
  app.add_option("--paw-friction", phys.paw_friction, "physics parameter");
  for (const char* o :
       {"--stance-height", "--home-dx", "--home-dy", "--step-height", "--duty", "--cycle-ticks"})
    app.get_option(o)->excludes(gait_opt);
  CLI11_PARSE(app, argc, argv);
  if (!gait_file.empty()) {
    const config::GaitLoad g = config::load_gait_params(gait_file);
    if (!g.params) {
      for (const auto& e : g.errors)
        std::fprintf(stderr, "gait_soak: %s\n", e.c_str());
      return 2;
    }
    gp = *g.params;
  }
  if (last < first) last = first;
  phys.solver = solver == "dantzig" ? sim::PhysicsSpec::Solver::kDantzig
                                    : sim::PhysicsSpec::Solver::kQuickStep;
  const auto robot = sim::load_robot(urdf);
  if (!robot.robot) {
    for (const auto& e : robot.errors)
      std::fprintf(stderr, "gait_soak: %s\n", e.c_str());
    return 2;
  }
  int falls = 0;
  double fall_time = 0;
  uint32_t kicks = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::WorldSpec ws;
    ws.seed = static_cast<uint64_t>(seed);
    ws.physics = phys;
    sim::World w(*robot.robot, ws);
    runtime::MotionConfig mc;
    mc.gait = gp;
    if (const auto e = mc.validate(); !e.empty()) {
      std::fprintf(stderr, "gait_soak: %s\n", e[0].c_str());
      return 2;
    }
    runtime::MotionNode node(mc);
    w.reset({0, 0, 0}, node.walk().stance_pose(), sim::Vec3(50, 50, 0));  // ball out of the way
    std::mt19937 rng(static_cast<uint32_t>(seed));
    std::uniform_int_distribution<int> pick(first, last);
    std::uniform_real_distribution<double> pan_to(-1.4, 1.4), tilt_to(-1.2, 0.0);
    int cmd = pick(rng);
    double pan = 0, t = tilt, want_pan = 0, want_tilt = tilt;
    const int per_tick = static_cast<int>(mc.gait.tick_s / ws.physics.step_s + 0.5);
    const auto steps = static_cast<int64_t>(seconds / ws.physics.step_s);
    for (int64_t k = 0; k < steps; ++k) {
      if (k % per_tick == 0) {
        const int64_t tick = k / per_tick;
        if (tick % mc.gait.cycle_ticks == 0) cmd = pick(rng);
        if (head_rate > 0 && tick % 100 == 0) {
          want_pan = pan_to(rng);
          want_tilt = tilt_to(rng);
        }
        const double m = head_rate * mc.gait.tick_s;
        pan += std::clamp(want_pan - pan, -m, m);
        t += std::clamp(want_tilt - t, -m, m);
        runtime::MotionInput in;
        in.utime = w.utime();
        in.command = runtime::StepCommandIn{in.utime, static_cast<int32_t>(tick),
                                            static_cast<gait::StepCommand>(cmd)};
        in.head_rad = {t, pan, 0};
        w.set_targets(node.step(in).walk.joints);
      }
      w.step();
      if (w.truth().fell) {
        ++falls;
        fall_time += static_cast<double>(w.utime()) * 1e-6;
        break;
      }
    }
    kicks += node.walk().kicks();
  }
  std::printf(
      "{\"seeds\": %d, \"seconds\": %g, \"commands\": [%d, %d], \"tilt_rad\": %g, "
      "\"head_rate_rad_s\": %g, \"falls\": %d, \"mean_fall_time_s\": %g, \"kicks\": %u}\n",
      seeds, seconds, first, last, tilt, head_rate, falls, falls ? fall_time / falls : 0.0, kicks);
  return 0;
}
