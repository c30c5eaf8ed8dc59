// Gait learning (docs/learning.md, "A learned walk"): the trot's parameters tuned in ODE for
// forward speed, the way the paper's walking behaviours relied on gaits optimised in advance
// by a hybrid GA. Two optimisers over the same genome and fitness: the project's real-valued
// GA (RealGa: non-uniform mutation, the paper's settings by default) and, to compare against,
// Kohl & Stone's policy gradient with finite differences (their ERS-210 walk learning).
//
// A genome is a subset of gait::GaitParams (cycle, duty, stance, lift, forward command,
// stroke limit, blending), each gene within bounds a small quadruped can mean; a genome is
// valid when the gait passes GaitParams::validate, every paw's stance is reachable and every
// one-step command, held, plans joint targets within the joints' limits and speed limits
// (the controller's clipper never acts). The joint limits, efforts and speeds are the
// URDF's: no gene touches them.
//
// A trial is one ODE run of a gait from a seed: a few seconds of random one-step commands
// with the head swept (mixed trials) or the head held at a drawn tilt, then MF; it scores the
// forward speed along the heading over the second half of the MF time, less penalties for
// heading drift beyond a few degrees per metre, body tilt (sway in roll and pitch and a lean
// to one side, RMS, beyond a few degrees), saturation (joint targets the controller's clipper
// cut, servo commands the simulated servos cut to their speed limit) and a fall. A genome's
// fitness is the mean over its trials; a trial depends on its genes and its index alone, so a
// batch can run anywhere (trials/).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/learning/ga.hpp"
#include "quadfuzz/sim/robot_description.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::learning {

struct GaitGene {
  std::string name;  // the gait file's key ("stance.height_m")
  double lo, hi;
};

class GaitGenome {
 public:
  /// Genes over `base` (the fields no gene covers keep base's values).
  explicit GaitGenome(const gait::GaitParams& base);
  size_t size() const { return genes_.size(); }
  const std::vector<GaitGene>& genes() const { return genes_; }
  /// p's values as genes, each clamped into its bounds.
  Genes encode(const gait::GaitParams& p) const;
  /// base with the genes' values (cycle_ticks rounded to a multiple of 4, the duty to whole
  /// ticks of stance; the velocity limit raised to the forward command where it is below it).
  gait::GaitParams decode(const Genes& g) const;
  bool valid(const Genes& g) const;
  GeneSpace space() const;
  const gait::GaitParams& base() const { return base_; }

 private:
  gait::GaitParams base_;
  std::vector<GaitGene> genes_;
};

struct GaitFitnessParams {
  double seconds = 8;    // per trial
  double mixed_s = 2.4;  // mixed trials: random commands for this long before MF
  int trials = 4;        // per genome: even indices held head, odd mixed
  uint64_t seed = 1;     // trial k draws from seed + k
  double drift_free_deg_per_m = 3, drift_weight = 10;  // mm/s lost per deg/m beyond
  double tilt_free_rad = 0.05, tilt_weight = 2000;     // mm/s lost per rad RMS beyond
  double saturation_weight = 3000;                     // mm/s lost per saturated share
  double fall_fitness = -500;                          // a trial that falls scores this
  std::vector<std::string> validate() const;
};

struct GaitTrialResult {
  bool fell = false;
  double speed_m_s = 0;        // along the heading, over the second half of the MF time
  double drift_deg_per_m = 0;  // heading change over that distance
  double tilt_rms_rad = 0;     // over it: RMS of the sway (roll, pitch) and the mean roll
  double mean_pitch_rad = 0;   // the body's mean pitch over it (nose down positive)
  double saturation = 0;       // share of joint targets clipped and servo commands cut
  double fitness = 0;
  nlohmann::json to_json() const;
  static GaitTrialResult from_json(const nlohmann::json& j);
};

/// Every one-step command, held for 8 cycles from a stand, plans joint targets that the
/// clipper leaves as they are (within the joints' limits and speed limits).
bool walks_within_servo_limits(const gait::GaitParams& p);

/// Trial `k` (0 .. trials - 1) of gait `p` in the world `ws` (its field, physics; the seed is
/// the trial's). Throws std::runtime_error if the simulation diverges.
GaitTrialResult run_gait_trial(const sim::RobotDescription& robot, const sim::WorldSpec& ws,
                               const gait::GaitParams& p, const GaitFitnessParams& f, int k);

/// Kohl & Stone's policy gradient: each iteration, `policies` random perturbations of the
/// current point (each gene moved by -eps, 0 or +eps of its range at random), evaluated; per
/// gene the mean score of the -, 0 and + groups gives the adjustment (0 if the unmoved
/// group is best, else mean(+) - mean(-)); the adjustment vector is scaled to `step` (in
/// units of the genes' ranges) and added, clamped into the bounds. The best point
/// evaluated is kept.
struct PolicyGradientParams {
  int policies = 15, iterations = 20;
  double eps = 0.05, step = 0.1;  // of each gene's range; K&S: eps per parameter, eta = 2
  uint64_t seed = 1;
  std::vector<std::string> validate() const;
};

struct PolicyGradientState {
  int iteration = 0;
  Genes point, best;
  double best_fitness = -HUGE_VAL;
  std::string rng;
};

class PolicyGradient {
 public:
  PolicyGradient(const PolicyGradientParams& p, GeneSpace space, const Genes& start);
  /// Evaluates one iteration's policies (with the fitness of a whole batch) and moves.
  GenerationStats step(const BatchFitness& fitness);
  bool done() const { return iteration_ >= p_.iterations; }
  int iteration() const { return iteration_; }
  const Genes& point() const { return point_; }
  const Genes& best() const { return best_; }
  double best_fitness() const { return best_fitness_; }
  PolicyGradientState state() const;
  /// Throws std::invalid_argument (naming the field) for a state that does not fit.
  void restore(const PolicyGradientState& s);

 private:
  PolicyGradientParams p_;
  GeneSpace space_;
  std::mt19937_64 rng_;
  Genes point_, best_;
  int iteration_ = 0;
  double best_fitness_ = -HUGE_VAL;
};

}  // namespace quadfuzz::learning
