#include "quadfuzz/learning/identify.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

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
      for (int tick = 0; tick < mc.gait.cycle_ticks && !fell; ++tick) {
        runtime::MotionInput in;
        in.utime = world.utime();
        in.command = runtime::StepCommandIn{in.utime, static_cast<int32_t>(seq++), command};
        world.set_targets(node.step(in).walk.joints);
        for (int k = 0; k < per_tick; ++k)
          world.step();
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
      }
      before = previous;
      previous = command;
    }
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace quadfuzz::learning
