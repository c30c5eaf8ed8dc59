// The identified step model (docs/architecture.md §1: "robot motion identified from executing each
// walking command"): for every one-step command, and for every command that preceded it,
// the mean and covariance of the body's displacement over one step (dx, dy in metres and
// dtheta in radians, in the body frame at the step's start). Learned policies run on it
// fast; the ODE world proves them. Fitting is incremental (Welford); sampling draws from
// the Gaussian of the (previous, command) pair, or of the command alone when that pair was
// seen fewer than `min_pair_count` times. Saved as TOML (config/step_model.toml).
//
// A second-order model also keeps the triples (before, previous, command): the step after
// two commands (the gait blends its velocity over cycles, so a third MF in a row walks
// faster than an MF after a turn and an MF). Sampling then draws from the triple's Gaussian
// where it was seen min_pair_count times, else falls back to the pair, then the command.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::learning {

struct StepStats {
  int count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // dx_m, dy_m, dtheta_rad
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();   // sample covariance (n - 1)
};

struct StepModelLoad;

class StepModel {
 public:
  static constexpr int kCommands = gait::kNumStepCommands;
  int min_pair_count = 10;

  /// One observed step: `command` executed after `previous`, moving the body by d.
  void add(gait::StepCommand previous, gait::StepCommand command, const Eigen::Vector3d& d);
  /// The same, second order: `before` came before `previous` (the pair is counted too).
  void add(gait::StepCommand before, gait::StepCommand previous, gait::StepCommand command,
           const Eigen::Vector3d& d);
  /// The statistics of one (previous, command) pair.
  StepStats pair(gait::StepCommand previous, gait::StepCommand command) const;
  /// The statistics of one (before, previous, command) triple (count 0 in a first-order
  /// model).
  StepStats triple(gait::StepCommand before, gait::StepCommand previous,
                   gait::StepCommand command) const;
  /// 2 if the model holds triples, else 1.
  int order() const { return acc2_.empty() ? 1 : 2; }
  /// The statistics of a command whatever preceded it (the pairs pooled).
  StepStats command(gait::StepCommand command) const;
  /// A displacement drawn from the pair's Gaussian (or the command's, see above); the mean
  /// alone if the covariance is not positive semi-definite enough to factor.
  Eigen::Vector3d sample(gait::StepCommand previous, gait::StepCommand command,
                         std::mt19937_64& rng) const;
  /// Second order: the triple's Gaussian where it was seen min_pair_count times, else as
  /// sample(previous, command) (a first-order model: always).
  Eigen::Vector3d sample(gait::StepCommand before, gait::StepCommand previous,
                         gait::StepCommand command, std::mt19937_64& rng) const;
  int total() const;

  std::string to_toml() const;
  /// Parses and checks a saved model; errors name the line and what was expected.
  static StepModelLoad from_toml(const std::string& text, const std::string& source);
  /// Reads and parses a model file; an unreadable file is an error naming it.
  static StepModelLoad load(const std::string& path);

 private:
  struct Acc {
    int n = 0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d m2 = Eigen::Matrix3d::Zero();  // sum of outer products of deviations
  };
  static StepStats stats_of(const Acc& a);
  static void add_to(Acc& a, const Eigen::Vector3d& d);
  static Eigen::Vector3d draw(const StepStats& s, std::mt19937_64& rng);
  static size_t triple_index(gait::StepCommand before, gait::StepCommand previous,
                             gait::StepCommand command);
  std::array<std::array<Acc, kCommands>, kCommands> acc_{};  // [previous][command]
  std::vector<Acc> acc2_;  // [before][previous][command] flattened; empty: first order
};

struct StepModelLoad {
  std::optional<StepModel> model;   // set only when errors is empty
  std::vector<std::string> errors;  // "SOURCE:LINE: what was expected"
};

}  // namespace quadfuzz::learning
