#include "setup.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "quadfuzz/core/text_file.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/sim/robot_description.hpp"

namespace quadfuzz::apps {

scenario::Scenario load_scenario_or_exit(const std::string& program, const std::string& path) {
  auto r = scenario::load_scenario(path, default_model());
  if (!r.scenario) fail_and_exit(program, r.errors);
  return *r.scenario;
}

sim::RobotDescription load_robot_or_exit(const std::string& program, const std::string& urdf) {
  auto r = sim::load_robot(urdf);
  if (!r.robot) fail_and_exit(program, r.errors);
  return *r.robot;
}

std::optional<behaviors::ApproachBall> load_task_flc_or_exit(const std::string& program,
                                                             const scenario::Scenario& s,
                                                             const runtime::RobotConfig& cfg) {
  if (s.task.kind == scenario::TaskSpec::Kind::kDribble)
    return load_flc_or_exit(program, s.task.dribble_flc_path);
  if (s.task.shoot_flc_path.empty()) return std::nullopt;
  if (!cfg.behavior.kick.paw)
    fail_and_exit(program,
                  {s.task.shoot_flc_path +
                   ": the scenario's Shoot FLC (task.shoot_flc) sets up the paw kick, which "
                   "the robot file has off (kick.paw = false; config/paw_kick.toml turns "
                   "it on)"});
  return load_flc_or_exit(program, s.task.shoot_flc_path, /*kicks=*/true);  // with the kicks
}

std::vector<Start> read_starts_or_exit(const std::string& program, const std::string& path,
                                       const sim::WorldSpec& world) {
  std::string text;
  if (const std::string e = core::read_text_file(path, core::kMaxDataBytes, text); !e.empty()) {
    std::cerr << program << ": " << e << "\n";
    throw CLI::RuntimeError(2);
  }
  StartsLoad load = parse_starts(text, path, world);
  for (const std::string& e : load.errors)
    std::cerr << program << ": " << e << "\n";
  if (!load.errors.empty()) throw CLI::RuntimeError(2);
  return std::move(load.starts);
}

void place_start(const Start& s, size_t index, uint64_t base_seed, scenario::Scenario& sc) {
  sc.robot = {s.x_mm / 1e3, s.y_mm / 1e3, s.heading_deg * M_PI / 180};
  sc.ball = sim::Vec3(s.ball_x_mm / 1e3, s.ball_y_mm / 1e3, 0);
  sc.ball_velocity = sim::Vec3(s.ball_vx_mm_s / 1e3, s.ball_vy_mm_s / 1e3, 0);
  sc.world.seed = base_seed + index;
}

std::string flc_path_for(const std::string& given, const scenario::Scenario& s) {
  if (!given.empty()) return given;
  return s.task.flc_path.empty() ? default_flc() : s.task.flc_path;
}

void check_scenario_or_exit(const std::string& program, const scenario::Scenario& s,
                            const std::string& source, bool distributed) {
  const std::string where = source.empty() ? "" : source + ": ";
  try {
    sim::physics_steps_per_tick(s.world.physics.step_s, gait::GaitParams{}.tick_s);
  } catch (const std::runtime_error& e) {
    fail_and_exit(program, {where + e.what()});
  }
  if (const char* why = scenario::lockstep_only_reason(s.task.kind); distributed && why)
    fail_and_exit(program, {where + "task.kind: \"" + scenario::to_string(s.task.kind) +
                            "\" runs in lockstep only (" + why + "); run it without --lcm-url"});
  if (distributed && !s.task.shoot_flc_path.empty())
    fail_and_exit(program, {where + "task.shoot_flc: the Shoot FLC runs in lockstep only "
                                    "(quadfuzz-robot has no Shoot FLC option yet); run it "
                                    "without --lcm-url"});
  if (distributed) return;
  std::vector<std::string> errors;
  for (const std::string& key : s.faults.distributed_only_keys())
    errors.push_back(where + key +
                     ": a fault of the distributed mode's bus or simulator; this run is lockstep "
                     "(run it with quadfuzz sim --lcm-url and a controller on the bus)");
  if (!errors.empty()) fail_and_exit(program, errors);
}

runtime::RobotConfig robot_config_or_exit(const std::string& program, const scenario::Scenario& s,
                                          const runtime::RobotConfig& base) {
  const runtime::RobotConfig c = scenario::controller_config(s, base);
  if (const auto errors = c.validate(); !errors.empty()) fail_and_exit(program, errors);
  return c;
}

std::unique_ptr<learning::StepEnv> make_step_env(const std::string& program,
                                                 const scenario::Scenario& sc,
                                                 const sim::RobotDescription& robot,
                                                 const runtime::RobotConfig& cfg,
                                                 const std::string& step_model) {
  auto m = learning::StepModel::load(step_model);
  if (!m.model) fail_and_exit(program, m.errors);
  learning::StepEnvParams p;
  const learning::Stance st = learning::measure_stance(sc, robot, cfg);
  p.body_height_m = st.height_m;
  p.body_pitch_rad = st.pitch_rad;
  return std::make_unique<learning::StepEnv>(sc, *m.model, cfg, p);
}

std::optional<learning::RunLock> lock_run_folder_or_exit(const std::string& program,
                                                         const std::string& dir, bool new_run) {
  std::optional<learning::RunLock> lock;
  try {
    if (new_run) std::filesystem::create_directories(dir);
    if (std::filesystem::is_directory(dir)) lock.emplace(dir);
  } catch (const std::exception& e) {
    fail_and_exit(program, {e.what()});
  }
  return lock;
}

std::unique_ptr<trials::Runner> make_runner_or_exit(const std::string& program,
                                                    const trials::RunnerOptions& options) {
  try {
    return trials::make_runner(options);
  } catch (const std::runtime_error& e) {
    fail_and_exit(program, {e.what()});
  }
}

void print_progress_bar(const learning::GenerationRow& r, double seconds_left) {
  const int width = 24;
  const int filled = r.total > 0 ? width * (r.generation + 1) / r.total : width;
  std::fprintf(stderr, "\r%-9s [%-*s] %4d/%-4d best %8.2f mean %8.2f  %5.0f s, %4.0f s left ",
               r.stage.c_str(), width, std::string(static_cast<size_t>(filled), '#').c_str(),
               r.generation + 1, r.total, r.best, r.mean, r.elapsed_s, seconds_left);
  if (r.generation + 1 >= r.total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

nlohmann::json localisation_json(const runtime::RunResult& r) {
  return {{"loc_samples", r.loc.samples},
          {"loc_median_error_mm", r.loc.median_m * 1e3},
          {"loc_p95_error_mm", r.loc.p95_m * 1e3},
          {"loc_median_heading_error_deg", r.loc.median_heading_rad * 180 / M_PI},
          {"loc_p95_heading_error_deg", r.loc.p95_heading_rad * 180 / M_PI},
          {"kidnapped_at_s", r.kidnapped_at_s},
          {"loc_recovery_s", r.loc.recovery_s}};
}

LcmBus open_lcm_or_exit(const std::string& program, const std::string& url) {
  lcm_t* bus = lcm_create(url.c_str());
  if (!bus) cannot_open_lcm_and_exit(program, url);
  return LcmBus(bus, &lcm_destroy);
}

}  // namespace quadfuzz::apps
