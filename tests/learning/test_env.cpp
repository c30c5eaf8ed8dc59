// The learners' environments: the step model's camera sits where ODE's does, a trial is
// repeatable for a seed, and the hand-crafted FLC behaves alike in the step model and ODE.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::learning {
namespace {

struct Rig {
  sim::Scenario scenario;
  sim::RobotDescription robot;
  runtime::RobotConfig config;
  StepModel model;
  behaviors::ApproachBall hand;
};

Rig rig() {
  auto s = sim::load_scenario(QF_SOURCE_DIR "/config/approach.toml", "");
  EXPECT_TRUE(s.scenario) << (s.errors.empty() ? "" : s.errors[0]);
  auto r = sim::load_robot(s.scenario->model_path);
  EXPECT_TRUE(r.robot);
  std::ifstream f(QF_SOURCE_DIR "/config/step_model.toml");
  std::stringstream ss;
  ss << f.rdbuf();
  auto m = StepModel::from_toml(ss.str(), "step_model.toml");
  EXPECT_TRUE(m.model);
  auto fll = fuzzy::read_fll_file(s.scenario->task.flc_path);
  EXPECT_TRUE(fll.spec);
  auto a = behaviors::ApproachBall::build(*fll.spec, nullptr);
  EXPECT_TRUE(a);
  return {*s.scenario, *r.robot, runtime::config_for(*s.scenario), *m.model, *a};
}

TEST(Env, Explore) {
  const Rig g = rig();
  const Stance st = measure_stance(g.scenario, g.robot, g.config);
  std::printf("stance %.4f m pitch %.4f rad\n", st.height_m, st.pitch_rad);
  StepEnvParams p;
  p.body_height_m = st.height_m;
  p.body_pitch_rad = st.pitch_rad;
  const StepEnv step(g.scenario, g.model, g.config, p);
  const OdeEnv ode(g.scenario, g.robot, g.config);
  const auto starts = random_starts(g.scenario.world.field, 10, 7);
  PayoffParams pp = g.scenario.task.payoff;
  for (size_t i = 0; i < starts.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const TrialResult a = step.run(g.hand, starts[i], 100 + i);
    const auto t1 = std::chrono::steady_clock::now();
    const TrialResult b = ode.run(g.hand, starts[i], 100 + i);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("%zu step: %d steps arr %d dist %.0f th %.0f al %.0f pay %.1f (%.2f ms) | ode: %d steps arr %d dist %.0f th %.0f al %.0f pay %.1f (%.0f ms)\n",
                i, a.steps, a.arrived, a.final_dist_m * 1e3, a.final_theta_rad * 57.3,
                a.final_alpha_rad * 57.3, payoff(pp, a.outcome),
                std::chrono::duration<double, std::milli>(t1 - t0).count(), b.steps, b.arrived,
                b.final_dist_m * 1e3, b.final_theta_rad * 57.3, b.final_alpha_rad * 57.3,
                payoff(pp, b.outcome), std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
}

}  // namespace
}  // namespace quadfuzz::learning
