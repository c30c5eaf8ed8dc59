#include "quadfuzz/learning/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "checkpoint.hpp"
#include "errors.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::learning {

// Where a run is (outside the anonymous namespace: LearningRun::Impl holds one).
enum class Stage { kStructure = 0, kParams = 1, kDone = 2 };

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const char* stage_name(Stage s) {
  return s == Stage::kStructure ? "structure" : s == Stage::kParams ? "params" : "done";
}

uint64_t derive(uint64_t seed, uint64_t k) {
  uint64_t x = seed * 0x9e3779b97f4a7c15ull + k;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

fuzzy::FlcSpec spec_from_fll(const std::string& text, const std::string& where) {
  fuzzy::FllResult r = fuzzy::parse_fll(text, where);
  throw_if_any(r.errors);
  return *r.spec;
}

}  // namespace

const char* to_string(LearnConfig::Stages s) {
  switch (s) {
    case LearnConfig::Stages::kStructure:
      return "structure";
    case LearnConfig::Stages::kParams:
      return "params";
    case LearnConfig::Stages::kAll:
      return "all";
  }
  return "?";
}
const char* to_string(LearnConfig::Method m) {
  return m == LearnConfig::Method::kGrid ? "grid" : "fql";
}
std::optional<LearnConfig::Stages> stages_named(const std::string& n) {
  if (n == "structure") return LearnConfig::Stages::kStructure;
  if (n == "params") return LearnConfig::Stages::kParams;
  if (n == "all") return LearnConfig::Stages::kAll;
  return std::nullopt;
}
std::optional<LearnConfig::Method> method_named(const std::string& n) {
  if (n == "grid") return LearnConfig::Method::kGrid;
  if (n == "fql") return LearnConfig::Method::kFuzzyQ;
  return std::nullopt;
}
std::optional<Encoding> encoding_named(const std::string& n) {
  if (n == "direct") return Encoding::kDirect;
  if (n == "ordered") return Encoding::kOrdered;
  return std::nullopt;
}

std::vector<std::string> LearnConfig::validate() const {
  std::vector<std::string> e = grid.validate();
  for (auto& s : fql.validate())
    e.push_back(s);
  for (auto& s : ga.validate())
    e.push_back(s);
  if (fitness_starts < 1) e.push_back("fitness_starts: expected at least 1");
  if (validation_starts < 1) e.push_back("validation_starts: expected at least 1");
  if (threads < 0) e.push_back("threads: expected 0 (every core) or more");
  return e;
}

struct LearningRun::Impl {
  Stage stage = Stage::kStructure;
  TrialSet validation;
  std::optional<fuzzy::FlcSpec> result;  // the GA's pick, once it is done
  std::optional<GridBackup> grid;
  std::optional<FuzzyQ> fql;
  std::optional<MembershipGenome> genome;
  std::optional<Ga> ga;
  std::optional<fuzzy::FlcSpec> structure_result;
  std::optional<fuzzy::FlcSpec> ga_start;  // what the GA started from
};

LearningRun::~LearningRun() = default;
LearningRun::LearningRun(LearningRun&&) noexcept = default;

LearningRun::LearningRun(const Env& env, const PayoffParams& payoff, const LearnConfig& config,
                         const fuzzy::FlcSpec& initial, const std::string& dir, bool writer)
    : impl_(std::make_unique<Impl>()),
      env_(&env),
      payoff_(payoff),
      config_(config),
      initial_(initial),
      dir_(dir),
      writer_(writer) {
  std::vector<std::string> e = config_.validate();
  for (auto& s : payoff_.validate())
    e.push_back(s);
  throw_if_any(e);
  approach_of(initial_);
  impl_->validation =
      random_trials(env.scenario(), config_.validation_starts, derive(config_.seed, 1));
  GridBackupParams gp = config_.grid;
  gp.seed = derive(config_.seed, 3);
  gp.threads = config_.threads;
  FuzzyQParams fp = config_.fql;
  fp.seed = derive(config_.seed, 4);
  if (config_.stages == LearnConfig::Stages::kParams) {
    begin_params(initial_);
  } else if (config_.method == LearnConfig::Method::kGrid) {
    impl_->grid.emplace(env, initial_, payoff_, gp);
  } else {
    impl_->fql.emplace(env, initial_, payoff_, fp);
  }
}

