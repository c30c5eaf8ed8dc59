#include "quadfuzz/learning/env.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include "errors.hpp"

#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/gait/gait_params.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/learning/ga.hpp"
#include "quadfuzz/learning/parallel.hpp"
#include "quadfuzz/runtime/actuation_delay.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::learning {
namespace {

constexpr double kDeg = 180 / M_PI;

// The learners' episodes run without the localisation filter: the pose steers nothing in
// the approach task, and the filter's update would cost every episode's every frame.
runtime::RobotConfig for_learning(runtime::RobotConfig c) {
  c.behavior.localiser.enabled = false;
  return c;
}

// Nor does the camera look for the field lines, which only the filter uses.
scenario::Scenario for_learning(scenario::Scenario s) {
  s.camera.line_columns = 0;
  return s;
}

void finish(TrialResult& r, const scenario::Scenario& sc, const sim::Truth& end) {
  const runtime::FinalState f = runtime::final_state(end, sc.world.field);
  r.final_x_m = end.body.translation().x();
  r.final_y_m = end.body.translation().y();
  r.final_heading_rad = end.heading_rad;
  r.final_ball_x_m = end.ball.x();
  r.final_ball_y_m = end.ball.y();
  r.final_dist_m = f.dist_m;
  r.final_theta_rad = f.theta_rad;
  r.final_alpha_rad = f.alpha_rad;
  r.success = !r.fell && runtime::in_success_region(sc.task, f);  // as run_lockstep decides
  r.outcome.steps = r.steps;
  r.outcome.final_theta_deg = f.theta_rad * kDeg;
  r.outcome.final_alpha_deg = f.alpha_rad * kDeg;
  r.outcome.final_ball_px = ball_px_at(sc.camera, sc.world.ball.radius_m, f.dist_m);
  score_success_test(r.outcome, sc.task, r.success, f.dist_m, f.theta_rad, f.alpha_rad);
}

// V(phi) of the planar exponential map: the chord of a constant-twist motion that turns by
// phi is V(phi) times the straight-line distance travelled.
Eigen::Matrix2d chord_matrix(double phi) {
  double s, c;
  if (std::fabs(phi) < 1e-9) {
    s = 1 - phi * phi / 6;
    c = phi / 2;
  } else {
    s = std::sin(phi) / phi;
    c = (1 - std::cos(phi)) / phi;
  }
  Eigen::Matrix2d v;
  v << s, -c, c, s;
  return v;
}

}  // namespace

std::vector<Start> random_starts(const sim::FieldSpec& field, int n, uint64_t seed) {
  constexpr double kMargin = 0.3, kMinDist = 0.5;
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * uniform01(rng); };
  const double hl = field.length_m / 2, hw = field.width_m / 2;
  std::vector<Start> out;
  for (int i = 0; i < n; ++i) {
    Start s;
    do {
      s.x_m = uniform(-hl + kMargin, hl - kMargin);
      s.y_m = uniform(-hw + kMargin, hw - kMargin);
      s.ball_x_m = uniform(-hl + kMargin, hl - 2 * kMargin);
      s.ball_y_m = uniform(-hw + kMargin, hw - kMargin);
    } while (std::hypot(s.ball_x_m - s.x_m, s.ball_y_m - s.y_m) < kMinDist);
    s.heading_rad = uniform(-M_PI, M_PI);
    out.push_back(s);
  }
  return out;
}

std::vector<Start> random_shots(const sim::FieldSpec& field, const sim::BallSpec& ball,
                                double gravity_m_s2, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * uniform01(rng); };
  const double decel = 5.0 / 7.0 * ball.rolling_friction * gravity_m_s2 / ball.radius_m;
  const double line = -field.length_m / 2, mouth = field.goal_width_m / 2 - 0.07;
  std::vector<Start> out;
  for (int i = 0; i < n; ++i) {
    Start s;
    s.x_m = line + 0.25;
    s.y_m = uniform(-0.1, 0.1);
    s.heading_rad = uniform(-10, 10) * M_PI / 180;
    s.ball_x_m = line + uniform(2.5, 4.0);
    s.ball_y_m = uniform(-1.0, 1.0);
    const double dx = line - s.ball_x_m, dy = uniform(-mouth, mouth) - s.ball_y_m;
    const double d = std::hypot(dx, dy), end = uniform(0.25, 0.6);
    const double v = std::sqrt(end * end + 2 * decel * d);
    s.ball_vx_m_s = v * dx / d;
    s.ball_vy_m_s = v * dy / d;
    out.push_back(s);
  }
  return out;
}

