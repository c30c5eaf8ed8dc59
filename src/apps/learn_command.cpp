#include "learn_command.hpp"

#include <lcm/lcm.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/learning_t.hpp>
#include <sstream>

#include "cli_checks.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/run.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/trials/trials.hpp"
#include "robot_setup.hpp"
#include "setup.hpp"

namespace quadfuzz::apps {
namespace {

namespace fs = std::filesystem;
const char* const kProgram = "quadfuzz learn";
const char* const kWorkersOnlyInOde =
    "only with --env ode (the step model's trials run on --threads)";
const char* const kMpiOnlyInOde =
    "only with --env ode (the step model's trials run on this process's threads)";

// What a run needs besides its checkpoint: the files its environment came from (kept in
// DIR/command.json so that --resume rebuilds the same environment).
struct Sources {
  std::string scenario, env, step_model;
  std::string robot_config;  // empty: the defaults in code
  std::string gait;          // empty: the compiled defaults
  // The success payoff's margins given on the command line over the scenario's [payoff]
  // (negative: the scenario's): dist_margin_mm, theta_margin_deg, alpha_margin_deg.
  std::array<double, 3> margins{-1, -1, -1};
};
// Each margin: its key in [payoff] and in command.json, its option, its field.
struct Margin {
  const char* key;
  const char* option;
  double scenario::PayoffSpec::*field;
};
constexpr std::array<Margin, 3> kMargins = {
    {{"dist_margin_mm", "--dist-margin-mm", &scenario::PayoffSpec::dist_margin_mm},
     {"theta_margin_deg", "--theta-margin-deg", &scenario::PayoffSpec::theta_margin_deg},
     {"alpha_margin_deg", "--alpha-margin-deg", &scenario::PayoffSpec::alpha_margin_deg}}};

// The scenario's payoff with the command line's margins; an error if they are given for the
// paper's payoff, which has no success test to narrow.
void apply_margins(const Sources& s, scenario::Scenario& sc) {
  for (size_t i = 0; i < kMargins.size(); ++i) {
    if (s.margins[i] < 0) continue;
    if (sc.task.payoff.form != scenario::PayoffSpec::Form::kSuccess)
      fail_and_exit(kProgram, {std::string(kMargins[i].option) + ": " + s.scenario +
                               ": expected [payoff] form = \"success\" (the paper's payoff has "
                               "no success test to narrow)"});
    sc.task.payoff.*kMargins[i].field = s.margins[i];
  }
}

// A file's bytes as learning::fnv1a_hex (an unreadable file: no bytes).
std::string content_hash(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return learning::fnv1a_hex(std::string(std::istreambuf_iterator<char>(f), {}));
}

std::unique_ptr<learning::Env> make_env(const Sources& s, const scenario::Scenario& sc) {
  const sim::RobotDescription robot = load_robot_or_exit(kProgram, sc.model_path);
  runtime::RobotConfig given = load_robot_config_or_exit(kProgram, s.robot_config);
  given.motion.gait = load_gait_or_exit(kProgram, s.gait);
  const runtime::RobotConfig cfg = robot_config_or_exit(kProgram, sc, given);
  if (s.env == "ode") return std::make_unique<learning::OdeEnv>(sc, robot, cfg);
  return make_step_env(kProgram, sc, robot, cfg, s.step_model);
}

// learning_t on a bus (none if the URL is empty or cannot be opened: a warning, the run
// goes on).
class Progress {
 public:
  Progress(const std::string& url, const std::string& log, bool bar) : bar_(bar && ::isatty(2)) {
    if (!url.empty() && url != "none") {
      bus_ = lcm_create(url.c_str());
      if (!bus_)
        std::cerr << kProgram << ": cannot open LCM URL " << url << "; progress is not published\n";
    }
    if (bus_ || !log.empty()) pub_ = std::make_unique<runtime::LogPublisher>(log, bus_);
  }
  ~Progress() {
    pub_.reset();
    if (bus_) lcm_destroy(bus_);
  }
  void report(const learning::GenerationRow& r, double session_s, int session_generations) {
    learning_t m{};
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count();
    m.stage = r.stage == "structure" ? learning_t::STRUCTURE : learning_t::PARAMS;
    m.generation = r.generation;
    m.generations_total = r.total;
    m.best_fitness = r.best;
    m.mean_fitness = r.mean;
    m.elapsed_s = r.elapsed_s;
    if (pub_) pub_->publish(channels::kLearning, m);
    if (bar_) {
      const int left = r.total - r.generation - 1;
      print_progress_bar(r, session_generations > 0 ? session_s / session_generations * left : 0);
    }
  }

