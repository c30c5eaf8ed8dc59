#include "learn_gait_command.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "quadfuzz/learning/gait_run.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/trials/trials.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {
namespace {

namespace fs = std::filesystem;
const char* const kLearnGaitProgram = "quadfuzz learn-gait";

struct LearnGaitOptions {
  std::string out, resume, gait, scenario = data_path("config/walk.toml"), method = "ga";
  learning::GaitLearnConfig cfg;
  trials::RunnerOptions runner;
  int stop_after = -1;
  bool json = false, no_progress = false;
};

// A generation's fitness: every gait's trials as one batch on the runner; a gait's fitness
// is the mean of its trials' (each depends on its gait and its index alone).
learning::GaitBatchFitness batch_fitness(trials::Runner& runner, const sim::RobotDescription& robot,
                                         const sim::WorldSpec& ws,
                                         const learning::GaitFitnessParams& f) {
  return [&runner, &robot, ws, f](const std::vector<gait::GaitParams>& gaits, int) {
    const size_t per = static_cast<size_t>(f.trials);
    const std::vector<nlohmann::json> records =
        runner.run(gaits.size() * per, [&](size_t i) -> nlohmann::json {
          try {
            return learning::run_gait_trial(robot, ws, gaits[i / per], f, static_cast<int>(i % per))
                .to_json();
          } catch (const std::exception& e) {
            throw std::runtime_error("gait " + std::to_string(i / per) + ", trial " +
                                     std::to_string(i % per) + ": " + e.what());
          }
        });
    std::vector<double> fitness(gaits.size(), 0.0);
    for (size_t i = 0; i < records.size(); ++i)
      fitness[i / per] += learning::GaitTrialResult::from_json(records[i]).fitness / f.trials;
    return fitness;
  };
}

learning::GaitRun start_or_resume(const LearnGaitOptions& o, const std::string& dir, bool leader) {
  try {
    if (!o.resume.empty()) {
      learning::GaitRun run = learning::GaitRun::resume(dir, leader);
      if (leader && !run.resume_warning().empty())
        std::cerr << kLearnGaitProgram << ": warning: " << run.resume_warning() << "\n";
      return run;
    }
    if (learning::has_checkpoint(dir))
      fail_and_exit(kLearnGaitProgram,
                    {dir + ": holds a checkpoint already (continue it with --resume, "
                           "or choose another folder)"});
    learning::GaitLearnConfig cfg = o.cfg;
    cfg.method = *learning::gait_method_named(o.method);
    return learning::GaitRun::start(load_gait_or_exit(kLearnGaitProgram, o.gait), cfg, dir, leader);
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::exception& e) {
    fail_and_exit(kLearnGaitProgram, {e.what()});
  }
}

void run_learn_gait(const LearnGaitOptions& o) {
  if (o.resume.empty() == o.out.empty())
    fail_and_exit(kLearnGaitProgram, {"give either --out DIR (a new run) or --resume DIR"});
  const std::string dir = o.resume.empty() ? o.out : o.resume;
  const std::unique_ptr<trials::Runner> runner = make_runner_or_exit(kLearnGaitProgram, o.runner);
  const scenario::Scenario sc = load_scenario_or_exit(kLearnGaitProgram, o.scenario);
  check_scenario_or_exit(kLearnGaitProgram, sc, o.scenario);
  const sim::RobotDescription robot = load_robot_or_exit(kLearnGaitProgram, sc.model_path);
  // One run per folder (the leader writes it): the lock is held until the program ends.
  const std::optional<learning::RunLock> lock =
      runner->leader() ? lock_run_folder_or_exit(kLearnGaitProgram, dir, o.resume.empty())
                       : std::nullopt;
  learning::GaitRun run = start_or_resume(o, dir, runner->leader());
  const bool bar = runner->leader() && !o.no_progress && ::isatty(2);
  try {
    run.run(
        batch_fitness(*runner, robot, sc.world, run.config().fitness),
        [&](const learning::GenerationRow& r) {
          // The run's mean time per generation so far (elapsed_s counts every session).
          if (bar)
            print_progress_bar(r, r.elapsed_s / (r.generation + 1) * (r.total - r.generation - 1));
        },
        o.stop_after);
  } catch (const std::exception& e) {
    fail_and_exit(kLearnGaitProgram,
                  {std::string("stopped (the last checkpoint stays in ") + dir + "): " + e.what()});
  }
  if (!runner->leader()) return;
  const std::string learned = (fs::path(dir) / "learned_gait.toml").string();
  if (o.json) {
    std::cout << nlohmann::json{{"dir", dir},
                                {"method", to_string(run.config().method)},
                                {"done", run.done()},
                                {"generations_run", run.history().size()},
                                {"best_fitness", run.best_fitness()},
                                {"learned_gait", learned},
                                {"trials_in", runner->describe()},
                                {"wall_s",
                                 run.history().empty() ? 0.0 : run.history().back().elapsed_s}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << kLearnGaitProgram << ": " << (run.done() ? "done" : "stopped") << " in " << dir
              << ": best fitness " << run.best_fitness() << "; " << learned
              << (run.done() ? "" : std::string("; continue with --resume ") + dir) << "\n";
  }
}

}  // namespace

void add_learn_gait_command(CLI::App& app) {
  auto o = std::make_shared<LearnGaitOptions>();
  auto* cmd = app.add_subcommand(
      "learn-gait",
      "Learn the trot's parameters in ODE: forward speed under MF over several trials (held or "
      "swept head, random commands before), less penalties for falls, heading drift, body tilt "
      "and servo saturation; by the GA (the paper's settings by default) or Kohl & Stone's "
      "policy gradient. A checkpoint after every generation; --resume continues a stopped run "
      "to the same result. DIR/learned_gait.toml is the best gait so far.");
  cmd->add_option("--out", o->out, "folder of a new run");
  cmd->add_option("--resume", o->resume, "continue the run in this folder")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--method", o->method, "ga | pg (policy gradient)")
      ->check(CLI::IsMember({"ga", "pg"}));
  add_gait_option(*cmd, o->gait);
  cmd->get_option("--gait")->description(
      "the gait to start from (TOML); default: the compiled defaults");
  cmd->add_option("--scenario", o->scenario, "the world (pitch, physics, model) of the trials")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", o->cfg.seed, "the optimiser's seed")->check(seed_number());
  cmd->add_option("--trial-seed", o->cfg.fitness.seed, "trial k uses seed S + k")
      ->check(seed_number());
  cmd->add_option("--trials", o->cfg.fitness.trials, "trials per gait (odd ones mixed)")
      ->check(number_in(1, 1000));
  cmd->add_option("--seconds", o->cfg.fitness.seconds, "simulated time per trial, s")
      ->check(number_in(1.0, 600.0));
  cmd->add_option("--mixed-seconds", o->cfg.fitness.mixed_s,
                  "mixed trials: random commands for this long before MF, s")
      ->check(number_in(0.0, 600.0));
  cmd->add_option("--population", o->cfg.ga.population, "GA population")
      ->check(number_in(2, 100000));
  cmd->add_option("--generations", o->cfg.ga.generations, "GA generations")
      ->check(number_in(1, 100000));
  cmd->add_option("--pc", o->cfg.ga.p_crossover, "GA crossover probability")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--pm", o->cfg.ga.p_mutation, "GA mutation probability per gene")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--b", o->cfg.ga.b, "GA non-uniform mutation's b")->check(positive_number());
  cmd->add_flag("--elitism", o->cfg.ga.elitism, "GA: the best individual survives");
  cmd->add_option("--policies", o->cfg.pg.policies, "PG: policies per iteration")
      ->check(number_in(2, 100000));
  cmd->add_option("--iterations", o->cfg.pg.iterations, "PG: iterations")
      ->check(number_in(1, 100000));
  cmd->add_option("--eps", o->cfg.pg.eps, "PG: perturbation, share of each gene's range")
      ->check(number_in(1e-9, 1.0));
  cmd->add_option("--step", o->cfg.pg.step, "PG: step length, share of the ranges")
      ->check(number_in(1e-9, 1.0));
  cmd->add_option("--workers", o->runner.workers,
                  "worker processes (default 0: one per core; under --mpi: per rank, default 1)")
      ->check(number_in(0, 1024));
  cmd->add_flag("--mpi", o->runner.mpi,
                "spread the trials over the ranks of an MPI job (mpirun -n N quadfuzz learn-gait "
                "... --mpi); the result is the same for any rank or worker count");
  cmd->add_option("--stop-after", o->stop_after,
                  "stop after this many generations (then --resume)");
  cmd->add_flag("--json", o->json, "print a JSON summary");
  cmd->add_flag("--no-progress", o->no_progress, "no progress bar on a terminal");
  cmd->callback([o, cmd] {
    refuse_beside(*cmd, "--resume",
                  {"--workers", "--mpi", "--stop-after", "--json", "--no-progress"});
    run_learn_gait(*o);
  });
}

}  // namespace quadfuzz::apps
