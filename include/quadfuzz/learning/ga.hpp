// Parameter learning (docs/architecture.md §1): a real-valued genetic algorithm over the FLC's
// membership quadruples. Fitness-proportional reproduction, one-point crossover (p_c),
// Michalewicz's non-uniform mutation (p_m per gene, Delta(t, y) = y (1 - r^((1 - t/T)^b))),
// optional elitism, and two encodings:
//   kDirect   the quadruples themselves, each point within its input's range; a crossover
//             or a mutation that breaks a <= b <= c <= d is rejected (the paper's validity
//             check): the crossed pair keeps its parents' genes, a mutated gene its old value;
//   kOrdered  constraint-preserving: four numbers in [0, 1] per set, each point the previous
//             one plus a fraction of what is left of the range, so every genome is a valid FLC.
// Fitness is evaluated on all cores; each individual's fitness depends only on its genes and
// the generation, so results are identical for a seed whatever the thread count -- provided
// the fitness function is thread-safe and deterministic. (A fitness that runs ODE's QuickStep
// is neither: QuickStep draws from one process-wide random generator.)
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/spec.hpp"

namespace quadfuzz::learning {

using Genes = std::vector<double>;

/// Uniform in [0, 1) from 53 random bits: the same sequence on every platform.
double uniform01(std::mt19937_64& rng);

/// A generator's state as text (what a learner's checkpoint keeps), and the generator back
/// from it: std::invalid_argument "<what>: rng: not a saved std::mt19937_64 state" if the
/// text is not one.
std::string rng_text(const std::mt19937_64& rng);
std::mt19937_64 rng_from_text(const std::string& text, const std::string& what);

/// y moved toward hi or lo (a fair coin) by Delta(t, distance): stays within [lo, hi];
/// the expected step shrinks as t approaches T (0 at t = T).
double non_uniform_mutation(double y, double lo, double hi, int t, int T, double b,
                            std::mt19937_64& rng);
/// Swaps the genes from `point` on (1 <= point < size).
void one_point_crossover(Genes& x, Genes& y, size_t point);
/// Roulette wheel: index i with probability weight[i] / sum (weights >= 0; all zero:
/// uniform). `cumulative` is the running sum of the weights.
size_t select_proportional(const std::vector<double>& cumulative, std::mt19937_64& rng);

enum class Encoding { kDirect, kOrdered };
const char* to_string(Encoding e);

/// The membership functions of a base FLC as genes (rules, outputs and ranges stay).
class MembershipGenome {
 public:
  MembershipGenome(const fuzzy::FlcSpec& base, Encoding encoding);
  size_t size() const { return lo_.size(); }
  double lo(size_t i) const { return lo_[i]; }
  double hi(size_t i) const { return hi_[i]; }
  Encoding encoding() const { return encoding_; }
  /// The spec's quadruples as genes (kOrdered: points clamped to their input's range).
  Genes encode(const fuzzy::FlcSpec& spec) const;
  fuzzy::FlcSpec decode(const Genes& genes) const;
  /// decode() passes fuzzy::validate() (always true for kOrdered within the bounds).
  bool valid(const Genes& genes) const;

