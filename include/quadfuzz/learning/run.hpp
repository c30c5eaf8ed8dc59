// A learning run: structure learning, then parameter learning, in one
// environment, with a checkpoint after every generation.
//
// The run lives in a folder:
//   checkpoint.json  everything needed to continue: the configuration, the starting FLC,
//                    the stage, the learner's state, the history; written atomically (write,
//                    fsync, rename) after every generation, so a killed run loses at most one
//                    generation and resumes to the same result as an uninterrupted one
//   fitness.csv      stage, generation, best, mean, rejected, elapsed_s per generation
//   initial.fll      the FLC the run started from
//   structure.fll    after the structure stage: the learned rule table
//   learned.fll      at the end: the learned FLC
// "Generations" of the structure stage are cells (grid backup) or batches of episodes (fuzzy
// Q-learning); their `best` is the current table's mean payoff on a fixed validation set
// and their `mean` the generation's own mean payoff (over the cell's commands, or over the
// batch's exploring episodes). A GA generation's best and mean are its population's, on
// the fitness starts (the same for all individuals; one set for the run, or new every
// generation). At the end the GA keeps the individual -- of the final population, the
// best-so-far and the one it started from -- with the best payoff on the validation set.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/spec.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/ga.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/learning/structure.hpp"

namespace quadfuzz::learning {

struct LearnConfig {
  enum class Stages { kStructure, kParams, kAll } stages = Stages::kAll;
  enum class Method { kGrid, kFuzzyQ } method = Method::kGrid;
  GridBackupParams grid;
  FuzzyQParams fql;
  GaParams ga;
  Encoding encoding = Encoding::kDirect;
  int fitness_starts = 12;  // trials per GA fitness
  // New fitness starts every generation (a fixed handful can be learned by heart, but
  // fitness then varies with the starts from one generation to the next) or one set.
  bool fresh_fitness_starts = false;
  int validation_starts = 64;  // trials of the validation (structure rows, the GA's pick)
  uint64_t seed = 1;           // every learner's seed derives from it
  int threads = 0;             // 0: every core (a run's result does not depend on it)
  std::vector<std::string> validate() const;
};
const char* to_string(LearnConfig::Stages s);
const char* to_string(LearnConfig::Method m);
std::optional<LearnConfig::Stages> stages_named(const std::string& name);
std::optional<LearnConfig::Method> method_named(const std::string& name);
std::optional<Encoding> encoding_named(const std::string& name);

struct GenerationRow {
  std::string stage;  // "structure" or "params"
  int generation = 0, total = 0;
  double best = 0, mean = 0;
  int rejected = 0;      // GA: moves the validity check undid
  double elapsed_s = 0;  // wall time in this stage so far (over resumes)
};

class LearningRun {
 public:
  /// A new run in `dir` (created if missing; one that holds a checkpoint is refused: resume
  /// it or choose another folder). Throws std::invalid_argument / std::runtime_error.
  /// `writer` false (an MPI rank other than the leader, which runs the same run): nothing
  /// is written or checked in `dir`.
  static LearningRun start(const Env& env, const fuzzy::FlcSpec& initial,
                           const PayoffParams& payoff, const LearnConfig& config,
                           const std::string& dir, bool writer = true);
  /// Continues the run saved in `dir` with its own configuration (only the thread count
  /// may change), from its newest good checkpoint (run_files.hpp: read_checkpoint), and
  /// writes the files the checkpoint implies (structure.fll, learned.fll, fitness.csv) again
  /// where one is missing (a writer only). Errors name the checkpoint and the field.
  static LearningRun resume(const Env& env, const PayoffParams& payoff, const std::string& dir,
                            std::optional<int> threads = std::nullopt, bool writer = true);

  /// Runs generations until the end (or `max_generations` of them, for a kill in a test),
  /// a checkpoint after each, then `on_generation`.
  void run(const std::function<void(const GenerationRow&)>& on_generation,
           int max_generations = -1);
  bool done() const;
  /// The FLC learned so far (the end result once done()).
  fuzzy::FlcSpec current() const;
  const std::vector<GenerationRow>& history() const { return history_; }
  const LearnConfig& config() const { return config_; }
  /// Wall time of each stage so far, s.
  double structure_wall_s() const { return wall_[0]; }
  double params_wall_s() const { return wall_[1]; }
  std::string stage() const;
  /// After the GA: the validation payoff of the individual kept (the best on the validation
  /// set of the final population, the best-so-far and the GA's starting individual).
  double selected_payoff() const { return selected_payoff_; }
  /// Set by resume(): why the newest checkpoint was not used (the previous one was).
  const std::string& resume_warning() const { return resume_warning_; }
  ~LearningRun();
  LearningRun(LearningRun&&) noexcept;

 private:
  LearningRun(const Env& env, const PayoffParams& payoff, const LearnConfig& config,
              const fuzzy::FlcSpec& initial, const std::string& dir, bool writer);
  void begin_params(const fuzzy::FlcSpec& from);
  void select_result();
  void checkpoint() const;
  /// DIR/name written atomically (a writer only).
  void write(const char* name, const std::string& text) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const Env* env_;
  PayoffParams payoff_;
  LearnConfig config_;
  fuzzy::FlcSpec initial_;
  std::string dir_;
  bool writer_;
  std::vector<GenerationRow> history_;
  double wall_[2] = {0, 0};
  double selected_payoff_ = 0;
  std::string resume_warning_;
};

/// The first generation of `stage` whose mean reaches `fraction` of the stage's final best
/// (the best of its last generation), or -1 if none does.
int generations_to_fraction(const std::vector<GenerationRow>& history, const std::string& stage,
                            double fraction);

}  // namespace quadfuzz::learning