void LearningRun::begin_params(const fuzzy::FlcSpec& from) {
  impl_->stage = Stage::kParams;
  GaParams g = config_.ga;
  g.seed = derive(config_.seed, 5);
  impl_->genome.emplace(from, config_.encoding);
  impl_->ga_start = from;
  impl_->ga.emplace(g, *impl_->genome, from);
}

LearningRun LearningRun::start(const Env& env, const fuzzy::FlcSpec& initial,
                               const PayoffParams& payoff, const LearnConfig& config,
                               const std::string& dir, bool writer) {
  if (writer) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir + ": cannot create the folder: " + ec.message());
    if (has_checkpoint(dir))
      throw std::runtime_error(dir +
                               ": holds a checkpoint already (continue it with --resume, or "
                               "choose another folder)");
  }
  LearningRun r(env, payoff, config, initial, dir, writer);
  r.write("initial.fll", fuzzy::write_fll(initial));
  r.checkpoint();
  return r;
}

LearningRun LearningRun::resume(const Env& env, const PayoffParams& payoff, const std::string& dir,
                                std::optional<int> threads, bool writer) {
  CheckpointFile file = read_checkpoint(dir);
  const std::string& path = file.path;
  json& j = file.json;
  try {
    if (j.at("version").get<int>() != kCheckpointVersion)
      throw std::runtime_error(path + ": version: expected " + std::to_string(kCheckpointVersion));
    if (j.at("env").get<std::string>() != env.name())
      throw std::runtime_error(path + ": env: the run was made in \"" +
                               j.at("env").get<std::string>() + "\", not \"" + env.name() + "\"");
    if (!same_payoff(j.at("payoff"), payoff))
      throw std::runtime_error(path +
                               ": payoff: the run was started with other payoff weights "
                               "than the scenario's [payoff] now holds");
    const LearnConfig c = config_from_json(j.at("config"), threads.value_or(0));
    LearningRun r(env, payoff, c,
                  spec_from_fll(j.at("initial_fll").get<std::string>(), path + ": initial_fll"),
                  dir, writer);
    j.at("history").get_to(r.history_);
    r.wall_[0] = j.at("wall_s").at(0).get<double>();
    r.wall_[1] = j.at("wall_s").at(1).get<double>();
    const std::string stage = j.at("stage").get<std::string>();
    if (j.contains("result_fll")) {
      r.impl_->result = spec_from_fll(j.at("result_fll").get<std::string>(), path + ": result_fll");
      r.selected_payoff_ = j.at("result_validation_payoff").get<double>();
    }
    if (j.contains("structure_fll"))
      r.impl_->structure_result =
          spec_from_fll(j.at("structure_fll").get<std::string>(), path + ": structure_fll");
    if (stage == "structure") {
      const json& s = j.at("structure");
      if (r.impl_->grid) {
        r.impl_->grid->restore(grid_state_from_json(s));
      } else if (r.impl_->fql) {
        r.impl_->fql->restore(fql_state_from_json(s));
      } else {
        throw std::runtime_error(path + ": stage: \"structure\" in a params-only run");
      }
      if (r.impl_->grid ? r.impl_->grid->done() : r.impl_->fql->done())
        throw std::runtime_error(path +
                                 ": structure: the stage is complete, but the checkpoint "
                                 "is of stage \"structure\"");
    } else if (stage == "params" || stage == "done") {
      r.impl_->grid.reset();
      r.impl_->fql.reset();
      if (j.contains("ga")) {
        if (!r.impl_->ga) {
          if (!r.impl_->structure_result)
            throw std::runtime_error(path + ": structure_fll: expected after the structure stage");
          r.begin_params(*r.impl_->structure_result);
        }
        r.impl_->ga->restore(ga_state_from_json(j.at("ga")));
      } else if (stage == "params" || !r.impl_->structure_result) {
        throw std::runtime_error(path + ": ga: expected in stage \"" + stage + "\"");
      }
      r.impl_->stage = stage == "done" ? Stage::kDone : Stage::kParams;
      if (r.impl_->ga && r.impl_->ga->done() != (stage == "done"))
        throw std::runtime_error(path +
                                 ": ga.generation: " + std::to_string(r.impl_->ga->generation()) +
                                 " does not fit stage \"" + stage + "\"");
      if (stage == "done" && r.impl_->ga && !r.impl_->result)
        throw std::runtime_error(path + ": result_fll: expected once the GA is done");
    } else {
      throw std::runtime_error(path + ": stage: expected \"structure\", \"params\" or \"done\"");
    }
    r.resume_warning_ = file.warning;
    // The files the checkpoint implies, again: a folder missing one is whole after a resume.
    if (r.impl_->structure_result)
      r.write("structure.fll", fuzzy::write_fll(*r.impl_->structure_result));
    if (r.impl_->stage == Stage::kDone) r.write("learned.fll", fuzzy::write_fll(r.current()));
    r.write("fitness.csv", fitness_csv(r.history_));
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::bad_optional_access&) {
    throw std::runtime_error(path + ": config: an unknown stage, method or encoding name");
  }
}

