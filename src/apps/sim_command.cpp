#include "sim_command.hpp"

#include <lcm/lcm.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_checks.hpp"
#include "quadfuzz/runtime/actuation_delay.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/sim_node.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/world.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {
namespace {

// A walking command's code: any but the kicks (no walk to hold).
int command_code(const std::string& name) {
  for (int c = 0; c < gait::kNumCommands; ++c)
    if (!gait::is_kick(static_cast<gait::StepCommand>(c)) &&
        name == gait::to_string(static_cast<gait::StepCommand>(c)))
      return c;
  return -1;
}

// Per-step samples as CSV (field frame, mm and deg like the CLI), for the plots.
void write_samples(const std::string& path, const runtime::RunResult& r) {
  std::ofstream f(path);
  if (!f) {
    std::cerr << "quadfuzz sim: --samples " << path << ": cannot open for writing\n";
    throw CLI::RuntimeError(2);
  }
  f << "step,time_s,x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm,pan_deg,tilt_deg,state,command,"
       "map_ball_dist_mm,map_ball_bearing_deg,map_goal_bearing_deg,ball_px,pose_x_mm,pose_y_mm,"
       "pose_heading_deg,pose_sigma_mm\n";
  for (const auto& s : r.samples)
    f << s.step << ',' << static_cast<double>(s.utime) * 1e-6 << ',' << s.x_m * 1e3 << ','
      << s.y_m * 1e3 << ',' << s.heading_rad * 180 / M_PI << ',' << s.ball_x_m * 1e3 << ','
      << s.ball_y_m * 1e3 << ',' << s.pan_rad * 180 / M_PI << ',' << s.tilt_rad * 180 / M_PI << ','
      << behaviors::to_string(s.state) << ',' << gait::to_string(s.command) << ','
      << (s.map_ball_known ? std::to_string(s.map_ball_dist_m * 1e3) : "") << ','
      << (s.map_ball_known ? std::to_string(s.map_ball_bearing_rad * 180 / M_PI) : "") << ','
      << (s.map_goal_known ? std::to_string(s.map_goal_bearing_rad * 180 / M_PI) : "") << ','
      << s.ball_px << ',' << s.pose_x_m * 1e3 << ',' << s.pose_y_m * 1e3 << ','
      << s.pose_heading_rad * 180 / M_PI << ',' << s.pose_sigma_m * 1e3 << '\n';
}

struct SimOptions {
  std::string model = default_model();
  std::string field = "legged2005";
  std::string command, flc, robot_config, gait;
  std::string log, scenario, lcm_url, samples, starts;
  size_t start = 0;  // 1-based row of --starts; 0: none
  double seconds = 10, x_mm = 0, y_mm = 0, heading_deg = 0, ball_x_mm = 1000, ball_y_mm = 0;
  uint64_t seed = 1;
  int delay_steps = 1;
  bool json = false;
  // Which were given on the command line (they override the scenario's).
  bool scenario_given = false, seconds_given = false, seed_given = false, delay_given = false;
  bool distributed = false;
};

// The fixed command of --command, if any.
std::optional<gait::StepCommand> fixed_command(const SimOptions& o) {
  if (o.command.empty()) return std::nullopt;
  const int code = command_code(o.command);
  if (code < 0) {
    std::cerr << "quadfuzz sim: --command '" << o.command
              << "': expected one of MF LF RF LT RT BACKWARD STOP SIDE_LEFT SIDE_RIGHT SPRINT\n";
    throw CLI::RuntimeError(2);
  }
  return static_cast<gait::StepCommand>(code);
}

// The scenario file's, or one made of the start options; the command line's overrides.
scenario::Scenario scenario_for(const SimOptions& o, bool fixed) {
  scenario::Scenario sc;
  if (o.scenario_given) {
    sc = load_scenario_or_exit("quadfuzz sim", o.scenario);
  } else {
    sc.model_path = o.model;
    sc.world.field = *sim::FieldSpec::preset_named(o.field);
    sc.robot = {o.x_mm / 1000, o.y_mm / 1000, o.heading_deg * M_PI / 180};
    sc.ball = {o.ball_x_mm / 1000, o.ball_y_mm / 1000, 0};
    sc.seconds = o.seconds;
    sc.world.seed = o.seed;
    sc.task.kind = scenario::TaskSpec::Kind::kAttack;
  }
  if (fixed) sc.task.kind = scenario::TaskSpec::Kind::kWalk;
  if (o.seconds_given) sc.seconds = o.seconds;
  if (!o.starts.empty()) {
    // Run N of `quadfuzz eval --starts FILE [--seed B]`, to the digit: its start, its seed.
    const std::vector<Start> starts = read_starts_or_exit("quadfuzz sim", o.starts, sc.world);
    if (o.start > starts.size()) {
      std::cerr << "quadfuzz sim: --start " << o.start << ": " << o.starts << " has "
                << starts.size() << " starts (expected 1 to " << starts.size() << ")\n";
      throw CLI::RuntimeError(2);
    }
    place_start(starts[o.start - 1], o.start - 1, o.seed_given ? o.seed : sc.world.seed, sc);
  } else if (o.seed_given) {
    sc.world.seed = o.seed;
  }
  if (o.delay_given) sc.task.delay_steps = o.delay_steps;
  if (!o.scenario_given)
    if (const auto p = sim::start_problems(sc.world, sc.robot, sc.ball); !p.empty()) {
      for (const auto& e : p)
        std::cerr << "quadfuzz sim: --x-mm/--y-mm/--heading-deg/--ball-x-mm/--ball-y-mm: " << e
                  << "\n";
      throw CLI::RuntimeError(2);
    }
  return sc;
}

runtime::RunResult run_distributed(const SimOptions& o, const scenario::Scenario& sc,
                                   const sim::RobotDescription& robot, const gait::GaitParams& gait,
                                   runtime::SimNodeCounters& node) {
  const LcmBus bus = open_lcm_or_exit("quadfuzz sim", o.lcm_url);
  return runtime::run_sim_node(sc, robot, gait, bus.get(), o.log, node);
}

// This process's resident memory, KiB (Linux: /proc/self/statm); -1 if unknown.
long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident)) return -1;
  return pages_resident * (sysconf(_SC_PAGESIZE) / 1024);
}

