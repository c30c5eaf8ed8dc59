#include "identify_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/learning/identify.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {

void add_identify_command(CLI::App& app) {
  struct Options {
    std::string scenario = data_path("config/walk.toml"), out, gait;
    learning::IdentifyOptions id;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "identify",
      "Identify the step model in ODE: random one-step commands, one per gait cycle, from the "
      "scenario's start; per command and preceding command the mean and covariance of a "
      "step's displacement (dx, dy in m, dtheta in rad, body frame at the step's start).");
  cmd->add_option("--scenario", o->scenario, "scenario file (TOML): pitch, physics, start")
      ->check(CLI::ExistingFile);
  cmd->add_option("--steps", o->id.steps, "steps to record")->check(number_in(1, 10'000'000));
  cmd->add_option("--steps-per-run", o->id.steps_per_run, "back to the start after this many")
      ->check(number_in(1, 100'000));
  cmd->add_option("--seed", o->id.seed, "seed of the command sequence and the physics")
      ->check(seed_number());
  cmd->add_option("--order", o->id.order,
                  "1: per (previous, command) pair | 2: also per (before, previous, command) "
                  "triple (the steps after two commands; needs about 10x the steps)")
      ->check(CLI::IsMember({1, 2}));
  add_gait_option(*cmd, o->gait);
  cmd->add_option("--out", o->out, "write the model here (TOML; default: stdout)");
  cmd->add_flag(
      "--json", o->json,
      "print a JSON summary (per-command means, mm and deg; the odometries' error a step)");
  cmd->callback([o] {
    const scenario::Scenario sc = load_scenario_or_exit("quadfuzz identify", o->scenario);
    check_scenario_or_exit("quadfuzz identify", sc, o->scenario);
    const sim::RobotDescription robot = load_robot_or_exit("quadfuzz identify", sc.model_path);
    o->id.gait = load_gait_or_exit("quadfuzz identify", o->gait);
    if (const auto e = gait::WalkEngine::check(gait::RobotModel{}, o->id.gait); !e.empty())
      fail_and_exit("quadfuzz identify", e);
    const learning::IdentifyResult r = learning::identify(sc, robot, o->id);
    const std::string toml =
        "# written by: quadfuzz identify --scenario " +
        std::filesystem::path(o->scenario).filename().string() + " --steps " +
        std::to_string(o->id.steps) + " --steps-per-run " + std::to_string(o->id.steps_per_run) +
        " --seed " + std::to_string(o->id.seed) +
        (o->id.order == 2 ? std::string(" --order 2") : std::string()) +
        (o->gait.empty() ? std::string()
                         : " --gait " + std::filesystem::path(o->gait).filename().string()) +
        " (" + std::to_string(r.falls) + " falls)\n" + r.model.to_toml();
    if (o->out.empty()) {
      if (!o->json) std::cout << toml;
    } else {
      try {  // written whole, then renamed: a reader never sees half a model
        learning::write_file_atomically(o->out, toml);
      } catch (const std::runtime_error& e) {
        std::cerr << "quadfuzz identify: " << e.what() << "\n";
        std::exit(2);
      }
    }
    if (o->json) {
      nlohmann::json per = nlohmann::json::object();
      for (int c = 0; c < gait::kNumStepCommands; ++c) {
        const auto cmdc = static_cast<gait::StepCommand>(c);
        const learning::StepStats s = r.model.command(cmdc);
        per[gait::to_string(cmdc)] = {{"count", s.count},
                                      {"dx_mm", s.mean(0) * 1e3},
                                      {"dy_mm", s.mean(1) * 1e3},
                                      {"dtheta_deg", s.mean(2) * 180 / M_PI},
                                      {"sd_dx_mm", std::sqrt(s.cov(0, 0)) * 1e3},
                                      {"sd_dy_mm", std::sqrt(s.cov(1, 1)) * 1e3},
                                      {"sd_dtheta_deg", std::sqrt(s.cov(2, 2)) * 180 / M_PI}};
      }
      const auto fit = [](const learning::OdometryFit& f) {
        nlohmann::json rows = nlohmann::json::array();
        for (int i = 0; i < 3; ++i)
          rows.push_back({f.matrix(i, 0), f.matrix(i, 1), f.matrix(i, 2)});
        const auto rms = [](const Eigen::Vector3d& v) {
          return nlohmann::json{
              {"dx_mm", v(0) * 1e3}, {"dy_mm", v(1) * 1e3}, {"dtheta_deg", v(2) * 180 / M_PI}};
        };
        return nlohmann::json{{"steps", f.steps},
                              {"rms_error", rms(f.rms_raw)},
                              {"scale_matrix", rows},
                              {"rms_error_scaled", rms(f.rms_fitted)}};
      };
      const nlohmann::json odometry{{"stance", fit(r.stance_odometry)},
                                    {"commanded", fit(r.commanded_odometry)}};
      std::cout << nlohmann::json{{"steps", r.model.total()},
                                  {"falls", r.falls},
                                  {"runs", r.runs},
                                  {"sim_time_s", r.sim_time_s},
                                  {"wall_time_s", r.wall_time_s},
                                  {"out", o->out},
                                  {"per_command", per},
                                  {"odometry", odometry}}
                       .dump(2)
                << "\n";
    }
  });
}

}  // namespace quadfuzz::apps
