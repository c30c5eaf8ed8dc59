// The learners' environments: the step model's camera sits where ODE's does, a trial is
// repeatable for a seed, and the hand-crafted FLC behaves alike in the step model and ODE.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "quadfuzz/config/robot_config.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/structure.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::learning {
namespace {

struct EnvRig {
  scenario::Scenario scenario;
  sim::RobotDescription robot;
  runtime::RobotConfig config;
  StepModel model;
  behaviors::ApproachBall hand;
};

EnvRig env_rig() {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/approach.toml", "");
  EXPECT_TRUE(s.scenario) << (s.errors.empty() ? "" : s.errors[0]);
  auto r = sim::load_robot(s.scenario->model_path);
  EXPECT_TRUE(r.robot);
  auto m = StepModel::load(QF_SOURCE_DIR "/config/step_model.toml");
  EXPECT_TRUE(m.model);
  auto fll = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/approach_ball.fll");  // hand-crafted
  EXPECT_TRUE(fll.spec);
  auto a = behaviors::ApproachBall::build(*fll.spec, nullptr);
  EXPECT_TRUE(a);
  // The learners' controller, the file tools/regenerate runs them with: the decisions on the
  // map as it is, an unseen ball carried through the chest, the paper's orbit. (Looking
  // through the delay, the hand FLC's step-model run of seed 4 below ends turned 132 deg from
  // the ball, and 1 of the 3 ODE runs arrives.)
  auto learned_with = config::load_robot_config(QF_SOURCE_DIR "/config/as_learned.toml");
  EXPECT_TRUE(learned_with.config) << (learned_with.errors.empty() ? "" : learned_with.errors[0]);
  const runtime::RobotConfig c = scenario::controller_config(
      *s.scenario, learned_with.config.value_or(runtime::RobotConfig{}));
  return {*s.scenario, *r.robot, c, *m.model, *a};
}

// The step model's camera is ODE's camera: standing, with the head at a few angles, the
// pose from the behaviours' head geometry matches the URDF's camera frame in the world.
TEST(StepEnv, ItsCameraSitsWhereTheOdeRobotsCameraIs) {
  const EnvRig g = env_rig();
  const Stance st = measure_stance(g.scenario, g.robot, g.config);
  EXPECT_GT(st.height_m, 0.08);
  EXPECT_LT(st.height_m, 0.16);
  runtime::MotionNode node(g.config.motion);
  sim::World world(g.robot, g.scenario.world);
  world.reset(g.scenario.robot, node.walk().stance_pose(), g.scenario.ball);
  const int per_tick =
      sim::physics_steps_per_tick(g.scenario.world.physics.step_s, g.config.motion.gait.tick_s);
  for (const behaviors::HeadAngles head :
       {behaviors::HeadAngles{0, 0, 0}, behaviors::HeadAngles{-0.4, 0.6, 0.2},
        behaviors::HeadAngles{-0.8, -1.0, 0.5}}) {
    for (int k = 0; k < 125; ++k) {  // 1 s standing with the head there
      runtime::MotionInput in;
      in.utime = world.utime();
      in.command = runtime::StepCommandIn{in.utime, k, gait::StepCommand::kStop};
      in.head_rad = {head.tilt_rad, head.pan_rad, head.nod_rad};
      world.set_targets(node.step(in).walk.joints);
      for (int i = 0; i < per_tick; ++i)
        world.step();
    }
    const sim::Truth t = world.truth();
    const sim::JointState js = world.joints();
    const behaviors::HeadAngles measured{js.position_rad[gait::kHeadTilt],
                                         js.position_rad[gait::kHeadPan],
                                         js.position_rad[gait::kHeadNod]};
    const sim::Pose ode = world.frame_pose("camera");
    const sim::Pose ours = camera_in_field({t.body.translation().z(), t.pitch_rad},
                                           g.config.behavior.map.head, t.body.translation().x(),
                                           t.body.translation().y(), t.heading_rad, measured);
    EXPECT_LT((ode.translation() - ours.translation()).norm(), 0.01) << head.pan_rad;
    const double angle = Eigen::AngleAxisd(ode.linear().transpose() * ours.linear()).angle();
    EXPECT_LT(angle, 2.0 * M_PI / 180) << head.pan_rad;
  }
}

// Whether the camera, exact, sees a ball on the ground d m straight ahead of the robot
// standing as in ODE, the head at pan 0 and `tilt`.
bool ball_seen_ahead(const EnvRig& g, const Stance& st, double d, double tilt) {
  const double r = g.scenario.world.ball.radius_m;
  const sim::Pose cam = camera_in_field(st, g.config.behavior.map.head, 0, 0, 0, {tilt, 0, 0});
  return sim::observe_exact(g.scenario.camera, cam, sim::Vec3(d, 0, r), r, g.scenario.world.field)
      .ball_seen;
}

// The search's two sweeps between them see a ball straight ahead at every distance from
// just beyond the chin to 3 m (the robot standing as in ODE, the camera exact): the near
// tilt covers up to where the far one begins. (With the near tilt at -1.1 rad, its default
// until 2026-12-24, the near view ended at 0.31 m and the far began at 0.45 m: a ball
// backed away from there was in neither, and the search spun past it for dozens of steps.)
TEST(StepEnv, TheSearchsNearAndFarSweepsLeaveNoGapInFrontOfTheRobot) {
  const EnvRig g = env_rig();
  const Stance st = measure_stance(g.scenario, g.robot, g.config);
  const behaviors::HeadParams& head = g.config.behavior.head;
  // The distances 0.28-3 m ahead, every 1 cm, that neither sweep sees with this near tilt.
  auto unseen = [&](double near_tilt) {
    std::vector<double> out;
    for (int cm = 28; cm <= 300; ++cm)
      if (!ball_seen_ahead(g, st, cm / 100.0, near_tilt) &&
          !ball_seen_ahead(g, st, cm / 100.0, head.scan_tilt_far_rad))
        out.push_back(cm / 100.0);
    return out;
  };
  const std::vector<double> gaps = unseen(head.scan_tilt_near_rad);
  EXPECT_TRUE(gaps.empty()) << gaps.size() << " distances unseen, the first "
                            << (gaps.empty() ? 0.0 : gaps.front()) << " m ahead";
  EXPECT_GT(unseen(-1.1).size(), 5u);  // the old near tilt leaves the gap this test is for
}

// The back-off's close sweep (HeadParams::scan_tilt_close_rad) sees a ball nearer than the
// near sweep does: where a ball lost under the chin comes out as the robot backs off.
TEST(StepEnv, TheCloseSweepSeesABallNearerThanTheNearSweepDoes) {
  const EnvRig g = env_rig();
  const Stance st = measure_stance(g.scenario, g.robot, g.config);
  const behaviors::HeadParams& head = g.config.behavior.head;
  auto range = [&](double tilt) {  // the nearest and the furthest distance ahead seen, cm
    int first = -1, last = -1;
    for (int cm = 5; cm <= 300; ++cm)
      if (ball_seen_ahead(g, st, cm / 100.0, tilt)) {
        if (first < 0) first = cm;
        last = cm;
      }
    return std::make_pair(first, last);
  };
  const auto [close_first, close_last] = range(head.scan_tilt_close_rad);
  const auto [near_first, near_last] = range(head.scan_tilt_near_rad);
  std::printf("close sweep %d-%d cm, near sweep %d-%d cm\n", close_first, close_last, near_first,
              near_last);
  EXPECT_GT(close_first, 0);
  EXPECT_LT(close_first, near_first - 2);  // at least 3 cm nearer
  EXPECT_GE(close_last, near_first);       // and no gap up to the near sweep's view
}

StepEnv step_env(const EnvRig& g) {
  const Stance st = measure_stance(g.scenario, g.robot, g.config);
  StepEnvParams p;
  p.body_height_m = st.height_m;
  p.body_pitch_rad = st.pitch_rad;
  return StepEnv(g.scenario, g.model, g.config, p);
}

TEST(StepEnv, ATrialRepeatsForItsSeedAndTheNoiseFollowsTheSeed) {
  const EnvRig g = env_rig();
  const StepEnv env = step_env(g);
  const Start s{-1.0, -0.5, 0.3, 0.5, 0.2};
  const TrialResult a = env.run(g.hand, s, 5), b = env.run(g.hand, s, 5), c = env.run(g.hand, s, 6);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.final_x_m, b.final_x_m);
  EXPECT_EQ(a.outcome.sum_ball_px, b.outcome.sum_ball_px);
  EXPECT_NE(a.final_x_m, c.final_x_m);
}