nlohmann::json bus_json(const runtime::SimNodeCounters& node) {
  auto direction = [](const runtime::BusFaultCounters& c) {
    return nlohmann::json{{"messages", c.passed},
                          {"dropped", c.dropped},
                          {"duplicated", c.duplicated},
                          {"delayed", c.delayed},
                          {"reordered", c.reordered}};
  };
  return {{"targets_taken", node.targets.taken},
          {"targets_lost", node.targets.lost},
          {"targets_reordered", node.targets.reordered},
          {"targets_restarts", node.targets.restarts},
          {"behaviors_rejected", node.behaviors_rejected},
          {"controller_stale_vision", node.controller_stale_vision},
          {"faults_out", direction(node.bus_out)},
          {"faults_in", direction(node.bus_in)},
          {"paused_s", node.paused_s}};
}

nlohmann::json summary_json(const SimOptions& o, const scenario::Scenario& sc,
                            const runtime::RunResult& res, const std::string& flc_path,
                            const runtime::SimNodeCounters& node,
                            const std::vector<long>& rss_kib) {
  const Eigen::Vector3d d = res.end.body.translation() - res.start.body.translation();
  // Forward speed: displacement along the start heading.
  const double fwd =
      d.x() * std::cos(res.start.heading_rad) + d.y() * std::sin(res.start.heading_rad);
  nlohmann::json j = {
      {"command", o.distributed ? "" : o.command},
      {"task", scenario::to_string(sc.task.kind)},
      {"flc", flc_path},
      {"sim_time_s", res.sim_time_s},
      {"wall_time_s", res.wall_time_s},
      {"real_time_factor", res.sim_time_s / res.wall_time_s},
      {"steps", res.steps},
      {"fell", res.fell},
      {"scored", res.scored},
      {"arrived", res.arrived},
      {"conceded", res.conceded},
      {"out_of_play", res.out_of_play},
      {"ball_to_robot_min_mm", res.ball_to_robot_min_m < 0 ? -1.0 : res.ball_to_robot_min_m * 1e3},
      {"success", res.success},
      {"ball_to_target_min_mm",
       res.ball_to_target_min_m < 0 ? -1.0 : res.ball_to_target_min_m * 1e3},
      {"forward_speed_mm_s", fwd / res.sim_time_s * 1000},
      {"heading_drift_deg", res.heading_change_rad * 180 / M_PI},
      {"steady_forward_speed_mm_s", res.steady_forward_m_s * 1000},
      {"steady_sideways_speed_mm_s", res.steady_sideways_m_s * 1000},
      {"steady_turn_rate_deg_s", res.steady_turn_rad_s * 180 / M_PI},
      {"final_x_mm", res.end.body.translation().x() * 1000},
      {"final_y_mm", res.end.body.translation().y() * 1000},
      {"final_heading_deg", res.end.heading_rad * 180 / M_PI},
      {"final_ball_x_mm", res.end.ball.x() * 1000},
      {"final_ball_y_mm", res.end.ball.y() * 1000},
      {"final_dist_mm", res.final.dist_m * 1000},
      {"final_theta_deg", res.final.theta_rad * 180 / M_PI},
      {"final_alpha_deg", res.final.alpha_rad * 180 / M_PI},
      {"vision_frames", res.vision_frames},
      {"delay_steps", sc.task.delay_steps},
      {"first_motion_s", res.first_motion_s},
      {"physics_step_s", sc.world.physics.step_s},
      {"physics_solver",
       sc.world.physics.solver == sim::PhysicsSpec::Solver::kDantzig ? "dantzig" : "quickstep"},
      {"solver_messages", sim::World::solver_messages()},
      {"seed", sc.world.seed},
      {"scenario", sc.name},
      {"mode", o.distributed ? "distributed" : "lockstep"},
      {"targets_received", node.targets_received},
      {"targets_rejected", node.targets_rejected},
      // What the controller rejected: by validation, and frames out of sequence.
      {"rejected_frames",
       o.distributed ? node.controller_bad_messages : res.last_record.rejected_frames},
      {"stale_frames", o.distributed ? node.controller_stale_frames : res.last_record.stale_frames},
      {"bus", bus_json(node)},
      {"goals", res.goals},
      {"goal_times_s", res.goal_times_s},
      {"outs", res.outs},
      {"nonfinite_targets", res.nonfinite_targets},
      {"tilt_trips", res.tilt_trips},
      {"nan_inputs", res.last_record.nan_inputs},
      {"landmarks_used", res.last_record.landmarks_used},
      {"landmark_glances", res.last_record.landmark_glances},
      {"landmarks_rejected", res.last_record.landmarks_rejected},
      {"tick_p50_us", res.tick_p50_us},
      {"tick_p99_us", res.tick_p99_us},
      {"tick_max_us", res.tick_max_us},
      {"rss_kib", rss_kib},
      {"faults",
       {{"vision_dropped", res.faults.vision_dropped},
        {"vision_burst_dropped", res.faults.vision_burst_dropped},
        {"vision_duplicated", res.faults.vision_duplicated},
        {"vision_delayed", res.faults.vision_delayed},
        {"false_balls", res.faults.false_balls},
        {"silent_ticks", res.faults.silent_ticks},
        {"servo_failed", res.faults.servo_failed}}}};
  // The controller's pose estimate against the truth at each decision (lockstep).
  j.update(localisation_json(res));
  return j;
}

