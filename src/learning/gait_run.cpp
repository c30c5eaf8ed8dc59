#include "quadfuzz/learning/gait_run.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "checkpoint.hpp"
#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/learning/run_files.hpp"

namespace quadfuzz::gait {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GaitParams, tick_s, cycle_ticks, pattern, duty, stance_height_m,
                                   body_tilt_rad, home_dx_front_m, home_dx_hind_m, home_dy_m,
                                   step_height_m, forward_m_s, backward_m_s, sideways_m_s,
                                   turn_rad_s, arc_forward_m_s, arc_turn_rad_s, forward_trim_rad_s,
                                   max_vx_m_s, max_vy_m_s, max_yaw_rad_s, max_stroke_m, max_dv_m_s,
                                   max_dyaw_rad_s, sprint_m_s)
}  // namespace quadfuzz::gait

namespace quadfuzz::learning {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PolicyGradientParams, policies, iterations, eps, step)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GaitFitnessParams, seconds, mixed_s, trials, seed,
                                   drift_free_deg_per_m, drift_weight, tilt_free_rad, tilt_weight,
                                   saturation_weight, fall_fitness)

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr int kGaitCheckpointVersion = 1;

json best_fitness_json(double f) {
  return std::isfinite(f) ? json(f) : json(nullptr);
}
double best_fitness_of(const json& j) {
  return j.is_null() ? -HUGE_VAL : j.get<double>();
}

}  // namespace

std::vector<std::string> GaitLearnConfig::validate() const {
  std::vector<std::string> e = method == Method::kGa ? ga.validate() : pg.validate();
  for (auto& s : fitness.validate())
    e.push_back(std::move(s));
  return e;
}

const char* to_string(GaitLearnConfig::Method m) {
  return m == GaitLearnConfig::Method::kGa ? "ga" : "pg";
}

std::optional<GaitLearnConfig::Method> gait_method_named(const std::string& name) {
  if (name == "ga") return GaitLearnConfig::Method::kGa;
  if (name == "pg") return GaitLearnConfig::Method::kPolicyGradient;
  return std::nullopt;
}

GaitRun::GaitRun(const gait::GaitParams& base, const GaitLearnConfig& cfg, std::string dir,
                 bool writer)
    : cfg_(cfg), genome_(base), dir_(std::move(dir)), writer_(writer) {
  if (const auto e = cfg_.validate(); !e.empty()) throw std::invalid_argument(e.front());
  const Genes start = genome_.encode(base);
  if (!genome_.valid(start))
    throw std::invalid_argument("learn-gait: the base gait is not valid within the genes' bounds");
  if (cfg_.method == GaitLearnConfig::Method::kGa) {
    GaParams p = cfg_.ga;
    p.seed = cfg_.seed;
    ga_.emplace(p, genome_.space(), start);
  } else {
    PolicyGradientParams p = cfg_.pg;
    p.seed = cfg_.seed;
    pg_.emplace(p, genome_.space(), start);
  }
}

GaitRun GaitRun::start(const gait::GaitParams& base, const GaitLearnConfig& cfg,
                       const std::string& dir, bool writer) {
  GaitRun r(base, cfg, dir, writer);
  if (writer) fs::create_directories(dir);
  r.checkpoint();
  return r;
}

