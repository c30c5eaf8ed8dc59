// The learning run: a run killed after any generation and resumed ends where the
// uninterrupted run ends; the thread count does not change a result; a corrupt checkpoint
// is refused with its name and the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/run.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/trials/trials.hpp"

namespace quadfuzz::learning {
namespace {

namespace fs = std::filesystem;

struct RunRig {
  scenario::Scenario scenario;
  std::unique_ptr<StepEnv> env;
  fuzzy::FlcSpec hand;
};

RunRig run_rig() {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/approach.toml", "");
  EXPECT_TRUE(s.scenario);
  auto m = StepModel::load(QF_SOURCE_DIR "/config/step_model.toml");
  EXPECT_TRUE(m.model);
  auto fll = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");
  EXPECT_TRUE(fll.spec);
  return {*s.scenario,
          std::make_unique<StepEnv>(*s.scenario, *m.model, scenario::controller_config(*s.scenario),
                                    StepEnvParams{}),
          *fll.spec};
}

// A small two-stage run: 27 cells of one start per command, then 5 generations of 6.
LearnConfig small(int threads) {
  LearnConfig c;
  c.grid.starts_per_cell = 1;
  c.grid.sweeps = 1;
  c.ga.population = 6;
  c.ga.generations = 5;
  c.fitness_starts = 2;
  c.validation_starts = 3;
  c.seed = 11;
  c.threads = threads;
  return c;
}

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("quadfuzz_run_" + name);
  fs::remove_all(d);
  return d.string();
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The history without wall times (they differ between runs).
std::vector<std::tuple<std::string, int, double, double, int>> rows(const LearningRun& r) {
  std::vector<std::tuple<std::string, int, double, double, int>> out;
  for (const GenerationRow& g : r.history())
    out.emplace_back(g.stage, g.generation, g.best, g.mean, g.rejected);
  return out;
}

TEST(LearningRun, AResumedRunEndsWhereTheUninterruptedOneEnds) {
  const RunRig g = run_rig();
  const std::string whole = fresh_dir("whole");
  LearningRun a = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, small(2), whole);
  a.run(nullptr);
  ASSERT_TRUE(a.done());
  ASSERT_EQ(a.history().size(), 27u + 5u);
  EXPECT_TRUE(fs::exists(fs::path(whole) / "structure.fll"));
  EXPECT_TRUE(fs::exists(fs::path(whole) / "learned.fll"));
  EXPECT_TRUE(fs::exists(fs::path(whole) / "fitness.csv"));
  // Killed after 10 generations (in the structure stage), again after 29 (in the GA).
  const std::string cut = fresh_dir("cut");
  {
    LearningRun b = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, small(2), cut);
    b.run(nullptr, 10);
    EXPECT_FALSE(b.done());
  }
  {
    LearningRun b = LearningRun::resume(*g.env, g.scenario.task.payoff, cut);
    EXPECT_EQ(b.stage(), "structure");
    b.run(nullptr, 19);
    EXPECT_EQ(b.stage(), "params");
  }
  LearningRun c = LearningRun::resume(*g.env, g.scenario.task.payoff, cut, 1);
  c.run(nullptr);
  ASSERT_TRUE(c.done());
  EXPECT_EQ(rows(a), rows(c));
  EXPECT_EQ(read(whole + "/learned.fll"), read(cut + "/learned.fll"));
  EXPECT_EQ(read(whole + "/structure.fll"), read(cut + "/structure.fll"));
  EXPECT_EQ(fuzzy::write_fll(a.current()), fuzzy::write_fll(c.current()));
  // The learned FLC is a valid FLC that differs from the start.
  EXPECT_TRUE(fuzzy::validate(a.current()).empty());
  EXPECT_NE(a.current(), g.hand);
}

TEST(LearningRun, TheThreadCountDoesNotChangeTheResult) {
  const RunRig g = run_rig();
  LearnConfig c = small(1);
  c.stages = LearnConfig::Stages::kParams;
  const std::string d1 = fresh_dir("t1"), d3 = fresh_dir("t3");
  LearningRun a = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, d1);
  c.threads = 3;
  LearningRun b = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, d3);
  a.run(nullptr);
  b.run(nullptr);
  EXPECT_EQ(rows(a), rows(b));
  EXPECT_EQ(fuzzy::write_fll(a.current()), fuzzy::write_fll(b.current()));
}