bool LearningRun::done() const {
  return impl_->stage == Stage::kDone;
}

std::string LearningRun::stage() const {
  return stage_name(impl_->stage);
}

void LearningRun::select_result() {
  // The best-so-far is the luckiest of many noisy evaluations; the final population has
  // been selected over many start sets. Each candidate on the validation set, the best kept.
  Impl& m = *impl_;
  // The GA's starting individual (the structure stage's result) is a candidate too: the
  // stage then never ends worse on the validation set than it began.
  std::vector<Genes> candidates = {m.genome->encode(*m.ga_start), m.ga->best()};
  for (const Genes& g : m.ga->population())
    if (std::find(candidates.begin(), candidates.end(), g) == candidates.end())
      candidates.push_back(g);
  std::vector<behaviors::ApproachBall> flcs;
  for (const Genes& g : candidates)
    flcs.push_back(approach_of(m.genome->decode(g)));
  const std::vector<double> mean = mean_payoffs(
      payoffs(*env_, flcs, m.validation, payoff_, config_.threads), m.validation.starts.size());
  size_t best = 0;
  double best_mean = -HUGE_VAL;
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (mean[c] > best_mean) {
      best_mean = mean[c];
      best = c;
    }
  }
  m.result = m.genome->decode(candidates[best]);
  selected_payoff_ = best_mean;
}

fuzzy::FlcSpec LearningRun::current() const {
  if (impl_->result) return *impl_->result;
  if (impl_->ga) return impl_->genome->decode(impl_->ga->best());
  if (impl_->grid) return impl_->grid->spec();
  if (impl_->fql) return impl_->fql->spec();
  return impl_->structure_result.value_or(initial_);
}

void LearningRun::checkpoint() const {
  if (!writer_) return;
  json j;
  j["version"] = kCheckpointVersion;
  j["env"] = env_->name();
  j["config"] = config_to_json(config_);
  j["payoff"] = payoff_to_json(payoff_);
  j["initial_fll"] = fuzzy::write_fll(initial_);
  j["stage"] = stage_name(impl_->stage);
  j["wall_s"] = {wall_[0], wall_[1]};
  if (impl_->structure_result) j["structure_fll"] = fuzzy::write_fll(*impl_->structure_result);
  if (impl_->result) {
    j["result_fll"] = fuzzy::write_fll(*impl_->result);
    j["result_validation_payoff"] = selected_payoff_;
  }
  if (impl_->stage == Stage::kStructure) {
    if (impl_->grid)
      j["structure"] = grid_state_to_json(impl_->grid->state());
    else if (impl_->fql)
      j["structure"] = fql_state_to_json(impl_->fql->state());
  }
  if (impl_->ga) j["ga"] = ga_state_to_json(impl_->ga->state());
  j["history"] = history_;
  write_checkpoint(dir_, std::move(j));
  write("fitness.csv", fitness_csv(history_));
}

