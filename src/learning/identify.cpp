#include "quadfuzz/learning/identify.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::learning {
namespace {

struct Pose2 {
  double x = 0, y = 0, heading = 0;
};

Pose2 pose_of(const sim::Truth& t) {
  return {t.body.translation().x(), t.body.translation().y(), t.heading_rad};
}

// b relative to a, in a's frame.
Eigen::Vector3d displacement(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.heading), s = std::sin(a.heading);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.heading - a.heading, 2 * M_PI)};
}

// The least-squares A of d ~ A o over the recorded steps, and the residuals' RMS.
OdometryFit fit_odometry(const std::vector<Eigen::Vector3d>& odo,
                         const std::vector<Eigen::Vector3d>& truth) {
  OdometryFit f;
  f.steps = static_cast<int>(odo.size());
  if (odo.empty()) return f;
  Eigen::Matrix3d oo = Eigen::Matrix3d::Zero(), do_ = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < odo.size(); ++i) {
    oo += odo[i] * odo[i].transpose();
    do_ += truth[i] * odo[i].transpose();
  }
  // Too few kinds of step (a model of one command) leave oo singular: keep A = I.
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(oo);
  if (lu.rank() == 3) f.matrix = do_ * lu.inverse();
  for (size_t i = 0; i < odo.size(); ++i) {
    f.rms_raw += (truth[i] - odo[i]).cwiseAbs2();
    f.rms_fitted += (truth[i] - f.matrix * odo[i]).cwiseAbs2();
  }
  const double n = static_cast<double>(odo.size());
  f.rms_raw = (f.rms_raw / n).cwiseSqrt();
  f.rms_fitted = (f.rms_fitted / n).cwiseSqrt();
  return f;
}

}  // namespace

IdentifyResult identify(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                        const IdentifyOptions& o) {
  if (o.steps < 1 || o.steps_per_run < 1 || o.settle_cycles < 0)
    throw std::invalid_argument("identify: steps and steps_per_run must be >= 1");
  if (o.order != 1 && o.order != 2) throw std::invalid_argument("identify: order must be 1 or 2");
  runtime::MotionConfig mc;
  mc.gait = o.gait;
  if (const auto e = mc.validate(); !e.empty()) throw std::invalid_argument("identify: " + e[0]);
  const int per_tick = sim::physics_steps_per_tick(sc.world.physics.step_s, mc.gait.tick_s);
  sim::WorldSpec ws = sc.world;
  ws.seed = o.seed;
  sim::World world(robot, ws);
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<int> pick(0, gait::kNumStepCommands - 1);
  const sim::Vec3 ball_away(sc.robot.x_m + 50, sc.robot.y_m + 50, 0);  // out of the way
  IdentifyResult res;
  const auto t0 = std::chrono::steady_clock::now();
  int recorded = 0;
  int64_t seq = 0;
  std::vector<Eigen::Vector3d> stance_steps, commanded_steps, true_steps;
  while (recorded < o.steps) {
    runtime::MotionNode node(mc);
    world.reset(sc.robot, node.walk().stance_pose(), ball_away);
    ++res.runs;
    gait::StepCommand before = gait::StepCommand::kStop, previous = gait::StepCommand::kStop;
    bool fell = false;
    for (int cycle = 0; cycle < o.settle_cycles + o.steps_per_run && recorded < o.steps && !fell;
         ++cycle) {
      const bool settling = cycle < o.settle_cycles;
      const auto command =
          settling ? gait::StepCommand::kStop : static_cast<gait::StepCommand>(pick(rng));
      const Pose2 start = pose_of(world.truth());
      behaviors::Odometry stance, commanded;  // the odometries over this step
      for (int tick = 0; tick < mc.gait.cycle_ticks && !fell; ++tick) {
        runtime::MotionInput in;
        in.utime = world.utime();
        in.command = runtime::StepCommandIn{in.utime, static_cast<int32_t>(seq++), command};
        const runtime::MotionOutput out = node.step(in);
        world.set_targets(out.walk.joints);
        for (int k = 0; k < per_tick; ++k)
          world.step();
        // The velocities this tick executed, as the robot's odometry takes them.
        stance = behaviors::followed_by(
            stance, behaviors::odometry_over(out.walk.stance_velocity, mc.gait.tick_s));
        commanded = behaviors::followed_by(
            commanded, behaviors::odometry_over(out.walk.velocity, mc.gait.tick_s));
        fell = world.truth().fell || world.diverged();
      }
      res.sim_time_s += mc.gait.cycle_s();
      if (fell) {
        ++res.falls;  // this step is dropped; start again
        break;
      }
      if (!settling) {
        const Eigen::Vector3d d = displacement(start, pose_of(world.truth()));
        if (o.order == 2)
          res.model.add(before, previous, command, d);
        else
          res.model.add(previous, command, d);
        ++recorded;
        stance_steps.emplace_back(stance.dx_m, stance.dy_m, stance.dtheta_rad);
        commanded_steps.emplace_back(commanded.dx_m, commanded.dy_m, commanded.dtheta_rad);
        true_steps.push_back(d);
      }
      before = previous;
      previous = command;
    }
  }
  res.stance_odometry = fit_odometry(stance_steps, true_steps);
  res.commanded_odometry = fit_odometry(commanded_steps, true_steps);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace quadfuzz::learning