TEST(LearningRun, AStartedFolderIsNotOverwrittenAndABadCheckpointIsNamed) {
  const RunRig g = run_rig();
  const std::string d = fresh_dir("bad");
  LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, small(1), d);
  EXPECT_THROW(LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, small(1), d),
               std::runtime_error);
  const std::string path = d + "/checkpoint.json";
  std::string text = read(path);
  const std::vector<std::pair<std::string, std::string>> corruptions = {
      {"{", "checkpoint.json: not a checkpoint"},
      {text.substr(0, text.size() / 2), "checkpoint.json: not a checkpoint"},
      {R"({"version": 7})", "checkpoint.json: not a checkpoint (no checksum)"},
      {signed_checkpoint(nlohmann::json{{"version", 7}}).dump(), "version: expected 1"},
  };
  for (const auto& [bad, expected] : corruptions) {
    std::ofstream(path) << bad;
    try {
      LearningRun::resume(*g.env, g.scenario.task.payoff, d);
      ADD_FAILURE() << "accepted: " << bad.substr(0, 40);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

// A checkpoint damaged after it was written -- one digit of the GA's RNG state flipped, the
// file cut short, a history row dropped: valid JSON each but the first -- fails its checksum;
// the resume names it, takes the previous checkpoint and ends where the uninterrupted run
// ends. With both damaged, both are named and nothing runs. A missing structure.fll is
// written again.
TEST(LearningRun, ADamagedCheckpointIsNamedAndThePreviousOneUsed) {
  const RunRig g = run_rig();
  LearnConfig c = small(1);
  c.stages = LearnConfig::Stages::kParams;
  const std::string whole = fresh_dir("damaged_whole");
  LearningRun a = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, whole);
  a.run(nullptr);
  ASSERT_TRUE(a.done());
  const std::string d = fresh_dir("damaged");
  const std::string path = d + "/checkpoint.json", prev = d + "/checkpoint.prev.json";
  auto damaged = [&](const std::function<std::string(std::string)>& damage) {
    fs::remove_all(d);
    LearningRun b = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, d);
    b.run(nullptr, 2);
    ASSERT_TRUE(fs::exists(prev));
    const std::string text = read(path);
    std::ofstream(path, std::ios::trunc) << damage(text);
    LearningRun r = LearningRun::resume(*g.env, g.scenario.task.payoff, d);
    EXPECT_NE(r.resume_warning().find(path), std::string::npos) << r.resume_warning();
    EXPECT_NE(r.resume_warning().find("using the previous checkpoint, " + prev), std::string::npos)
        << r.resume_warning();
    EXPECT_EQ(r.history().size(), 1u);  // the previous one: after the first generation
    r.run(nullptr);
    ASSERT_TRUE(r.done());
    EXPECT_EQ(rows(a), rows(r));
    EXPECT_EQ(read(whole + "/learned.fll"), read(d + "/learned.fll"));
  };
  damaged([](std::string t) {  // a digit of the RNG state
    const size_t at = t.find_first_of("0123456789", t.find("\"rng\""));
    t[at] = t[at] == '1' ? '2' : '1';
    return t;
  });
  damaged([](std::string t) { return t.substr(0, t.size() * 2 / 3); });
  damaged([](std::string t) {  // the last history row, as a hand edit would drop it
    nlohmann::json j = nlohmann::json::parse(t);
    j["history"].erase(j["history"].size() - 1);
    return j.dump(1);
  });
  // Both damaged: both named.
  std::ofstream(path, std::ios::trunc) << "{";
  std::ofstream(prev, std::ios::trunc) << "{}";
  try {
    LearningRun::resume(*g.env, g.scenario.task.payoff, d);
    ADD_FAILURE() << "resumed from two damaged checkpoints";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": not a checkpoint (truncated or not JSON"), std::string::npos)
        << what;
    EXPECT_NE(what.find(prev + ": not a checkpoint (no checksum)"), std::string::npos) << what;
  }
  // A resume writes the files the checkpoint implies again.
  fs::remove(whole + "/learned.fll");
  LearningRun::resume(*g.env, g.scenario.task.payoff, whole);
  EXPECT_TRUE(fs::exists(whole + "/learned.fll"));
}