double ball_px_at(const sim::CameraSpec& camera, double ball_radius_m, double distance_m) {
  return camera.focal_px * 2 * ball_radius_m / std::fmax(distance_m, ball_radius_m);
}

scenario::Scenario at_start(const scenario::Scenario& scenario, const Start& s, uint64_t seed) {
  scenario::Scenario sc = scenario;
  sc.robot = {s.x_m, s.y_m, s.heading_rad};
  sc.ball = sim::Vec3(s.ball_x_m, s.ball_y_m, 0);
  sc.ball_velocity = sim::Vec3(s.ball_vx_m_s, s.ball_vy_m_s, 0);
  sc.world.seed = seed;
  return sc;
}

Stance measure_stance(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                      const runtime::RobotConfig& config, double settle_s) {
  runtime::MotionNode node(config.motion);
  sim::World world(robot, sc.world);
  world.reset(sc.robot, node.walk().stance_pose(), sc.ball);
  const int per_tick =
      sim::physics_steps_per_tick(sc.world.physics.step_s, config.motion.gait.tick_s);
  const int ticks = static_cast<int>(std::ceil(settle_s / config.motion.gait.tick_s));
  for (int k = 0; k < ticks; ++k) {
    runtime::MotionInput in;
    in.utime = world.utime();
    in.command = runtime::StepCommandIn{in.utime, k, gait::StepCommand::kStop};
    world.set_targets(node.step(in).walk.joints);
    for (int i = 0; i < per_tick; ++i)
      world.step();
  }
  const sim::Truth t = world.truth();
  return {t.body.translation().z(), t.pitch_rad};
}

sim::Pose camera_in_field(const Stance& stance, const behaviors::HeadGeometry& geom, double x,
                          double y, double heading, const behaviors::HeadAngles& head) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const Eigen::Matrix3d body_r =
      (AngleAxisd(heading, Vector3d::UnitZ()) * AngleAxisd(stance.pitch_rad, Vector3d::UnitY()))
          .toRotationMatrix();
  // The head chain (behaviors/perception.hpp): tilt about -y, pan about z, nod about -y.
  const behaviors::Point3 cp = behaviors::camera_position(geom, head);
  sim::Pose cam = sim::Pose::Identity();
  cam.linear() = body_r * (AngleAxisd(-head.tilt_rad, Vector3d::UnitY()) *
                           AngleAxisd(head.pan_rad, Vector3d::UnitZ()) *
                           AngleAxisd(-head.nod_rad, Vector3d::UnitY()))
                              .toRotationMatrix();
  cam.translation() = Vector3d(x, y, stance.height_m) + body_r * Vector3d(cp.x, cp.y, cp.z);
  return cam;
}

std::vector<std::string> StepEnvParams::validate() const {
  std::vector<std::string> e;
  if (ticks_per_step < 1 || ticks_per_step > 1000)
    e.push_back("step env: ticks_per_step: expected 1..1000");
  if (!(body_height_m > 0 && body_height_m < 1))
    e.push_back("step env: body_height_m: expected a height in (0, 1) m");
  if (!(std::fabs(body_pitch_rad) < 1))
    e.push_back("step env: body_pitch_rad: expected an angle in (-1, 1) rad");
  if (!(push_distance_m >= 0 && push_distance_m < 1))
    e.push_back("step env: push_distance_m: expected a distance in [0, 1) m");
  return e;
}

StepEnv::StepEnv(const scenario::Scenario& scenario, const StepModel& model,
                 const runtime::RobotConfig& config, const StepEnvParams& params)
    : Env(for_learning(scenario)), model_(model), config_(for_learning(config)), p_(params) {
  std::vector<std::string> e = p_.validate();
  for (const std::string& s : config_.validate())
    e.push_back("robot config: " + s);
  throw_if_any(e);
  gait::WalkEngine walk(config_.motion.model, config_.motion.gait);
  homes_ = walk.homes();
}