 private:
  fuzzy::FlcSpec base_;
  Encoding encoding_;
  std::vector<double> lo_, hi_;
};

struct GaParams {
  int population = 50, generations = 300;
  double p_crossover = 0.2, p_mutation = 0.2, b = 5;
  bool elitism = false;
  uint64_t seed = 1;
  int threads = 0;  // 0: every core
  std::vector<std::string> validate() const;
};

struct GenerationStats {
  int generation = 0;
  double best = 0, mean = 0;  // of this generation's population
  int rejected = 0;           // crossovers (pairs) and mutations (genes) the validity check undid
};

/// Everything a GA needs to continue where it stopped (a checkpoint).
struct GaState {
  int generation = 0;
  std::vector<Genes> population;
  Genes best;
  double best_fitness = -HUGE_VAL;
  std::string rng;  // the generator's state as std::mt19937_64's operator<< writes it
};

/// What the genes may be: each gene within [lo, hi], and a check of the whole genome (a
/// crossover or a mutation that breaks it is undone; empty: every genome within the bounds
/// is valid). `what` names a genome in errors ("FLC", "gait").
struct GeneSpace {
  std::vector<double> lo, hi;
  std::function<bool(const Genes&)> valid;
  std::string what = "genome";
  size_t size() const { return lo.size(); }
  bool ok(const Genes& g) const { return !valid || valid(g); }
};

/// Fitness of a whole generation (bigger is better), one value per individual, in order.
/// Each value must depend only on its genes and the generation (then results are the same
/// however the work is spread: threads, worker processes, MPI ranks).
using BatchFitness =
    std::function<std::vector<double>(const std::vector<Genes>& population, int generation)>;

/// The GA over any real-valued genome: fitness-proportional reproduction, one-point
/// crossover, non-uniform mutation, optional elitism (GaParams; its `threads` is the
/// caller's to use).
class RealGa {
 public:
  /// Individual 0 is `start`; the others are `start` with every gene mutated as at t = 0,
  /// one at a time (a move that breaks the genome is not made).
  RealGa(const GaParams& p, GeneSpace space, const Genes& start);
  /// Evaluates the current population, then breeds the next one. Returns the stats of the
  /// evaluated generation. Throws what the fitness throws, or std::invalid_argument for a
  /// fitness that is not finite or of the wrong size; the population is then unchanged.
  GenerationStats step(const BatchFitness& fitness);
  bool done() const { return generation_ >= p_.generations; }
  int generation() const { return generation_; }
  const std::vector<Genes>& population() const { return population_; }
  const Genes& best() const { return best_; }
  double best_fitness() const { return best_fitness_; }
  const GeneSpace& space() const { return space_; }
  GaState state() const;
  /// Continues from a saved state of a GA with the same params and space; throws
  /// std::invalid_argument (naming the field) for a state that does not fit them.
  void restore(const GaState& state);

 private:
  GaParams p_;
  GeneSpace space_;
  std::mt19937_64 rng_;
  std::vector<Genes> population_;
  int generation_ = 0;
  Genes best_;
  double best_fitness_ = -HUGE_VAL;
};

/// Fitness of one FLC in generation `generation` (bigger is better). Called from several
/// threads at once; must be thread-safe and return a finite value (else step() throws
/// std::invalid_argument); an exception it throws is rethrown by step() after every thread
/// has stopped.
using Fitness = std::function<double(const fuzzy::FlcSpec&, int generation)>;

/// The GA over an FLC's membership functions: RealGa on a MembershipGenome, the fitness of
/// each individual evaluated on GaParams::threads threads.
class Ga {
 public:
  /// Individual 0 is `start`; the others are `start` with every gene mutated as at t = 0
  /// (kDirect: a move that breaks the FLC is not made).
  Ga(const GaParams& p, const MembershipGenome& genome, const fuzzy::FlcSpec& start);
  /// Evaluates the current population, then breeds the next one. Returns the stats of the
  /// evaluated generation. Throws what the fitness throws, or std::invalid_argument for a
  /// fitness that is not finite; the population is then unchanged.
  GenerationStats step(const Fitness& fitness);
  /// The same with the whole generation's FLCs at once, one fitness per FLC in order (for
  /// an environment whose trials run in batches: worker processes).
  using FlcBatchFitness =
      std::function<std::vector<double>(const std::vector<fuzzy::FlcSpec>&, int generation)>;
  GenerationStats step_batch(const FlcBatchFitness& fitness);
  bool done() const { return ga_.done(); }
  int generation() const { return ga_.generation(); }
  const std::vector<Genes>& population() const { return ga_.population(); }
  /// The best individual evaluated so far, and its fitness.
  const Genes& best() const { return ga_.best(); }
  double best_fitness() const { return ga_.best_fitness(); }
  const MembershipGenome& genome() const { return genome_; }
  GaState state() const { return ga_.state(); }
  /// Continues from a saved state of a GA with the same params and genome; throws
  /// std::invalid_argument (naming the field) for a state that does not fit them.
  void restore(const GaState& state) { ga_.restore(state); }

 private:
  int threads_;
  MembershipGenome genome_;
  RealGa ga_;
};

}  // namespace quadfuzz::learning