 private:
  bool bar_;
  lcm_t* bus_ = nullptr;
  std::unique_ptr<runtime::LogPublisher> pub_;
};

struct LearnOptions {
  std::string stages = "all", out, resume, flc = data_path("config/approach_ball.fll"),
              method = "grid", encoding = "direct", grid_starts = "field";
  Sources src{data_path("config/approach.toml"), "step", data_path("config/step_model.toml"), "",
              ""};
  std::string lcm_url = channels::kDefaultLcmUrl, log;
  learning::LearnConfig cfg;
  bool json = false, no_progress = false;
  int stop_after = -1;
  int workers = 0;  // ODE: worker processes (0: one per core; under MPI: per rank, 1)
  bool workers_given = false;
  bool mpi = false;  // ODE: the trials across the ranks of an MPI job
};

// The sources a run in `dir` was started with (DIR/command.json), checked against the files
// as they are now: the run continues only in the environment it was started in.
Sources read_command_json(const fs::path& command_path) {
  std::ifstream f(command_path);
  if (!f) fail_and_exit(kProgram, {command_path.string() + ": cannot open for reading"});
  const std::string where = command_path.string() + ": ";
  Sources src;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    src = {j.at("scenario").get<std::string>(), j.at("env").get<std::string>(),
           j.at("step_model").get<std::string>(), j.value("robot_config", std::string()),
           j.value("gait", std::string())};
    if (j.contains("payoff_margins"))
      for (size_t i = 0; i < kMargins.size(); ++i)
        src.margins[i] = j.at("payoff_margins").value(kMargins[i].key, -1.0);
    if (src.env != "step" && src.env != "ode")
      fail_and_exit(kProgram,
                    {where + "env: expected \"step\" or \"ode\", got \"" + src.env + "\""});
    if (j.at("scenario_hash").get<std::string>() != content_hash(src.scenario))
      fail_and_exit(kProgram, {where + "scenario_hash: " + src.scenario +
                               " has changed since the run started"});
    if (!src.robot_config.empty() &&
        j.at("robot_config_hash").get<std::string>() != content_hash(src.robot_config))
      fail_and_exit(kProgram, {where + "robot_config_hash: " + src.robot_config +
                               " has changed since the run started"});
    if (!src.gait.empty() && j.at("gait_hash").get<std::string>() != content_hash(src.gait))
      fail_and_exit(kProgram,
                    {where + "gait_hash: " + src.gait + " has changed since the run started"});
    if (src.env == "step" &&
        j.at("step_model_hash").get<std::string>() != content_hash(src.step_model))
      fail_and_exit(kProgram, {where + "step_model_hash: " + src.step_model +
                               " has changed since the run started"});
  } catch (const nlohmann::json::exception& e) {
    fail_and_exit(kProgram, {where + e.what()});
  }
  return src;
}

nlohmann::json command_json(const Sources& src, const std::string& flc_path) {
  const auto absolute = [](const std::string& p) {
    return p.empty() ? std::string() : fs::absolute(p).string();
  };
  nlohmann::json margins = nlohmann::json::object();
  for (size_t i = 0; i < kMargins.size(); ++i)
    if (src.margins[i] >= 0) margins[kMargins[i].key] = src.margins[i];
  nlohmann::json j = {{"scenario", absolute(src.scenario)},
                      {"scenario_hash", content_hash(src.scenario)},
                      {"env", src.env},
                      {"step_model", absolute(src.step_model)},
                      {"step_model_hash", content_hash(src.step_model)},
                      {"robot_config", absolute(src.robot_config)},
                      {"robot_config_hash",
                       src.robot_config.empty() ? std::string() : content_hash(src.robot_config)},
                      {"gait", absolute(src.gait)},
                      {"gait_hash", src.gait.empty() ? std::string() : content_hash(src.gait)},
                      {"flc", absolute(flc_path)}};
  if (!margins.empty()) j["payoff_margins"] = margins;
  return j;
}

// A new run in `dir` (command.json first: a folder with a checkpoint always has it), or the
// run in it resumed.
// Only the writer (the MPI leader; every run without MPI) checks and writes the folder.
learning::LearningRun start_or_resume(const LearnOptions& o, const std::string& dir,
                                      const Sources& src, const learning::Env& env,
                                      const scenario::Scenario& sc, bool writer) {
  try {
    if (!o.resume.empty()) {
      learning::LearningRun run =
          learning::LearningRun::resume(env, sc.task.payoff, dir, o.cfg.threads, writer);
      if (writer && !run.resume_warning().empty())
        std::cerr << kProgram << ": warning: " << run.resume_warning() << "\n";
      return run;
    }
    learning::LearnConfig cfg = o.cfg;
    cfg.stages = *learning::stages_named(o.stages);
    cfg.method = *learning::method_named(o.method);
    cfg.encoding = *learning::encoding_named(o.encoding);
    cfg.grid.field_starts = o.grid_starts == "field";
    auto fll = fuzzy::read_fll_file(o.flc);
    if (!fll.spec) fail_and_exit(kProgram, fll.errors);
    if (writer) {
      if (learning::has_checkpoint(dir))
        fail_and_exit(kProgram, {dir + ": holds a checkpoint already (continue it with "
                                       "--resume, or choose another folder)"});
      learning::write_file_atomically((fs::path(dir) / "command.json").string(),
                                      command_json(src, o.flc).dump(2) + "\n");
    }
    return learning::LearningRun::start(env, *fll.spec, sc.task.payoff, cfg, dir, writer);
  } catch (const CLI::Error&) {
    throw;  // already reported
  } catch (const std::exception& e) {
    fail_and_exit(kProgram, {e.what()});
  }
}

void report(const LearnOptions& o, const std::string& dir, const learning::Env& env,
            const learning::LearningRun& run, const trials::Runner* runner) {
  const int g95_params = learning::generations_to_fraction(run.history(), "params", 0.95);
  if (o.json) {
    std::cout << nlohmann::json{{"dir", dir},
                                {"env", env.name()},
                                {"stage", run.stage()},
                                {"done", run.done()},
                                {"generations_run", run.history().size()},
                                {"structure_wall_s", run.structure_wall_s()},
                                {"params_wall_s", run.params_wall_s()},
                                {"params_generations_to_95", g95_params},
                                {"trials_in", runner ? runner->describe()
                                              : std::string(env.name()) == "ode" ? "in process"
                                                                                 : "threads"},
                                {"selected_validation_payoff", run.selected_payoff()},
                                {"final_best",
                                 run.history().empty() ? 0.0 : run.history().back().best}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << kProgram << ": " << (run.done() ? "done" : "stopped") << " in " << dir << " ("
              << env.name() << " env): structure " << run.structure_wall_s() << " s, params "
              << run.params_wall_s() << " s"
              << (run.done() ? "; learned FLC: " + (fs::path(dir) / "learned.fll").string()
                             : std::string("; continue with --resume ") + dir)
              << "\n";
  }
}

void run_learn(const LearnOptions& o) {
  if (o.resume.empty() == o.out.empty())
    fail_and_exit(kProgram, {"give either --out DIR (a new run) or --resume DIR"});
  const std::string dir = o.resume.empty() ? o.out : o.resume;
  // ODE's trials (--env ode, or a resumed ODE run): in worker processes or across MPI ranks.
  std::unique_ptr<trials::Runner> runner;
  if (o.mpi) runner = make_runner_or_exit(kProgram, {o.workers, true});
  const bool writer = !runner || runner->leader();
  // One run per folder (the writer's): the lock is held until the program ends.
  const std::optional<learning::RunLock> lock =
      writer ? lock_run_folder_or_exit(kProgram, dir, o.resume.empty()) : std::nullopt;
  const Sources src = o.resume.empty() ? o.src : read_command_json(fs::path(dir) / "command.json");
  scenario::Scenario sc = load_scenario_or_exit(kProgram, src.scenario);
  check_scenario_or_exit(kProgram, sc, src.scenario);
  apply_margins(src, sc);
  const bool block = sc.task.kind == scenario::TaskSpec::Kind::kBlock;
  if (sc.task.kind != scenario::TaskSpec::Kind::kApproach && !block)
    fail_and_exit(kProgram, {src.scenario + ": task.kind: expected \"approach\" (learning "
                                            "learns the approach-ball FLC) or \"block\""});
  if (block && (src.env != "ode" || (o.resume.empty() && o.stages != "params")))
    fail_and_exit(kProgram, {src.scenario + ": task.kind: \"block\": its FLC's sets are learned "
                                            "in ODE only (quadfuzz learn params --env ode)"});
  const std::unique_ptr<learning::Env> env = make_env(src, sc);
  if (src.env == "ode") {
    // ODE's trials in worker processes (one world each) or across MPI ranks; a record
    // depends on its index alone, so the run's result is the same for any count.
    if (!runner && trials::worker_count(o.workers) > 1)
      runner = make_runner_or_exit(kProgram, {o.workers, false});
    if (runner)
      env->set_batch([r = runner.get()](size_t n, const learning::TrialFn& trial) {
        const std::vector<nlohmann::json> records =
            r->run(n, [&](size_t i) { return learning::trial_to_json(trial(i)); });
        std::vector<learning::TrialResult> results;
        results.reserve(records.size());
        for (const nlohmann::json& j : records)
          results.push_back(learning::trial_from_json(j));
        return results;
      });
  } else if (o.workers_given || o.mpi) {  // a resumed run in the step model
    fail_and_exit(kProgram, {o.mpi ? std::string("--mpi: ") + kMpiOnlyInOde
                                   : std::string("--workers: ") + kWorkersOnlyInOde});
  }
  learning::LearningRun run = start_or_resume(o, dir, src, *env, sc, writer);
  std::optional<Progress> progress;
  try {
    // Under MPI only the leader publishes and draws the bar.
    progress.emplace(writer ? o.lcm_url : std::string("none"), writer ? o.log : std::string(),
                     writer && !o.no_progress);
  } catch (const std::runtime_error& e) {
    fail_and_exit(kProgram, {e.what()});
  }
  auto stage_t0 = std::chrono::steady_clock::now(), generation_t0 = stage_t0;
  int generations = 0;
  std::string last_stage;
  try {
    run.run(
        [&](const learning::GenerationRow& r) {
          const auto now = std::chrono::steady_clock::now();
          if (r.stage != last_stage) {  // the time left is of this stage's generations
            generations = 0;
            last_stage = r.stage;
            stage_t0 = generation_t0;
          }
          ++generations;
          generation_t0 = now;
          progress->report(r, std::chrono::duration<double>(now - stage_t0).count(), generations);
        },
        o.stop_after);
  } catch (const std::exception& e) {
    fail_and_exit(kProgram,
                  {std::string("stopped (the last checkpoint stays in ") + dir + "): " + e.what()});
  }
  if (writer) report(o, dir, *env, run, runner.get());
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto o = std::make_shared<LearnOptions>();
  auto* cmd = app.add_subcommand(
      "learn",
      "Learn the approach-ball FLC: its rule table (structure: grid backup updating or fuzzy "
      "Q-learning), then its membership functions (params: the genetic algorithm), in the "
      "step-model or the ODE environment. A checkpoint after every generation; --resume "
      "continues a stopped run to the same result.");
  cmd->add_option("stages", o->stages, "structure | params | all")
      ->check(CLI::IsMember({"structure", "params", "all"}));
  cmd->add_option("--scenario", o->src.scenario,
                  "scenario file (TOML): field, camera noise, delay, step budget, [payoff]")
      ->check(CLI::ExistingFile);
  add_robot_config_option(*cmd, o->src.robot_config);
  add_gait_option(*cmd, o->src.gait);
  cmd->add_option("--env", o->src.env, "step (the identified step model) | ode")
      ->check(CLI::IsMember({"step", "ode"}));
  cmd->add_option("--step-model", o->src.step_model, "the step model (TOML)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--flc", o->flc,
                  "the FLC to start from (FLL; default: the hand-crafted "
                  "config/approach_ball.fll): its sets define the grid, its rules the starting "
                  "table")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "the run's folder (checkpoint, CSV, FLL files)");
  cmd->add_option("--resume", o->resume, "continue the run in this folder");
  cmd->add_option("--seed", o->cfg.seed, "the run's seed (starts, noise, exploration, GA)")
      ->check(seed_number());
  cmd->add_option("--method", o->method, "structure learning: grid | fql")
      ->check(CLI::IsMember({"grid", "fql"}));
  cmd->add_option("--starts-per-cell", o->cfg.grid.starts_per_cell, "grid: trials per command")
      ->check(number_in(1, 10000));
  cmd->add_option("--sweeps", o->cfg.grid.sweeps, "grid: passes over the cells")
      ->check(number_in(1, 100));
  cmd->add_option("--min-advantage-se", o->cfg.grid.min_advantage_se,
                  "grid: a command replaces a consequent if better by more than this many "
                  "standard errors")
      ->check(number_in(0.0, 100.0));
  cmd->add_option("--grid-starts", o->grid_starts,
                  "grid: where a cell's trials start: field (anywhere: judged by the whole "
                  "task) | cell (in states the cell dominates, the paper's)")
      ->check(CLI::IsMember({"field", "cell"}));
  cmd->add_option("--episodes", o->cfg.fql.episodes, "fql: episodes")
      ->check(number_in(1, 10'000'000));
  cmd->add_option("--fql-initial-q", o->cfg.fql.initial_q,
                  "fql: every q-value's start (above every payoff: optimistic exploration)")
      ->check(number_in(-1e6, 1e6));
  cmd->add_option("--fql-learning-rate", o->cfg.fql.learning_rate, "fql: eta")
      ->check(number_in(1e-9, 1.0));
  cmd->add_option("--fql-epsilon", o->cfg.fql.epsilon,
                  "fql: exploration at the start (decays linearly to --fql-epsilon-final)")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--fql-epsilon-final", o->cfg.fql.epsilon_final, "fql: exploration at the end")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--population", o->cfg.ga.population, "GA population")
      ->check(number_in(2, 100000));
  cmd->add_option("--generations", o->cfg.ga.generations, "GA generations")
      ->check(number_in(1, 1'000'000));
  cmd->add_option("--p-crossover", o->cfg.ga.p_crossover, "GA one-point crossover probability")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--p-mutation", o->cfg.ga.p_mutation, "GA non-uniform mutation probability")
      ->check(number_in(0.0, 1.0));
  cmd->add_option("--b", o->cfg.ga.b, "GA non-uniform mutation's b")->check(positive_number());
  cmd->add_option("--encoding", o->encoding,
                  "direct (invalid FLCs rejected, the paper's) | ordered (every genome valid)")
      ->check(CLI::IsMember({"direct", "ordered"}));
  cmd->add_flag("--elitism", o->cfg.ga.elitism, "GA: keep the best individual");
  cmd->add_option(kMargins[0].option, o->src.margins[0],
                  "the success payoff's test this much nearer than the task's (over the "
                  "scenario's [payoff] dist_margin_mm; the task's test is not changed)")
      ->check(number_in(0.0, 1e4));
  cmd->add_option(kMargins[1].option, o->src.margins[1],
                  "... its |theta| this much narrower (theta_margin_deg)")
      ->check(number_in(0.0, 90.0));
  cmd->add_option(kMargins[2].option, o->src.margins[2],
                  "... its |alpha| this much narrower (alpha_margin_deg)")
      ->check(number_in(0.0, 90.0));
  cmd->add_option("--fitness-starts", o->cfg.fitness_starts, "trials per GA fitness")
      ->check(number_in(1, 100000));
  cmd->add_flag("--fresh-fitness-starts", o->cfg.fresh_fitness_starts,
                "GA: new fitness starts every generation (default: one set for the run)");
  cmd->add_option("--validation-starts", o->cfg.validation_starts,
                  "trials of the structure stage's validation")
      ->check(number_in(1, 100000));
  cmd->add_option("--threads", o->cfg.threads, "threads (0: every core)")
      ->check(number_in(0, 1024));
  cmd->add_option("--workers", o->workers,
                  "--env ode: worker processes, one ODE world each (default 0: one per core; "
                  "under --mpi: per rank, default 1); the result is the same for any count")
      ->check(number_in(0, 1024));
  cmd->add_flag("--mpi", o->mpi,
                "--env ode: spread the trials over the ranks of an MPI job (mpirun -n N "
                "quadfuzz learn ... --mpi); the result is the same for any rank or worker count");
  cmd->add_option("--lcm-url", o->lcm_url, "publish learning_t here (none: do not)");
  cmd->add_option("--log", o->log, "also write the learning_t messages to this LCM log");
  cmd->add_option("--stop-after", o->stop_after,
                  "stop after this many generations (the run stays resumable)")
      ->check(number_in(1, 1'000'000));
  cmd->add_flag("--no-progress", o->no_progress, "no progress bar on the terminal");
  cmd->add_flag("--json", o->json, "print a JSON summary at the end");
  cmd->callback([o, cmd] {
    refuse_beside(*cmd, "--resume",
                  {"--threads", "--workers", "--mpi", "--lcm-url", "--log", "--stop-after",
                   "--no-progress", "--json"});
    o->workers_given = cmd->count("--workers") > 0;
    if (o->workers_given && o->resume.empty() && o->src.env != "ode")
      throw CLI::ValidationError("--workers", kWorkersOnlyInOde);
    if (o->mpi && o->resume.empty() && o->src.env != "ode")
      throw CLI::ValidationError("--mpi", kMpiOnlyInOde);
    run_learn(*o);
  });
}

}  // namespace quadfuzz::apps