TrialResult StepEnv::run(const behaviors::ApproachBall& approach, const Start& st,
                         uint64_t seed) const {
  using gait::StepCommand;
  const scenario::Scenario& sc = scenario_;
  const gait::GaitParams& gp = config_.motion.gait;
  const int tps = p_.ticks_per_step;
  const double dt = gp.cycle_s() / tps;
  const behaviors::AttackerParams& ap = config_.behavior;
  behaviors::Attacker attacker(ap, approach);
  runtime::ActuationDelay delay(config_.delay_steps);
  std::mt19937_64 rng(seed);
  sim::Camera camera(sc.camera, sim::Camera::seed_for(seed));
  const behaviors::HeadGeometry& geom = ap.map.head;
  const double radius = sc.world.ball.radius_m;

  double x = st.x_m, y = st.y_m, heading = st.heading_rad;
  Eigen::Vector2d ball(st.ball_x_m, st.ball_y_m);
  behaviors::HeadAngles head{};  // the measured head: last tick's targets
  StepCommand executing = StepCommand::kStop, previous = StepCommand::kStop,
              before = StepCommand::kStop;
  // The gait's commanded (blended) velocity and the one before this cycle's blend; the
  // velocity of its paws on the ground (the body's, as the walk engine reports it).
  gait::BodyVelocity velocity{}, before_blend{}, stance{};
  const gait::PatternGenerator pattern(gp.cycle_ticks, gp.pattern);
  Eigen::Vector2d tick_move = Eigen::Vector2d::Zero();  // this step's motion per tick
  double tick_turn = 0;
  int64_t frames = 0;
  TrialResult res;
  const int64_t settle_ticks = static_cast<int64_t>(config_.settle_cycles) * tps;
  const int64_t max_ticks = std::llround(sc.seconds / dt);
  int64_t ticks = 0;
  for (int64_t k = 0; k < max_ticks; ++k) {
    const int64_t utime = std::llround(static_cast<double>(k) * dt * 1e6);
    const bool boundary = k % tps == 0;
    const bool decide = k >= settle_ticks && boundary;
    if (decide && sc.task.max_steps > 0 && res.steps >= sc.task.max_steps) break;
    behaviors::AttackerInput in;
    in.utime = utime;
    in.decide = decide;
    in.odometry = behaviors::odometry_over(stance, dt);
    in.commanded = behaviors::odometry_over(velocity, dt);
    if (decide && delay.steps() > 0 && ap.predict_pending)
      in.pending = runtime::pending_motion(gp, delay, velocity, homes_);
    if (utime >= camera.frame_utime(frames)) {
      const sim::Pose cam =
          camera_in_field({p_.body_height_m, p_.body_pitch_rad}, geom, x, y, heading, head);
      const sim::VisionReading v =
          camera.observe(cam, sim::Vec3(ball.x(), ball.y(), radius), radius, sc.world.field, utime);
      in.vision = runtime::vision_frame(v, head, frames++);
    }
    const behaviors::AttackerOutput out = attacker.step(in);
    if (decide) {
      ++res.steps;
      res.outcome.sum_ball_px += attacker.map().ball_px();
      executing = delay.push(out.command);
      res.arrived = res.arrived || attacker.record().done;
    }
    if (boundary) {  // a step begins: draw its displacement; the gait blends once a cycle
      const Eigen::Vector3d d = model_.sample(before, previous, executing, rng);
      before = previous;
      previous = executing;
      // The constant twist that ends at d after tps ticks, one tick of it.
      const Eigen::Vector2d straight = chord_matrix(d.z()).inverse() * d.head<2>();
      tick_turn = d.z() / tps;
      tick_move = chord_matrix(tick_turn) * straight / tps;
      before_blend = velocity;
      velocity = gait::blend_toward_command(gp, velocity, executing, homes_);
    }
    // This tick's paws on the ground (the robot's next tick reads them).
    stance =
        gait::stance_velocity(pattern, gp.duty, static_cast<int>((k % tps) * gp.cycle_ticks / tps),
                              before_blend, velocity);
    head = out.head;
    const double ch = std::cos(heading), sh = std::sin(heading);
    x += ch * tick_move.x() - sh * tick_move.y();
    y += sh * tick_move.x() + ch * tick_move.y();
    heading = behaviors::wrap_angle(heading + tick_turn);
    // The ball is pushed ahead of the body, out to the push distance.
    const Eigen::Vector2d rel = ball - Eigen::Vector2d(x, y);
    const double dist = rel.norm();
    if (dist < p_.push_distance_m && rel.dot(Eigen::Vector2d(ch, sh)) > 0 && dist > 1e-9)
      ball = Eigen::Vector2d(x, y) + rel * (p_.push_distance_m / dist);
    ticks = k + 1;
    if (res.arrived) break;
  }
  sim::Truth end;
  end.body = sim::Pose::Identity();
  end.body.translation() = Eigen::Vector3d(x, y, p_.body_height_m);
  end.heading_rad = heading;
  end.ball = sim::Vec3(ball.x(), ball.y(), radius);
  end.utime = std::llround(static_cast<double>(ticks) * dt * 1e6);
  res.sim_time_s = static_cast<double>(end.utime) * 1e-6;
  res.final_state = attacker.state();
  finish(res, sc, end);
  return res;
}

OdeEnv::OdeEnv(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
               const runtime::RobotConfig& config)
    : Env(for_learning(scenario)), robot_(robot), config_(for_learning(config)) {}