// The hand-crafted FLC, ball ahead 1.2 m, three seeds: in both environments the robot walks
// up to the ball and ends in front of it, facing it, upright; in ODE it says STOP there in
// most runs. Not asked: that the step model stops too, nor that the two end within a few
// decimetres of each other run by run -- near the ball the hand FLC dithers between turns and
// whether it stops or walks on into the ball is chaotic in the last bits of the arithmetic
// (one seed stopped after 57 steps built by GCC and walked on into the ball built by clang).
// docs/learning.md compares the two environments over 100 starts.
TEST(Env, TheHandFlcClosesOnABallAheadInTheStepModelAndInOde) {
  const EnvRig g = env_rig();
  const StepEnv step = step_env(g);
  const OdeEnv ode(g.scenario, g.robot, g.config);
  const Start s{-1.0, 0.0, 0.0, 0.2, 0.0};
  int ode_arrived = 0;
  for (const uint64_t seed : {3, 4, 5}) {
    const TrialResult a = step.run(g.hand, s, seed), b = ode.run(g.hand, s, seed);
    for (const TrialResult* r : {&a, &b}) {
      SCOPED_TRACE(std::string(r == &a ? "step model" : "ODE") + ", seed " + std::to_string(seed));
      EXPECT_LT(r->final_dist_m, 0.6);  // from 1.2 m; the hand FLC stops at s Large (~0.45 m)
      EXPECT_LT(std::fabs(r->final_theta_rad), 25 * M_PI / 180);
      EXPECT_GT(r->steps, 5);
      EXPECT_GT(r->outcome.sum_ball_px, 100);
    }
    ode_arrived += b.arrived ? 1 : 0;
    EXPECT_FALSE(b.fell);
  }
  EXPECT_GE(ode_arrived, 2);
}

