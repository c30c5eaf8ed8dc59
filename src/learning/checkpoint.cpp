#include "checkpoint.hpp"

#include <cmath>
#include <sstream>

namespace quadfuzz::learning {

using nlohmann::json;

json config_to_json(const LearnConfig& c) {
  return {{"stages", to_string(c.stages)},
          {"method", to_string(c.method)},
          {"grid", c.grid},
          {"fql", c.fql},
          {"ga", c.ga},
          {"encoding", to_string(c.encoding)},
          {"fitness_starts", c.fitness_starts},
          {"fresh_fitness_starts", c.fresh_fitness_starts},
          {"validation_starts", c.validation_starts},
          {"seed", c.seed}};
}

LearnConfig config_from_json(const json& j, int threads) {
  LearnConfig c;
  c.stages = stages_named(j.at("stages").get<std::string>()).value();
  c.method = method_named(j.at("method").get<std::string>()).value();
  j.at("grid").get_to(c.grid);
  j.at("fql").get_to(c.fql);
  j.at("ga").get_to(c.ga);
  c.encoding = encoding_named(j.at("encoding").get<std::string>()).value();
  j.at("fitness_starts").get_to(c.fitness_starts);
  j.at("fresh_fitness_starts").get_to(c.fresh_fitness_starts);
  j.at("validation_starts").get_to(c.validation_starts);
  j.at("seed").get_to(c.seed);
  c.threads = threads;
  return c;
}

json payoff_to_json(const PayoffParams& p) {
  json j = json::object();
  for (const auto& [name, value] : p.fields())
    j[name] = value;
  return j;
}

bool same_payoff(const json& saved, const PayoffParams& p) {
  const auto defaults = PayoffParams{}.fields();
  const auto given = p.fields();
  for (size_t k = 0; k < given.size(); ++k) {
    const std::string& name = given[k].first;
    const double v = saved.contains(name) ? saved.at(name).get<double>() : defaults[k].second;
    if (v != given[k].second) return false;
  }
  return true;
}

json grid_state_to_json(const GridBackup::State& s) {
  return {{"method", "grid"}, {"next", s.next}, {"consequents", s.consequents}, {"q", s.q}};
}

GridBackup::State grid_state_from_json(const json& j) {
  return {j.at("next").get<int>(), j.at("consequents").get<std::vector<int>>(),
          j.at("q").get<std::vector<double>>()};
}

json fql_state_to_json(const FuzzyQ::State& s) {
  return {{"method", "fql"}, {"episodes", s.episodes}, {"q", s.q}, {"rng", s.rng}};
}

FuzzyQ::State fql_state_from_json(const json& j) {
  return {j.at("episodes").get<int>(), j.at("q").get<std::vector<double>>(),
          j.at("rng").get<std::string>()};
}

std::string fitness_csv(const std::vector<GenerationRow>& rows) {
  std::ostringstream o;
  o.precision(10);
  o << "stage,generation,best,mean,rejected,elapsed_s\n";
  for (const GenerationRow& r : rows)
    o << r.stage << "," << r.generation << "," << r.best << "," << r.mean << "," << r.rejected
      << "," << r.elapsed_s << "\n";
  return o.str();
}

json ga_state_to_json(const GaState& s) {
  return {{"generation", s.generation},
          {"population", s.population},
          {"best", s.best},
          {"best_fitness", std::isfinite(s.best_fitness) ? json(s.best_fitness) : json(nullptr)},
          {"rng", s.rng}};
}

GaState ga_state_from_json(const json& j) {
  GaState s;
  j.at("generation").get_to(s.generation);
  j.at("population").get_to(s.population);
  j.at("best").get_to(s.best);
  const json& f = j.at("best_fitness");
  s.best_fitness = f.is_null() ? -HUGE_VAL : f.get<double>();
  j.at("rng").get_to(s.rng);
  return s;
}

}  // namespace quadfuzz::learning