TrialResult OdeEnv::run(const behaviors::ApproachBall& approach, const Start& st,
                        uint64_t seed) const {
  runtime::RunOptions opt;
  opt.record_samples = true;
  const scenario::Scenario sc = at_start(scenario_, st, seed);
  return trial_result(runtime::run_lockstep(sc, robot_, config_, approach, opt), sc);
}

std::vector<TrialResult> Env::run_batch(size_t n, const TrialFn& trial, int threads) const {
  if (batch_) {
    std::vector<TrialResult> r = batch_(n, trial);
    if (r.size() != n)
      throw std::runtime_error("a batch of " + std::to_string(n) + " trials returned " +
                               std::to_string(r.size()) + " results");
    return r;
  }
  std::vector<TrialResult> r(n);
  parallel_for(n, thread_safe() ? threads : 1, [&](size_t i) { r[i] = trial(i); });
  return r;
}

nlohmann::json trial_to_json(const TrialResult& t) {
  const TrialOutcome& o = t.outcome;
  return {{"sum_ball_px", o.sum_ball_px},
          {"outcome_steps", o.steps},
          {"final_theta_deg", o.final_theta_deg},
          {"final_alpha_deg", o.final_alpha_deg},
          {"final_ball_px", o.final_ball_px},
          {"outcome_success", o.success},
          {"dist_excess_mm", o.dist_excess_mm},
          {"theta_excess_deg", o.theta_excess_deg},
          {"alpha_excess_deg", o.alpha_excess_deg},
          {"steps", t.steps},
          {"arrived", t.arrived},
          {"fell", t.fell},
          {"success", t.success},
          {"final_state", static_cast<int>(t.final_state)},
          {"final_dist_m", t.final_dist_m},
          {"final_theta_rad", t.final_theta_rad},
          {"final_alpha_rad", t.final_alpha_rad},
          {"final_x_m", t.final_x_m},
          {"final_y_m", t.final_y_m},
          {"final_heading_rad", t.final_heading_rad},
          {"final_ball_x_m", t.final_ball_x_m},
          {"final_ball_y_m", t.final_ball_y_m},
          {"sim_time_s", t.sim_time_s}};
}

TrialResult trial_from_json(const nlohmann::json& j) {
  TrialResult t;
  TrialOutcome& o = t.outcome;
  j.at("sum_ball_px").get_to(o.sum_ball_px);
  j.at("outcome_steps").get_to(o.steps);
  j.at("final_theta_deg").get_to(o.final_theta_deg);
  j.at("final_alpha_deg").get_to(o.final_alpha_deg);
  j.at("final_ball_px").get_to(o.final_ball_px);
  j.at("outcome_success").get_to(o.success);
  j.at("dist_excess_mm").get_to(o.dist_excess_mm);
  j.at("theta_excess_deg").get_to(o.theta_excess_deg);
  j.at("alpha_excess_deg").get_to(o.alpha_excess_deg);
  j.at("steps").get_to(t.steps);
  j.at("arrived").get_to(t.arrived);
  j.at("fell").get_to(t.fell);
  j.at("success").get_to(t.success);
  t.final_state = static_cast<behaviors::State>(j.at("final_state").get<int>());
  j.at("final_dist_m").get_to(t.final_dist_m);
  j.at("final_theta_rad").get_to(t.final_theta_rad);
  j.at("final_alpha_rad").get_to(t.final_alpha_rad);
  j.at("final_x_m").get_to(t.final_x_m);
  j.at("final_y_m").get_to(t.final_y_m);
  j.at("final_heading_rad").get_to(t.final_heading_rad);
  j.at("final_ball_x_m").get_to(t.final_ball_x_m);
  j.at("final_ball_y_m").get_to(t.final_ball_y_m);
  j.at("sim_time_s").get_to(t.sim_time_s);
  return t;
}

TrialResult trial_result(const runtime::RunResult& r, const scenario::Scenario& sc) {
  TrialResult res;
  res.steps = r.steps;
  res.arrived = r.arrived;
  res.fell = r.fell;
  for (const runtime::StepSample& s : r.samples)
    res.outcome.sum_ball_px += s.ball_px;
  res.sim_time_s = r.sim_time_s;
  res.final_state = r.last_record.state;  // the FSM's at its last decision
  finish(res, sc, r.end);
  if (sc.task.kind == scenario::TaskSpec::Kind::kBlock) {
    // The shot kept out (run_lockstep's verdict); no approach region to fall short of.
    res.success = res.outcome.success = r.success;
    res.outcome.dist_excess_mm = res.outcome.theta_excess_deg = res.outcome.alpha_excess_deg = 0;
  }
  return res;
}

}  // namespace quadfuzz::learning