void run_sim(const SimOptions& o) {
  const std::optional<gait::StepCommand> fixed = fixed_command(o);
  const scenario::Scenario sc = scenario_for(o, fixed.has_value());
  check_scenario_or_exit("quadfuzz sim", sc, o.scenario, o.distributed);
  const sim::RobotDescription robot = load_robot_or_exit("quadfuzz sim", sc.model_path);
  runtime::RunResult res;
  runtime::SimNodeCounters node;
  std::string flc_path;
  std::vector<long> rss_kib;  // every simulated minute (lockstep) and at the end
  try {
    if (o.distributed) {
      res = run_distributed(o, sc, robot, load_gait_or_exit("quadfuzz sim", o.gait), node);
    } else {
      runtime::RobotConfig base = load_robot_config_or_exit("quadfuzz sim", o.robot_config);
      base.motion.gait = load_gait_or_exit("quadfuzz sim", o.gait);
      runtime::RobotConfig cfg = robot_config_or_exit("quadfuzz sim", sc, base);
      cfg.fixed_command = fixed;
      flc_path = flc_path_for(o.flc, sc);
      const behaviors::ApproachBall flc = load_flc_or_exit("quadfuzz sim", flc_path);
      const auto task_flc = load_task_flc_or_exit("quadfuzz sim", sc, cfg);
      runtime::RunOptions ro;
      ro.task_flc = task_flc ? &*task_flc : nullptr;
      ro.log_path = o.log;
      ro.record_samples = !o.samples.empty();
      ro.progress = [&rss_kib](const runtime::RunResult&) { rss_kib.push_back(resident_kib()); };
      res = runtime::run_lockstep(sc, robot, cfg, flc, ro);
    }
  } catch (const CLI::Error&) {
    throw;  // already reported (bad input: exit 2)
  } catch (const std::runtime_error& e) {
    std::cerr << "quadfuzz sim: " << e.what() << "\n";
    throw CLI::RuntimeError(3);
  }
  if (!o.samples.empty()) write_samples(o.samples, res);
  rss_kib.push_back(resident_kib());
  const nlohmann::json j = summary_json(o, sc, res, flc_path, node, rss_kib);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else if (fixed) {
    std::cout << "quadfuzz sim: " << o.command << " for " << res.sim_time_s << " s: forward "
              << j["forward_speed_mm_s"].get<double>() << " mm/s, heading drift "
              << j["heading_drift_deg"].get<double>() << " deg, " << (res.fell ? "fell" : "upright")
              << ", real-time factor " << j["real_time_factor"].get<double>() << "\n";
  } else {
    std::cout << "quadfuzz sim: " << (sc.name.empty() ? j["task"].get<std::string>() : sc.name)
              << (o.distributed ? " (distributed)" : "") << ": "
              << (res.scored ? "SCORED" : (res.success ? "success" : "no success")) << " after "
              << res.steps << " steps, " << res.sim_time_s << " s simulated (" << res.wall_time_s
              << " s wall)" << (res.fell ? ", the robot fell" : "")
              << "; final distance to the ball " << j["final_dist_mm"].get<double>() << " mm\n";
  }
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand(
      "sim",
      "Run the ODE-simulated robot headless. By default in lockstep with the controller (the "
      "simulator is the clock): the scenario's behaviours (attacker or approach) with its FLC, "
      "or one fixed one-step command with --command. Positions in mm and angles in degrees, "
      "field frame: origin at the centre spot, +x toward the opponent goal, +y left, heading "
      "counter-clockwise from +x.");
  auto* scenario_opt = cmd->add_option(
      "--scenario", o->scenario,
      "scenario file (TOML: pitch, physics, ball, camera noise, start, seed, duration, task); "
      "--seconds, --seed and --delay-steps given on the command line override it");
  cmd->add_option("--model", o->model, "robot URDF (without --scenario)")->check(CLI::ExistingFile);
  cmd->add_option("--field", o->field, "pitch preset")
      ->check(CLI::IsMember({"legged2004", "legged2005"}));
  cmd->add_option("--command", o->command,
                  "drive the robot with one fixed one-step command instead of the behaviours: MF "
                  "LF RF LT RT BACKWARD STOP SIDE_LEFT SIDE_RIGHT SPRINT");
  auto* flc_opt = cmd->add_option("--flc", o->flc,
                                  "approach-ball FLC (FLL) for the behaviours; default: the "
                                  "scenario's, else config/approach_learned.fll");
  add_robot_config_option(*cmd, o->robot_config);
  add_gait_option(*cmd, o->gait);
  auto* seconds_opt =
      cmd->add_option("--seconds", o->seconds, "simulated time, s")->check(number_in(1e-3, 3600));
  // The same ranges as the scenario file's keys; on the pitch is checked with the start.
  cmd->add_option("--x-mm", o->x_mm, "robot start x, mm")->check(number_in(-1e4, 1e4));
  cmd->add_option("--y-mm", o->y_mm, "robot start y, mm")->check(number_in(-1e4, 1e4));
  cmd->add_option("--heading-deg", o->heading_deg, "robot start heading, deg")
      ->check(number_in(-360, 360));
  cmd->add_option("--ball-x-mm", o->ball_x_mm, "ball start x, mm")->check(number_in(-1e4, 1e4));
  cmd->add_option("--ball-y-mm", o->ball_y_mm, "ball start y, mm")->check(number_in(-1e4, 1e4));
  auto* seed_opt = cmd->add_option("--seed", o->seed,
                                   "seed of the physics and the camera noise (with --start: the "
                                   "base seed, as eval's)")
                       ->check(seed_number());
  auto* starts_opt =
      cmd->add_option("--starts", o->starts,
                      "with --start N and --scenario: replay run N of `quadfuzz eval "
                      "--starts FILE` (the row's start, seed base + N - 1)");
  auto* start_opt =
      cmd->add_option("--start", o->start, "the row of --starts (1-based, as eval's records)")
          ->check(CLI::Range(size_t{1}, size_t{1000000}));
  starts_opt->needs(start_opt)->needs(scenario_opt);
  start_opt->needs(starts_opt);
  cmd->add_option("--log", o->log, "write an LCM log (lcm-logplayer replays it)");
  cmd->add_option("--samples", o->samples,
                  "write the robot's state at every step as CSV (mm, deg; for plots)");
  auto* delay_opt =
      cmd->add_option("--delay-steps", o->delay_steps,
                      "actuation delay: a decision (one per gait cycle) executes this many steps "
                      "later")
          ->check(number_in(0, runtime::ActuationDelay::kMaxSteps));
  cmd->add_flag("--json", o->json, "print a JSON summary");
  auto* url_opt = cmd->add_option(
      "--lcm-url", o->lcm_url,
      "distributed mode: run as a standalone node paced in real time, publishing vision_t, "
      "joint_state_t and truth_t and driving the servos with the joint_targets_t it receives "
      "(from quadfuzz-robot or `quadfuzz motion`); instead of --command");
  url_opt->excludes("--command");
  url_opt->excludes(flc_opt);
  url_opt->excludes("--config");
  for (auto* start :
       {"--x-mm", "--y-mm", "--heading-deg", "--ball-x-mm", "--ball-y-mm", "--model", "--field"})
    cmd->get_option(start)->excludes(scenario_opt);
  cmd->callback([o, scenario_opt, seconds_opt, seed_opt, url_opt, delay_opt] {
    o->scenario_given = scenario_opt->count() > 0;
    o->seconds_given = seconds_opt->count() > 0;
    o->seed_given = seed_opt->count() > 0;
    o->delay_given = delay_opt->count() > 0;
    o->distributed = url_opt->count() > 0;
    run_sim(*o);
  });
}

}  // namespace quadfuzz::apps
