// A gait-learning run (quadfuzz learn-gait) in a folder, checkpointed after every generation
// like the approach's learning run (learning/run.hpp):
//   checkpoint.json  the configuration, the base gait, the optimiser's state, the history;
//                    written atomically, so a killed run resumes to the same result
//   fitness.csv      stage ("gait-ga" or "gait-pg"), generation, best, mean, rejected,
//                    elapsed_s
//   learned_gait.toml the best gait evaluated so far (a gait file: --gait reads it)
// The fitness of a generation is a batch of trials (GaitGenome x GaitFitnessParams::trials)
// that the caller runs where it likes (trials/: worker processes, MPI ranks); only a writer
// (the MPI leader) writes the folder.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/learning/gait_learning.hpp"
#include "quadfuzz/learning/run.hpp"

namespace quadfuzz::learning {

struct GaitLearnConfig {
  enum class Method { kGa, kPolicyGradient } method = Method::kGa;
  GaParams ga;  // the paper's settings by default (population 50, 300 generations)
  PolicyGradientParams pg;
  GaitFitnessParams fitness;
  uint64_t seed = 1;  // the optimiser's; the trials' come from fitness.seed
  std::vector<std::string> validate() const;
};
const char* to_string(GaitLearnConfig::Method m);
std::optional<GaitLearnConfig::Method> gait_method_named(const std::string& name);

/// The fitness of each genome of a batch (in order), given the decoded gaits.
using GaitBatchFitness =
    std::function<std::vector<double>(const std::vector<gait::GaitParams>& gaits, int generation)>;

class GaitRun {
 public:
  /// A new run from `base` in `dir` (writer: the folder is written).
  static GaitRun start(const gait::GaitParams& base, const GaitLearnConfig& cfg,
                       const std::string& dir, bool writer);
  /// The run in `dir` as its newest good checkpoint left it (run_files.hpp:
  /// read_checkpoint). Throws std::runtime_error naming the file and the field for a
  /// checkpoint that cannot be read.
  static GaitRun resume(const std::string& dir, bool writer);

  /// Generations until the end (or `stop_after` of them, if >= 0), a checkpoint after each;
  /// on_generation(row) after each checkpoint.
  void run(const GaitBatchFitness& fitness,
           const std::function<void(const GenerationRow&)>& on_generation, int stop_after = -1);
  bool done() const;
  const GaitLearnConfig& config() const { return cfg_; }
  const GaitGenome& genome() const { return genome_; }
  gait::GaitParams best() const;
  double best_fitness() const;
  const std::vector<GenerationRow>& history() const { return history_; }
  const std::string& stage() const;
  /// Set by resume(): why the newest checkpoint was not used (the previous one was).
  const std::string& resume_warning() const { return resume_warning_; }

 private:
  GaitRun(const gait::GaitParams& base, const GaitLearnConfig& cfg, std::string dir, bool writer);
  void checkpoint() const;
  GaitLearnConfig cfg_;
  GaitGenome genome_;
  std::string dir_;
  bool writer_;
  std::optional<RealGa> ga_;
  std::optional<PolicyGradient> pg_;
  std::vector<GenerationRow> history_;
  double elapsed_s_ = 0;
  std::string resume_warning_;
};

}  // namespace quadfuzz::learning