GaitRun GaitRun::resume(const std::string& dir, bool writer) {
  const CheckpointFile file = read_checkpoint(dir);
  const std::string& path = file.path;
  try {
    const json& j = file.json;
    if (j.at("version").get<int>() != kGaitCheckpointVersion)
      throw std::runtime_error(path + ": version: expected " +
                               std::to_string(kGaitCheckpointVersion));
    GaitLearnConfig cfg;
    const auto method = gait_method_named(j.at("method").get<std::string>());
    if (!method) throw std::runtime_error(path + ": method: expected \"ga\" or \"pg\"");
    cfg.method = *method;
    cfg.seed = j.at("seed").get<uint64_t>();
    j.at("ga").get_to(cfg.ga);
    j.at("pg").get_to(cfg.pg);
    j.at("fitness").get_to(cfg.fitness);
    GaitRun r(j.at("base").get<gait::GaitParams>(), cfg, dir, writer);
    if (r.ga_) {
      r.ga_->restore(ga_state_from_json(j.at("state")));
    } else {
      const json& s = j.at("state");
      r.pg_->restore({s.at("iteration").get<int>(), s.at("point").get<Genes>(),
                      s.at("best").get<Genes>(), best_fitness_of(s.at("best_fitness")),
                      s.at("rng").get<std::string>()});
    }
    j.at("history").get_to(r.history_);
    r.elapsed_s_ = j.at("elapsed_s").get<double>();
    r.resume_warning_ = file.warning;
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void GaitRun::checkpoint() const {
  if (!writer_) return;
  json state;
  if (ga_) {
    state = ga_state_to_json(ga_->state());
  } else {
    const PolicyGradientState s = pg_->state();
    state = {{"iteration", s.iteration},
             {"point", s.point},
             {"best", s.best},
             {"best_fitness", best_fitness_json(s.best_fitness)},
             {"rng", s.rng}};
  }
  const json j = {{"version", kGaitCheckpointVersion},
                  {"method", to_string(cfg_.method)},
                  {"seed", cfg_.seed},
                  {"ga", cfg_.ga},
                  {"pg", cfg_.pg},
                  {"fitness", cfg_.fitness},
                  {"base", genome_.base()},
                  {"genes",
                   [&] {
                     json g = json::array();
                     for (const GaitGene& x : genome_.genes())
                       g.push_back({{"name", x.name}, {"lo", x.lo}, {"hi", x.hi}});
                     return g;
                   }()},
                  {"state", state},
                  {"history", history_},
                  {"elapsed_s", elapsed_s_}};
  write_checkpoint(dir_, j);
  write_file_atomically((fs::path(dir_) / "fitness.csv").string(), fitness_csv(history_));
  std::string header = "The best gait of `quadfuzz learn-gait` (" +
                       std::string(to_string(cfg_.method)) + ") in " + dir_ + " after " +
                       std::to_string(history_.size()) + " generations";
  if (std::isfinite(best_fitness())) header += ": fitness " + std::to_string(best_fitness());
  write_file_atomically((fs::path(dir_) / "learned_gait.toml").string(),
                        config::gait_params_toml(best(), header + "."));
}

bool GaitRun::done() const {
  return ga_ ? ga_->done() : pg_->done();
}

gait::GaitParams GaitRun::best() const {
  return genome_.decode(ga_ ? ga_->best() : pg_->best());
}

double GaitRun::best_fitness() const {
  return ga_ ? ga_->best_fitness() : pg_->best_fitness();
}

const std::string& GaitRun::stage() const {
  static const std::string kGa = "gait-ga", kPg = "gait-pg";
  return ga_ ? kGa : kPg;
}

void GaitRun::run(const GaitBatchFitness& fitness,
                  const std::function<void(const GenerationRow&)>& on_generation, int stop_after) {
  const BatchFitness genes_fitness = [&](const std::vector<Genes>& population, int generation) {
    // A genome that breaks the gait's checks (a policy gradient's probe can) is not tried:
    // it scores as a fall.
    std::vector<gait::GaitParams> gaits;
    std::vector<size_t> tried;
    for (size_t i = 0; i < population.size(); ++i)
      if (genome_.valid(population[i])) {
        gaits.push_back(genome_.decode(population[i]));
        tried.push_back(i);
      }
    const std::vector<double> f = fitness(gaits, generation);
    std::vector<double> all(population.size(), cfg_.fitness.fall_fitness);
    for (size_t k = 0; k < tried.size() && k < f.size(); ++k)
      all[tried[k]] = f[k];
    return all;
  };
  const int total = ga_ ? cfg_.ga.generations : cfg_.pg.iterations;
  for (int k = 0; !done() && (stop_after < 0 || k < stop_after); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const GenerationStats st = ga_ ? ga_->step(genes_fitness) : pg_->step(genes_fitness);
    elapsed_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    history_.push_back({stage(), st.generation, total, st.best, st.mean, st.rejected, elapsed_s_});
    checkpoint();
    if (on_generation) on_generation(history_.back());
  }
}

}  // namespace quadfuzz::learning