TEST(StepEnv, RejectsBadParams) {
  const EnvRig g = env_rig();
  StepEnvParams p;
  p.ticks_per_step = 0;
  EXPECT_THROW(StepEnv(g.scenario, g.model, g.config, p), std::invalid_argument);
  p = {};
  p.body_height_m = -1;
  EXPECT_THROW(StepEnv(g.scenario, g.model, g.config, p), std::invalid_argument);
}

// The block task's trials: shots from in front of the own goal that an empty goal concedes
// (each path crosses the line inside the mouth, at 0.25-0.6 m/s by the rolling resistance),
// the same for a seed; in ODE a trial's success is the run's (the shot kept out), and the
// approach region's excesses do not enter its payoff.
TEST(Env, TheBlockTasksShotsScoreIntoAnEmptyGoalAndTheOdeEnvJudgesTheSave) {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/block.toml", "");
  ASSERT_TRUE(s.scenario) << s.errors.at(0);
  const scenario::Scenario& sc = *s.scenario;
  const sim::FieldSpec& f = sc.world.field;
  const std::vector<Start> shots = random_shots(f, sc.world.ball, 9.81, 50, 7);
  ASSERT_EQ(shots.size(), 50u);
  const double decel = 5.0 / 7.0 * sc.world.ball.rolling_friction * 9.81 / sc.world.ball.radius_m;
  for (const Start& x : shots) {
    const double line = -f.length_m / 2;
    EXPECT_NEAR(x.x_m, line + 0.25, 1e-12);
    EXPECT_LT(x.ball_vx_m_s, 0);
    const double t = (line - x.ball_x_m) / x.ball_vx_m_s;  // along the straight path
    EXPECT_LT(std::fabs(x.ball_y_m + x.ball_vy_m_s * t), f.goal_width_m / 2 - 0.07 + 1e-9);
    const double v0 = std::hypot(x.ball_vx_m_s, x.ball_vy_m_s);
    const double d = v0 * t, end = std::sqrt(v0 * v0 - 2 * decel * d);
    EXPECT_GE(end, 0.25 - 1e-9);
    EXPECT_LE(end, 0.6 + 1e-9);
  }
  const std::vector<Start> again = random_shots(f, sc.world.ball, 9.81, 50, 7);
  EXPECT_EQ(again.back().ball_vy_m_s, shots.back().ball_vy_m_s);
  EXPECT_EQ(random_trials(sc, 3, 7).starts.at(2).ball_vx_m_s, shots.at(2).ball_vx_m_s);

  auto r = sim::load_robot(sc.model_path);
  ASSERT_TRUE(r.robot);
  auto fll = fuzzy::read_fll_file(sc.task.flc_path);
  ASSERT_TRUE(fll.spec);
  const auto block = behaviors::ApproachBall::build(*fll.spec, nullptr);
  ASSERT_TRUE(block);
  const OdeEnv env(sc, *r.robot, scenario::controller_config(sc));
  // A shot from 3 m out along the pitch's axis to cross the goal line `across` m to the
  // left, at 0.4 m/s.
  auto shot = [&](double across) {
    Start x;
    x.x_m = -f.length_m / 2 + 0.25;
    x.ball_x_m = -f.length_m / 2 + 3.0;
    const double d = std::hypot(3.0, across), v = std::sqrt(0.16 + 2 * decel * d);
    x.ball_vx_m_s = -v * 3.0 / d;
    x.ball_vy_m_s = v * across / d;
    return x;
  };
  const Start centre = shot(0);  // straight at the robot: kept out
  const TrialResult kept = env.run(*block, centre, 1);
  EXPECT_TRUE(kept.success);
  EXPECT_TRUE(kept.outcome.success);
  EXPECT_EQ(
      kept.outcome.dist_excess_mm + kept.outcome.theta_excess_deg + kept.outcome.alpha_excess_deg,
      0);
  // 0.22 m to the robot's left at the goal line: the robot standing lets it in.
  const Start wide = shot(0.22);
  auto stand_fll = fuzzy::read_fll_file(QF_SOURCE_DIR "/config/block_stand.fll");
  ASSERT_TRUE(stand_fll.spec);
  const TrialResult in =
      env.run(*behaviors::ApproachBall::build(*stand_fll.spec, nullptr), wide, 1);
  EXPECT_FALSE(in.success);
  EXPECT_FALSE(in.outcome.success);
}

}  // namespace
}  // namespace quadfuzz::learning
