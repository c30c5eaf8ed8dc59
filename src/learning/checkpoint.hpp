// A learning run's checkpoint as JSON (DIR/checkpoint.json): the mapping of each piece --
// the run's configuration, the payoff's numbers, the structure learners' and the GA's
// states, the history -- declared once per type (nlohmann's type macros where the keys are
// the members' names). LearningRun (run.cpp) decides what goes in at which stage. Private
// to the learning module.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadfuzz/learning/ga.hpp"
#include "quadfuzz/learning/payoff.hpp"
#include "quadfuzz/learning/run.hpp"
#include "quadfuzz/learning/structure.hpp"

namespace quadfuzz::learning {

inline constexpr int kCheckpointVersion = 1;

// Declarative mappings (keys = member names). A member left out (seeds, threads) is not
// part of a checkpoint: the run derives it.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GridBackupParams, starts_per_cell, sweeps, min_advantage_se,
                                   field_starts)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FuzzyQParams, episodes, gamma, lambda, learning_rate, epsilon,
                                   epsilon_final, initial_q, batch)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GaParams, population, generations, p_crossover, p_mutation, b,
                                   elitism)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GenerationRow, stage, generation, total, best, mean, rejected,
                                   elapsed_s)

/// The run's configuration; `threads` is the machine's, never the checkpoint's. from_json
/// throws nlohmann::json::exception on a missing key and std::bad_optional_access on an
/// unknown stage, method or encoding name.
nlohmann::json config_to_json(const LearnConfig& c);
LearnConfig config_from_json(const nlohmann::json& j, int threads);

/// The payoff's numbers by name; the saved ones against the scenario's now (a checkpoint
/// from before the success form has only eq. (5)'s numbers: the others were the defaults).
nlohmann::json payoff_to_json(const PayoffParams& p);
bool same_payoff(const nlohmann::json& saved, const PayoffParams& p);

nlohmann::json grid_state_to_json(const GridBackup::State& s);
GridBackup::State grid_state_from_json(const nlohmann::json& j);
nlohmann::json fql_state_to_json(const FuzzyQ::State& s);
FuzzyQ::State fql_state_from_json(const nlohmann::json& j);
/// best_fitness is null while no individual has one (JSON has no infinity).
/// A run's history as DIR/fitness.csv: stage, generation, best, mean, rejected, elapsed_s.
std::string fitness_csv(const std::vector<GenerationRow>& rows);

nlohmann::json ga_state_to_json(const GaState& s);
GaState ga_state_from_json(const nlohmann::json& j);

}  // namespace quadfuzz::learning