void LearningRun::write(const char* name, const std::string& text) const {
  if (writer_) write_file_atomically((fs::path(dir_) / name).string(), text);
}

void LearningRun::run(const std::function<void(const GenerationRow&)>& on_generation,
                      int max_generations) {
  Impl& m = *impl_;
  for (int n = 0; !done() && (max_generations < 0 || n < max_generations); ++n) {
    const auto t0 = std::chrono::steady_clock::now();
    GenerationRow row;
    if (m.stage == Stage::kStructure) {
      row.stage = "structure";
      double mean = 0;
      if (m.grid) {
        row.generation = m.grid->learned();
        row.total = m.grid->total();
        mean = m.grid->step().second;
      } else {
        row.generation = m.fql->batches_done();
        row.total = m.fql->total_batches();
        mean = m.fql->step();
      }
      const fuzzy::FlcSpec table = current();
      row.best = evaluate(*env_, table, m.validation, payoff_, config_.threads).mean_payoff;
      row.mean = mean;
      const bool finished = m.grid ? m.grid->done() : m.fql->done();
      if (finished) {
        m.structure_result = table;
        write("structure.fll", fuzzy::write_fll(table));
      }
      wall_[0] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      row.elapsed_s = wall_[0];
      if (finished) {
        m.grid.reset();
        m.fql.reset();
        if (config_.stages == LearnConfig::Stages::kAll)
          begin_params(table);
        else
          m.stage = Stage::kDone;
      }
    } else {
      row.stage = "params";
      row.total = config_.ga.generations;
      // The same starts for every individual of a generation; new ones every generation
      // (fresh_fitness_starts) or the same for the whole run.
      const uint64_t set =
          config_.fresh_fitness_starts ? 1000 + static_cast<uint64_t>(m.ga->generation()) : 2;
      const TrialSet trials =
          random_trials(env_->scenario(), config_.fitness_starts, derive(config_.seed, set));
      const Env& env = *env_;
      const PayoffParams& pay = payoff_;
      // The whole generation's trials as one batch (on the threads, or in the worker
      // processes an ODE environment was given); each FLC's fitness is its mean payoff.
      const GenerationStats st = m.ga->step_batch([&](const std::vector<fuzzy::FlcSpec>& specs,
                                                      int) {
        std::vector<behaviors::ApproachBall> flcs;
        for (const fuzzy::FlcSpec& spec : specs)
          flcs.push_back(approach_of(spec));
        return mean_payoffs(payoffs(env, flcs, trials, pay, config_.threads), trials.starts.size());
      });
      row.generation = st.generation;
      row.best = st.best;
      row.mean = st.mean;
      row.rejected = st.rejected;
      wall_[1] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      row.elapsed_s = wall_[1];
      if (m.ga->done()) {
        select_result();
        m.stage = Stage::kDone;
      }
    }
    history_.push_back(row);
    if (done()) write("learned.fll", fuzzy::write_fll(current()));
    checkpoint();
    if (on_generation) on_generation(row);
  }
}

int generations_to_fraction(const std::vector<GenerationRow>& history, const std::string& stage,
                            double fraction) {
  const GenerationRow* last = nullptr;
  for (const GenerationRow& r : history)
    if (r.stage == stage) last = &r;
  if (!last) return -1;
  for (const GenerationRow& r : history)
    if (r.stage == stage && r.mean >= fraction * last->best) return r.generation;
  return -1;
}

}  // namespace quadfuzz::learning
