#include "eval_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_checks.hpp"
#include "csv.hpp"
#include "quadfuzz/learning/diagnosis.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/parallel.hpp"
#include "quadfuzz/learning/payoff.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/trials/trials.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {
namespace {

struct EvalOptions {
  std::string scenario, flc, starts, robot_config, gait,
      env = "ode", step_model = data_path("config/step_model.toml");
  uint64_t seed = 1;
  bool seed_given = false;
  bool json = false;
  int workers = 0;  // 0: one per core
  bool mpi = false;
};

// A step-model trial in the lockstep runner's terms (what the records and the taxonomy read).
runtime::RunResult as_run_result(const learning::TrialResult& t, const scenario::Scenario& sc) {
  runtime::RunResult r;
  r.success = t.success;
  r.arrived = t.arrived;
  r.fell = t.fell;
  r.last_record.state = t.final_state;
  r.start.ball = sc.ball;
  r.steps = t.steps;
  r.sim_time_s = t.sim_time_s;
  r.final = {t.final_dist_m, t.final_theta_rad, t.final_alpha_rad};
  r.end.body.translation() = Eigen::Vector3d(t.final_x_m, t.final_y_m, 0);
  r.end.heading_rad = t.final_heading_rad;
  r.end.ball = sim::Vec3(t.final_ball_x_m, t.final_ball_y_m, 0);
  return r;
}

// The failure taxonomy of one run; with `detailed` (ODE: the per-step samples say why) its
// counters too.
nlohmann::json diagnosis_json(const learning::Diagnosis& d, behaviors::State final_state,
                              bool detailed) {
  nlohmann::json why = {{"class", learning::to_string(d.run_class)}};
  if (!detailed) return why;
  nlohmann::json in_state, commands;
  for (int k = 0; k < behaviors::kNumStates; ++k)
    in_state[behaviors::to_string(static_cast<behaviors::State>(k))] =
        d.steps_in_state[static_cast<size_t>(k)];
  for (int c = 0; c < gait::kNumStepCommands; ++c)
    commands[gait::to_string(static_cast<gait::StepCommand>(c))] =
        d.commands[static_cast<size_t>(c)];
  why.update({{"final_state", behaviors::to_string(final_state)},
              {"steps_in_state", in_state},
              {"transitions", d.transitions},
              {"ball_lost", d.ball_lost},
              {"ball_moved_mm", d.ball_moved_m * 1e3},
              {"pushed_mm", d.pushed_m * 1e3},
              {"reversals", d.reversals},
              {"lost_at_mm", d.lost_at_m < 0 ? -1.0 : d.lost_at_m * 1e3},
              {"steps_in_success", d.steps_in_success},
              {"passed_success", d.passed_success},
              {"closest_mm", d.closest_m * 1e3},
              {"commands", commands}});
  return why;
}

nlohmann::json run_record(size_t i, const scenario::Scenario& sc, const runtime::RunResult& r,
                          double payoff, uint64_t solver_messages, nlohmann::json why) {
  nlohmann::json record = {{"start", i + 1},
                           {"seed", sc.world.seed},
                           {"success", r.success},
                           {"payoff", payoff},
                           {"scored", r.scored},
                           {"arrived", r.arrived},
                           {"fell", r.fell},
                           {"steps", r.steps},
                           {"sim_time_s", r.sim_time_s},
                           {"final_dist_mm", r.final.dist_m * 1e3},
                           {"final_theta_deg", r.final.theta_rad * 180 / M_PI},
                           {"final_alpha_deg", r.final.alpha_rad * 180 / M_PI},
                           {"final_x_mm", r.end.body.translation().x() * 1e3},
                           {"final_y_mm", r.end.body.translation().y() * 1e3},
                           {"final_heading_deg", r.end.heading_rad * 180 / M_PI},
                           {"final_ball_x_mm", r.end.ball.x() * 1e3},
                           {"final_ball_y_mm", r.end.ball.y() * 1e3},
                           {"wall_time_s", r.wall_time_s},
                           {"solver_messages", solver_messages},
                           {"diagnosis", std::move(why)}};
  record.update(localisation_json(r));
  if (sc.task.kind == scenario::TaskSpec::Kind::kDribble ||
      sc.task.kind == scenario::TaskSpec::Kind::kPass)  // "arrived": the ball got there
    record["ball_to_target_min_mm"] = r.ball_to_target_min_m * 1e3;
  if (sc.task.kind == scenario::TaskSpec::Kind::kBlock)  // "arrived": the shot is over
    record["conceded"] = r.conceded;
  if (sc.task.kind == scenario::TaskSpec::Kind::kAttack ||
      sc.task.kind == scenario::TaskSpec::Kind::kPass)  // no referee: the run ends there
    record["out_of_play"] = r.out_of_play;
  if (sc.task.kind == scenario::TaskSpec::Kind::kIntercept)  // "arrived": met the ball
    record["ball_to_robot_min_mm"] = r.ball_to_robot_min_m * 1e3;
  return record;
}

// The aggregate of the records, and the classes as one line for the summary.
nlohmann::json aggregate(const std::vector<nlohmann::json>& records, const trials::Runner& runner,
                         std::string& class_line) {
  double payoff_sum = 0, n_ok = 0, steps = 0, dist = 0, theta = 0, alpha = 0, wall = 0;
  int falls = 0, scored = 0;
  uint64_t solver_messages = 0;
  nlohmann::json by_class;  // every class, in the taxonomy's order
  for (int c = 0; c < learning::kNumRunClasses; ++c)
    by_class[learning::to_string(static_cast<learning::RunClass>(c))] = 0;
  for (const nlohmann::json& run : records) {
    payoff_sum += run["payoff"].get<double>();
    n_ok += run["success"].get<bool>();
    steps += run["steps"].get<int>();
    dist += run["final_dist_mm"].get<double>();
    theta += std::fabs(run["final_theta_deg"].get<double>());
    alpha += std::fabs(run["final_alpha_deg"].get<double>());
    falls += run["fell"].get<bool>();
    scored += run["scored"].get<bool>();
    wall += run["wall_time_s"].get<double>();
    solver_messages += run["solver_messages"].get<uint64_t>();
    nlohmann::json& count = by_class[run["diagnosis"]["class"].get<std::string>()];
    count = count.get<int>() + 1;
  }
  const double n = static_cast<double>(records.size());
  // Localisation over the runs that have it (ODE): the median of the runs' medians; after a
  // kidnap, how many found themselves within 10 s.
  std::vector<double> loc_med, loc_heading_med;
  int kidnaps = 0, recovered_10s = 0;
  for (const nlohmann::json& run : records) {
    if (run.value("loc_samples", 0) > 0) {
      loc_med.push_back(run["loc_median_error_mm"].get<double>());
      loc_heading_med.push_back(run["loc_median_heading_error_deg"].get<double>());
    }
    if (run.value("kidnapped_at_s", -1.0) >= 0) {
      ++kidnaps;
      const double rec = run["loc_recovery_s"].get<double>();
      recovered_10s += rec >= 0 && rec <= 10;
    }
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t k = v.size() / 2;
    return v.size() % 2 ? v[k] : (v[k - 1] + v[k]) / 2;
  };
  class_line.clear();
  for (int c = 0; c < learning::kNumRunClasses; ++c) {
    const char* name = learning::to_string(static_cast<learning::RunClass>(c));
    if (const int k = by_class[name].get<int>(); k > 0)
      class_line += std::string(class_line.empty() ? "" : ", ") + name + " " + std::to_string(k);
  }
  return {{"starts", records.size()},
          {"success_rate", n_ok / n},
          {"mean_steps", steps / n},
          {"mean_final_dist_mm", dist / n},
          {"mean_final_theta_deg", theta / n},
          {"mean_final_alpha_deg", alpha / n},
          {"mean_payoff", payoff_sum / n},
          {"falls", falls},
          {"scored", scored},
          {"classes", by_class},
          {"loc_runs", loc_med.size()},
          {"loc_median_error_mm", median(loc_med)},
          {"loc_median_heading_error_deg", median(loc_heading_med)},
          {"kidnaps", kidnaps},
          {"kidnaps_recovered_10s", recovered_10s},
          {"solver_messages", solver_messages},
          {"workers", runner.parallelism()},
          {"trials_in", runner.describe()},
          {"wall_time_s", wall}};
}

void run_eval(const EvalOptions& o) {
  const char* const program = "quadfuzz eval";
  const std::unique_ptr<trials::Runner> runner = make_runner_or_exit(program, {o.workers, o.mpi});
  const scenario::Scenario base = load_scenario_or_exit(program, o.scenario);
  const std::vector<Start> starts = read_starts_or_exit(program, o.starts, base.world);
  check_scenario_or_exit(program, base, o.scenario);
  const sim::RobotDescription robot = load_robot_or_exit(program, base.model_path);
  const std::string flc_path = flc_path_for(o.flc, base);
  const behaviors::ApproachBall flc = load_flc_or_exit(program, flc_path);
  runtime::RobotConfig given = load_robot_config_or_exit(program, o.robot_config);
  given.motion.gait = load_gait_or_exit(program, o.gait);
  const runtime::RobotConfig cfg = robot_config_or_exit(program, base, given);
  const auto task_flc = load_task_flc_or_exit(program, base, cfg);
  const uint64_t seed0 = o.seed_given ? o.seed : base.world.seed;
  std::unique_ptr<learning::StepEnv> step_env;
  if (o.env == "step" && (base.task.kind == scenario::TaskSpec::Kind::kBlock ||
                          base.task.kind == scenario::TaskSpec::Kind::kIntercept))
    fail_and_exit(program, {o.scenario + ": task kind \"" + scenario::to_string(base.task.kind) +
                            "\": --env step has no rolling ball (its step model carries "
                            "none); use ode"});
  if (o.env == "step" && base.task.kind == scenario::TaskSpec::Kind::kDribble)
    fail_and_exit(program, {o.scenario + ": task kind \"dribble\": --env step has no dribble "
                                         "(its step model carries no ball at the chin); use ode"});
  if (o.env == "step") step_env = make_step_env(program, base, robot, cfg, o.step_model);
  // One start's run as its JSON record; depends on i alone (its start and seed), so the
  // records are the same whatever the number of worker processes.
  auto run_one = [&](size_t i) -> nlohmann::json {
    const uint64_t solver_before = sim::World::solver_messages();
    scenario::Scenario sc = base;
    place_start(starts[i], i, seed0, sc);
    runtime::RunResult r;
    learning::TrialResult trial;
    if (step_env) {
      const auto t0 = std::chrono::steady_clock::now();
      trial = step_env->run(
          flc, {sc.robot.x_m, sc.robot.y_m, sc.robot.heading_rad, sc.ball.x(), sc.ball.y()},
          sc.world.seed);
      r = as_run_result(trial, sc);
      r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } else {
      try {
        runtime::RunOptions opt;
        opt.record_samples = true;  // the payoff's s at every step
        opt.task_flc = task_flc ? &*task_flc : nullptr;
        r = runtime::run_lockstep(sc, robot, cfg, flc, opt);
        trial = learning::trial_result(r, sc);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("start " + std::to_string(i + 1) + ": " + e.what());
      }
    }
    return run_record(i, sc, r, learning::payoff(base.task.payoff, trial.outcome),
                      sim::World::solver_messages() - solver_before,
                      diagnosis_json(learning::diagnose(r, sc), trial.final_state, !step_env));
  };
  std::vector<nlohmann::json> records;
  try {
    records = runner->run(starts.size(), run_one);
  } catch (const std::runtime_error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    throw CLI::RuntimeError(3);
  }
  std::string class_line;
  const nlohmann::json agg = aggregate(records, *runner, class_line);
  if (!runner->leader()) return;  // under MPI the leader reports
  if (o.json) {
    std::cout << nlohmann::json{{"scenario", base.name},
                                {"env", o.env},
                                {"task", scenario::to_string(base.task.kind)},
                                {"flc", flc_path},
                                {"payoff_form", scenario::to_string(base.task.payoff.form)},
                                {"runs", records},
                                {"aggregate", agg}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << program << ": " << base.name << " (" << o.env << ") with " << flc_path
              << ": success " << agg["success_rate"].get<double>() * 100 << " % of "
              << starts.size() << " starts, mean steps " << agg["mean_steps"].get<double>()
              << ", mean final distance " << agg["mean_final_dist_mm"].get<double>()
              << " mm, |theta| " << agg["mean_final_theta_deg"].get<double>() << " deg, |alpha| "
              << agg["mean_final_alpha_deg"].get<double>() << " deg, " << agg["falls"].get<int>()
              << " falls, mean payoff " << agg["mean_payoff"].get<double>()
              << "; runs by class: " << class_line << "\n";
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Run a scenario (lockstep, ODE) from every row of a starts file and report per-start and "
      "aggregate results. Starts in the field frame (origin at the centre spot, +x toward the "
      "opponent goal, +y left), mm and degrees. Run i uses seed N + i.");
  cmd->add_option("--scenario", o->scenario, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--flc", o->flc, "approach-ball FLC (FLL); default: the scenario's");
  add_robot_config_option(*cmd, o->robot_config);
  add_gait_option(*cmd, o->gait);
  cmd->add_option("--starts", o->starts, "CSV: x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm")
      ->required();
  auto* seed_opt = cmd->add_option("--seed", o->seed, "base seed (default: the scenario's)")
                       ->check(seed_number());
  cmd->add_option("--env", o->env,
                  "ode (the lockstep simulation) | step (the learners' step-model environment: "
                  "the same behaviours, camera and delay, the body moved by the step model)")
      ->check(CLI::IsMember({"ode", "step"}));
  cmd->add_option("--step-model", o->step_model, "the step model for --env step (TOML)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json, "print JSON (otherwise a summary line)");
  cmd->add_option(
         "--workers", o->workers,
         "worker processes (one ODE world each; default 0: one per core); the results are the "
         "same for any count")
      ->check(number_in(0, 1024));
  cmd->add_flag("--mpi", o->mpi,
                "run the starts across the ranks of an MPI job (mpirun -n N quadfuzz eval ... "
                "--mpi; --workers then counts worker processes per rank, default 1); the "
                "results are the same for any rank count");
  cmd->callback([o, seed_opt] {
    o->seed_given = seed_opt->count() > 0;
    run_eval(*o);
  });
}

}  // namespace quadfuzz::apps