// One run per folder: a second lock on it is refused, naming the holder; the lock goes with
// its holder.
TEST(RunLock, ASecondRunIntoOneFolderIsRefused) {
  const std::string d = fresh_dir("locked");
  fs::create_directories(d);
  {
    RunLock first(d);
    try {
      RunLock second(d);
      ADD_FAILURE() << "two locks on one folder";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(d + ": another run is using this folder (pid " +
                                           std::to_string(::getpid())),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(RunLock again(d));
}

// Every learner runs on either environment: the same run, tiny, in ODE (one trial at a
// time: OdeEnv is not thread-safe, so the run uses one thread whatever it is given).
// A checkpoint edited into something this code never writes is refused with its name and
// the field, before anything runs.
TEST(LearningRun, AnInconsistentCheckpointIsRefused) {
  const RunRig g = run_rig();
  const std::string d = fresh_dir("inconsistent");
  LearnConfig c = small(1);
  c.stages = LearnConfig::Stages::kParams;
  LearningRun a = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, d);
  a.run(nullptr, 2);
  const std::string path = d + "/checkpoint.json";
  const nlohmann::json good = nlohmann::json::parse(read(path));
  auto refused = [&](const nlohmann::json& bad, const PayoffParams& payoff,
                     const std::string& expected) {
    std::ofstream(path) << signed_checkpoint(bad).dump();  // an edit made to pass the checksum
    try {
      LearningRun::resume(*g.env, payoff, d);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  nlohmann::json bad = good;
  bad["stage"] = "done";  // the GA has run 2 of 5 generations
  refused(bad, g.scenario.task.payoff, "does not fit stage \"done\"");
  bad = good;
  bad["ga"]["generation"] = c.ga.generations;
  bad["stage"] = "done";  // done, but no result
  refused(bad, g.scenario.task.payoff, "result_fll");
  bad = good;
  std::swap(bad["ga"]["population"][0][0], bad["ga"]["population"][0][3]);  // d before a
  refused(bad, g.scenario.task.payoff, "GA state: individual 0 is not a valid FLC");
  bad = good;
  bad["ga"]["rng"] = "twelve";
  refused(bad, g.scenario.task.payoff, "rng");
  bad = good;
  bad["config"]["encoding"] = "gray";
  refused(bad, g.scenario.task.payoff, "config");
  PayoffParams other = g.scenario.task.payoff;
  other.w5 += 1;
  refused(good, other, "payoff");
  std::ofstream(path) << good.dump();
  LearningRun b = LearningRun::resume(*g.env, g.scenario.task.payoff, d);
  b.run(nullptr);
  EXPECT_TRUE(b.done());
}

// Fuzzy Q-learning as the structure stage: stopped after a batch and resumed, it ends where
// the uninterrupted run ends.
TEST(LearningRun, AResumedFuzzyQRunEndsWhereTheUninterruptedOneEnds) {
  const RunRig g = run_rig();
  LearnConfig c = small(2);
  c.stages = LearnConfig::Stages::kStructure;
  c.method = LearnConfig::Method::kFuzzyQ;
  c.fql.episodes = 60;
  c.fql.batch = 20;
  const std::string whole = fresh_dir("fql_whole"), cut = fresh_dir("fql_cut");
  LearningRun a = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, whole);
  a.run(nullptr);
  ASSERT_TRUE(a.done());
  ASSERT_EQ(a.history().size(), 3u);
  {
    LearningRun b = LearningRun::start(*g.env, g.hand, g.scenario.task.payoff, c, cut);
    b.run(nullptr, 1);
  }
  LearningRun b = LearningRun::resume(*g.env, g.scenario.task.payoff, cut);
  b.run(nullptr);
  EXPECT_EQ(rows(a), rows(b));
  EXPECT_EQ(read(whole + "/structure.fll"), read(cut + "/structure.fll"));
}

// Grid backup in the step model: the same table for 1 and 3 threads (each trial's noise
// comes from its own seed, whatever thread runs it).
TEST(GridBackup, InTheStepModelTheThreadCountDoesNotChangeTheTable) {
  const RunRig g = run_rig();
  GridBackupParams one, three;
  one.starts_per_cell = three.starts_per_cell = 3;
  one.threads = 1;
  three.threads = 3;
  GridBackup a(*g.env, g.hand, g.scenario.task.payoff, one);
  GridBackup b(*g.env, g.hand, g.scenario.task.payoff, three);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.state().q, b.state().q);
  EXPECT_EQ(a.state().consequents, b.state().consequents);
}

TEST(LearningRun, RunsInTheOdeEnvironmentToo) {
  const RunRig g = run_rig();
  auto robot = sim::load_robot(g.scenario.model_path);
  ASSERT_TRUE(robot.robot);
  scenario::Scenario sc = g.scenario;
  sc.task.max_steps = 12;
  const OdeEnv ode(sc, *robot.robot, scenario::controller_config(sc));
  LearnConfig c;
  c.stages = LearnConfig::Stages::kParams;
  c.ga.population = 2;
  c.ga.generations = 1;
  c.fitness_starts = 1;
  c.validation_starts = 1;
  c.threads = 4;
  LearningRun r = LearningRun::start(ode, g.hand, sc.task.payoff, c, fresh_dir("ode"));
  r.run(nullptr);
  ASSERT_TRUE(r.done());
  ASSERT_EQ(r.history().size(), 1u);
  EXPECT_TRUE(std::isfinite(r.history()[0].best));
  EXPECT_GT(r.history()[0].best, 0);
  EXPECT_TRUE(fuzzy::validate(r.current()).empty());
}

// The ODE environment's trials in two worker processes, as `quadfuzz learn --env ode
// --workers 2` runs them: the same generations and the same learned FLC as in this process.
TEST(LearningRun, OdeTrialsInWorkerProcessesEndAsInThisProcess) {
  const RunRig g = run_rig();
  auto robot = sim::load_robot(g.scenario.model_path);
  ASSERT_TRUE(robot.robot);
  scenario::Scenario sc = g.scenario;
  sc.task.max_steps = 4;
  LearnConfig c;
  c.stages = LearnConfig::Stages::kParams;
  c.ga.population = 2;
  c.ga.generations = 1;
  c.fitness_starts = 2;
  c.validation_starts = 1;
  c.seed = 5;
  struct Ran {
    std::vector<GenerationRow> history;
    std::string fll;
    std::vector<double> pay;  // the hand FLC from three starts, in start order
    size_t batches = 0, trials = 0;
  };
  auto learn = [&](bool in_workers, const std::string& dir) {
    OdeEnv ode(sc, *robot.robot, scenario::controller_config(sc));
    Ran ran;
    if (in_workers)
      ode.set_batch([&ran](size_t n, const TrialFn& trial) {
        ++ran.batches;
        ran.trials += n;
        std::vector<TrialResult> r;
        for (const nlohmann::json& j :
             trials::run_in_workers(n, 2, [&](size_t i) { return trial_to_json(trial(i)); }))
          r.push_back(trial_from_json(j));
        return r;
      });
    LearningRun r = LearningRun::start(ode, g.hand, sc.task.payoff, c, fresh_dir(dir));
    r.run(nullptr);
    EXPECT_TRUE(r.done());
    ran.history = r.history();
    ran.fll = fuzzy::write_fll(r.current());
    ran.pay =
        payoffs(ode, {approach_of(g.hand)}, random_trials(sc.world.field, 3, 7), sc.task.payoff, 1);
    return ran;
  };
  const Ran here = learn(false, "ode_here");
  const Ran workers = learn(true, "ode_workers");
  // The generation (2 FLCs x 2 starts), the pick (the population, the best so far and the
  // start on the validation start) and the three trials went through the batch.
  EXPECT_EQ(workers.batches, 3u);
  EXPECT_EQ(workers.trials, 2u * 2u + 4u + 3u);
  ASSERT_EQ(here.pay.size(), 3u);
  EXPECT_EQ(here.pay, workers.pay);  // each start's own result, in start order
  EXPECT_TRUE(here.pay[0] != here.pay[1] || here.pay[1] != here.pay[2]) << "starts alike";
  ASSERT_EQ(here.history.size(), 1u);
  ASSERT_EQ(workers.history.size(), 1u);
  EXPECT_EQ(here.history[0].best, workers.history[0].best);
  EXPECT_EQ(here.history[0].mean, workers.history[0].mean);
  EXPECT_EQ(here.fll, workers.fll);
}

// A trial's record carries every field to the last bit (what worker processes send back).
TEST(TrialRecord, RoundTripsEveryFieldExactly) {
  TrialResult t;
  t.outcome = {1.0 / 3, 17, -0.1 - 0.2, 179.99999999999997, 1e-300, true, 0.7, 1.0 / 7, 2.5};
  t.steps = 42;
  t.arrived = true;
  t.fell = false;
  t.success = true;
  t.final_state = behaviors::State::kAlignToGoal;
  t.final_dist_m = 0.30000000000000004;
  t.final_theta_rad = -M_PI;
  t.final_alpha_rad = std::nextafter(1.0, 2.0);
  t.final_x_m = -2.1;
  t.final_y_m = 1.3500000000000001;
  t.final_heading_rad = 6.283185307179586;
  t.final_ball_x_m = 1e-17;
  t.final_ball_y_m = -0.0;
  t.sim_time_s = 30.72;
  const TrialResult b = trial_from_json(nlohmann::json::parse(trial_to_json(t).dump()));
  EXPECT_EQ(b.outcome.sum_ball_px, t.outcome.sum_ball_px);
  EXPECT_EQ(b.outcome.steps, t.outcome.steps);
  EXPECT_EQ(b.outcome.final_theta_deg, t.outcome.final_theta_deg);
  EXPECT_EQ(b.outcome.final_alpha_deg, t.outcome.final_alpha_deg);
  EXPECT_EQ(b.outcome.final_ball_px, t.outcome.final_ball_px);
  EXPECT_EQ(b.outcome.success, t.outcome.success);
  EXPECT_EQ(b.outcome.dist_excess_mm, t.outcome.dist_excess_mm);
  EXPECT_EQ(b.outcome.theta_excess_deg, t.outcome.theta_excess_deg);
  EXPECT_EQ(b.outcome.alpha_excess_deg, t.outcome.alpha_excess_deg);
  EXPECT_EQ(b.steps, t.steps);
  EXPECT_EQ(b.arrived, t.arrived);
  EXPECT_EQ(b.fell, t.fell);
  EXPECT_EQ(b.success, t.success);
  EXPECT_EQ(b.final_state, t.final_state);
  EXPECT_EQ(b.final_dist_m, t.final_dist_m);
  EXPECT_EQ(b.final_theta_rad, t.final_theta_rad);
  EXPECT_EQ(b.final_alpha_rad, t.final_alpha_rad);
  EXPECT_EQ(b.final_x_m, t.final_x_m);
  EXPECT_EQ(b.final_y_m, t.final_y_m);
  EXPECT_EQ(b.final_heading_rad, t.final_heading_rad);
  EXPECT_EQ(b.final_ball_x_m, t.final_ball_x_m);
  EXPECT_EQ(b.final_ball_y_m, t.final_ball_y_m);
  EXPECT_EQ(b.sim_time_s, t.sim_time_s);
  EXPECT_THROW(trial_from_json(nlohmann::json{{"steps", 3}}), nlohmann::json::exception);
}

TEST(AtomicFile, ReplacesTheFileWholeAndNamesWhatFailed) {
  const std::string d = fresh_dir("atomic");
  fs::create_directories(d);
  const std::string path = d + "/a.txt";
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(read(path), "second");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  try {
    write_file_atomically(d + "/no/such/folder/b.txt", "x");
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/folder/b.txt"), std::string::npos) << e.what();
  }
}

TEST(GenerationsToFraction, FirstGenerationWhoseMeanReachesTheFractionOfTheBest) {
  std::vector<GenerationRow> h = {{"params", 0, 0, 10, 50, 0, 0},
                                  {"params", 1, 0, 20, 80, 0, 0},
                                  {"params", 2, 0, 100, 96, 0, 0},
                                  {"params", 3, 0, 90, 99, 0, 0}};
  // The final best is the last generation's best (90): 95 % of it is 85.5.
  EXPECT_EQ(generations_to_fraction(h, "params", 0.95), 2);
  EXPECT_EQ(generations_to_fraction(h, "params", 0.5), 0);
  EXPECT_EQ(generations_to_fraction(h, "params", 1.2), -1);
  EXPECT_EQ(generations_to_fraction(h, "structure", 0.95), -1);
}

}  // namespace
}  // namespace quadfuzz::learning
