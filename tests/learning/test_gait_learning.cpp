// Gait learning: the genome's mapping onto the gait's parameters, the two optimisers on a
// function whose optimum is known, a trial in ODE (deterministic, the default trot upright
// at its known speed) and a run resumed to the same result.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/learning/gait_learning.hpp"
#include "quadfuzz/learning/gait_run.hpp"
#include "quadfuzz/scenario/scenario.hpp"

namespace quadfuzz::learning {
namespace {

// The hand-tuned trot (config/gait.toml, the defaults), the learning's start.
gait::GaitParams hand_gait() {
  const config::GaitLoad g = config::load_gait_params(QF_SOURCE_DIR "/config/gait.toml");
  EXPECT_TRUE(g.params) << (g.errors.empty() ? "" : g.errors[0]);
  return g.params.value_or(gait::GaitParams{});
}

TEST(GaitGenome, EncodesAndDecodesTheGaitsParameters) {
  const gait::GaitParams defaults = hand_gait();
  const GaitGenome genome(defaults);
  EXPECT_EQ(genome.size(), 11u);
  const Genes g = genome.encode(defaults);
  EXPECT_TRUE(genome.valid(g));
  EXPECT_EQ(genome.decode(g), defaults);
  Genes h = g;
  h[0] = 45.9;  // cycle_ticks: to a multiple of 4
  h[1] = 0.51;  // duty: to whole ticks of stance, 22 of 44
  h[8] = 0.45;  // forward_m_s beyond the velocity limit: the limit follows
  const gait::GaitParams p = genome.decode(h);
  EXPECT_EQ(p.cycle_ticks, 44);
  EXPECT_DOUBLE_EQ(p.duty, 0.5);
  EXPECT_DOUBLE_EQ(p.forward_m_s, 0.45);
  EXPECT_DOUBLE_EQ(p.max_vx_m_s, 0.45);
  EXPECT_DOUBLE_EQ(p.turn_rad_s, defaults.turn_rad_s);  // no gene: the base's
  Genes wrong = g;
  wrong.pop_back();
  EXPECT_FALSE(genome.valid(wrong));
}

TEST(GaitGenome, AGaitMustPlanItsJointsWithinTheServoLimits) {
  const gait::GaitParams hand = hand_gait();
  EXPECT_TRUE(walks_within_servo_limits(hand));
  gait::GaitParams fast = hand;  // about 500 mm/s in a 40-tick cycle: the knees cannot follow
  fast.cycle_ticks = 40;
  fast.duty = 0.475;
  fast.forward_m_s = fast.max_vx_m_s = 0.5;
  fast.max_stroke_m = 0.1;
  EXPECT_TRUE(fast.validate().empty());
  EXPECT_FALSE(walks_within_servo_limits(fast));
  const GaitGenome genome(hand);
  EXPECT_FALSE(genome.valid(genome.encode(fast)));
}

// A smooth function of the genes with its peak at known genes.
double peak_at(const Genes& g, const Genes& at) {
  double s = 0;
  for (size_t i = 0; i < g.size(); ++i)
    s -= (g[i] - at[i]) * (g[i] - at[i]);
  return s;
}

TEST(GaitOptimisers, BothClimbTowardAKnownPeak) {
  GeneSpace space{{0, 0, 0}, {1, 1, 1}, {}, "test"};
  const Genes at = {0.8, 0.2, 0.6}, start = {0.1, 0.9, 0.1};
  const BatchFitness f = [&](const std::vector<Genes>& pop, int) {
    std::vector<double> v;
    for (const Genes& g : pop)
      v.push_back(peak_at(g, at));
    return v;
  };
  GaParams gp;
  gp.population = 20;
  gp.generations = 40;
  gp.elitism = true;
  RealGa ga(gp, space, start);
  while (!ga.done())
    ga.step(f);
  EXPECT_GT(ga.best_fitness(), -0.01);
  PolicyGradientParams pp;
  pp.iterations = 60;
  PolicyGradient pg(pp, space, start);
  while (!pg.done())
    pg.step(f);
  EXPECT_GT(peak_at(pg.point(), at), -0.02);
  EXPECT_GT(pg.best_fitness(), peak_at(start, at) + 1.0);
}

TEST(GaitOptimisers, PolicyGradientContinuesFromItsStateAsIfUninterrupted) {
  GeneSpace space{{0, 0}, {1, 1}, {}, "test"};
  const BatchFitness f = [](const std::vector<Genes>& pop, int) {
    std::vector<double> v;
    for (const Genes& g : pop)
      v.push_back(peak_at(g, {0.3, 0.7}));
    return v;
  };
  PolicyGradientParams pp;
  pp.iterations = 10;
  PolicyGradient a(pp, space, {0.9, 0.1}), b(pp, space, {0.9, 0.1});
  for (int k = 0; k < 4; ++k)
    a.step(f);
  b.restore(a.state());
  while (!a.done()) {
    a.step(f);
    b.step(f);
  }
  EXPECT_EQ(a.point(), b.point());
  EXPECT_EQ(a.best(), b.best());
  PolicyGradientState bad = a.state();
  bad.point.pop_back();
  EXPECT_THROW(b.restore(bad), std::invalid_argument);
}

struct Ode {
  Ode() {
    auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/walk.toml", "");
    EXPECT_TRUE(s.scenario);
    ws = s.scenario->world;
    auto r = sim::load_robot(s.scenario->model_path);
    EXPECT_TRUE(r.robot);
    robot = *r.robot;
  }
  sim::WorldSpec ws;
  sim::RobotDescription robot;
};

TEST(GaitTrial, TheHandTunedTrotWalksUprightAndATrialRepeatsExactly) {
  const Ode ode;
  GaitFitnessParams f;
  f.seconds = 4;
  f.mixed_s = 1.6;
  const gait::GaitParams p = hand_gait();
  const GaitTrialResult held = run_gait_trial(ode.robot, ode.ws, p, f, 0);
  EXPECT_FALSE(held.fell);
  EXPECT_GT(held.speed_m_s, 0.12);  // about 155 mm/s steady (docs/benchmarks.md)
  EXPECT_LT(held.speed_m_s, 0.2);
  EXPECT_LT(held.tilt_rms_rad, 0.1);  // it rolls about 4 deg RMS
  EXPECT_GE(held.saturation, 0.0);
  EXPECT_LT(held.saturation, 0.5);
  const GaitTrialResult mixed = run_gait_trial(ode.robot, ode.ws, p, f, 1);
  EXPECT_FALSE(mixed.fell);
  EXPECT_NE(mixed.speed_m_s, held.speed_m_s);
  EXPECT_EQ(run_gait_trial(ode.robot, ode.ws, p, f, 1).to_json(), mixed.to_json());
  gait::GaitParams cannot_stand = p;
  cannot_stand.stance_height_m = 0.3;
  const GaitTrialResult none = run_gait_trial(ode.robot, ode.ws, cannot_stand, f, 0);
  EXPECT_TRUE(none.fell);
  EXPECT_EQ(none.fitness, f.fall_fitness);
}

TEST(GaitRun, AResumedRunEndsAsAnUninterruptedOne) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "qf_gait_run_test";
  fs::remove_all(root);
  // A cheap fitness of the parameters alone: the closer to 0.33 m/s and 0.1 m, the better.
  const GaitBatchFitness f = [](const std::vector<gait::GaitParams>& gaits, int) {
    std::vector<double> v;
    for (const auto& g : gaits) {
      EXPECT_TRUE(walks_within_servo_limits(g));  // an invalid probe is never tried
      v.push_back(-std::fabs(g.forward_m_s - 0.33) - std::fabs(g.stance_height_m - 0.1));
    }
    return v;
  };
  for (const auto method :
       {GaitLearnConfig::Method::kGa, GaitLearnConfig::Method::kPolicyGradient}) {
    GaitLearnConfig cfg;
    cfg.method = method;
    cfg.ga.population = 6;
    cfg.ga.generations = 5;
    cfg.pg.iterations = 5;
    const std::string straight = (root / "straight").string(), split = (root / "split").string();
    fs::remove_all(root);
    GaitRun a = GaitRun::start(hand_gait(), cfg, straight, true);
    a.run(f, nullptr);
    GaitRun b = GaitRun::start(hand_gait(), cfg, split, true);
    b.run(f, nullptr, 2);
    EXPECT_FALSE(b.done());
    GaitRun c = GaitRun::resume(split, true);
    c.run(f, nullptr);
    EXPECT_TRUE(c.done());
    EXPECT_EQ(c.best(), a.best());
    EXPECT_EQ(c.best_fitness(), a.best_fitness());
    ASSERT_EQ(c.history().size(), a.history().size());
    for (size_t k = 0; k < a.history().size(); ++k) {
      EXPECT_EQ(c.history()[k].best, a.history()[k].best);
      EXPECT_EQ(c.history()[k].mean, a.history()[k].mean);
    }
    EXPECT_TRUE(fs::exists(fs::path(straight) / "learned_gait.toml"));
    EXPECT_TRUE(fs::exists(fs::path(straight) / "fitness.csv"));
  }
  EXPECT_THROW(GaitRun::resume((root / "nowhere").string(), true), std::runtime_error);
  fs::remove_all(root);
}

}  // namespace
}  // namespace quadfuzz::learning
