#include "quadfuzz/runtime/lockstep.hpp"

#include <lcm/lcm.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/truth_t.hpp>
#include <stdexcept>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"
#include "quadfuzz/sim/camera.hpp"

namespace quadfuzz::runtime {

double HeadingUnwrap::update(double h) {
  total_ += behaviors::wrap_angle(h - last_);
  last_ = h;
  return total_;
}

FinalState final_state(const sim::Truth& t, const sim::FieldSpec& field) {
  const Eigen::Vector2d body = t.body.translation().head<2>();
  const Eigen::Vector2d to_ball = t.ball.head<2>() - body;
  const Eigen::Vector2d to_goal = Eigen::Vector2d(field.length_m / 2, 0) - body;
  const double ball_dir = std::atan2(to_ball.y(), to_ball.x());
  return {to_ball.norm(), behaviors::wrap_angle(ball_dir - t.heading_rad),
          behaviors::wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - ball_dir)};
}

bool in_success_region(const scenario::TaskSpec& task, const FinalState& s) noexcept {
  return s.dist_m <= task.success_dist_m && std::fabs(s.theta_rad) <= task.success_theta_rad &&
         std::fabs(s.alpha_rad) <= task.success_alpha_rad;
}

void track_truth(RunResult& r, HeadingUnwrap& heading, const sim::Truth& t) {
  heading.update(t.heading_rad);
  r.fell = r.fell || t.fell;
  r.scored = r.scored || t.scored;
  if (r.first_motion_s < 0 &&
      (t.body.translation() - r.start.body.translation()).head<2>().norm() > 0.005)
    r.first_motion_s = static_cast<double>(t.utime) * 1e-6;
}

RunResult run_lockstep(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                       const RobotConfig& config, const behaviors::ApproachBall& approach,
                       const RunOptions& opt) {
  LogPublisher log(opt.log_path, nullptr);
  const sim::WorldSpec& spec = sc.world;
  auto world = std::make_unique<sim::World>(robot, spec);
  auto ctl = std::make_unique<RobotController>(config, approach);
  sim::Camera camera(sc.camera, spec.seed ^ 0x9e3779b97f4a7c15ull);
  world->reset(sc.robot, ctl->motion().walk().stance_pose(), sc.ball);

  const double step = spec.physics.step_s;
  const int per_tick = sim::physics_steps_per_tick(step, config.motion.gait.tick_s);
  const int truth_every = truth_every_steps(step);
  const int64_t steps = static_cast<int64_t>(std::llround(sc.seconds / step));
  const scenario::TaskSpec& task = sc.task;
  RunResult res;
  res.start = world->truth();
  HeadingUnwrap heading(res.start.heading_rad);
  std::optional<behaviors::VisionFrame> pending;
  const auto t0 = std::chrono::steady_clock::now();
  bool over = false;
  for (int64_t k = 0; k < steps && !over; ++k) {
    const int64_t now = world->utime();
    if (now >= camera.frame_utime(res.vision_frames)) {
      const vision_t vm = capture_vision(camera, *world, res.vision_frames);
      log.publish(channels::kVision, vm);
      pending = from_message(vm);
      ++res.vision_frames;
    }
    if (k % per_tick == 0) {
      const sim::JointState js = world->joints();
      log.publish(channels::kJointState, joint_state_message(now, js));
      if (task.max_steps > 0 && ctl->decisions() >= task.max_steps &&
          ctl->ticks() % config.motion.gait.cycle_ticks == 0)
        break;  // the budget is spent: end at the next step boundary
      RobotInput in;
      in.utime = now;
      in.vision = pending;
      pending.reset();
      const RobotOutput out = ctl->step(in);
      world->set_targets(out.motion.walk.joints);
      log.publish(channels::kStepCommand, to_message(out.sent));
      log.publish(channels::kJointTargets, to_message(now, out.sent.seq, out.motion.walk));
      if (out.decided && !config.fixed_command) {
        const behaviors::DecisionRecord& r = ctl->attacker().record();
        log.publish(channels::kBehavior, to_message(r, 0));
        res.arrived = res.arrived || r.done;
      }
      if (out.decided && opt.record_samples) {
        const sim::Truth t = world->truth();
        StepSample s;
        s.utime = now;
        s.step = ctl->decisions();
        s.x_m = t.body.translation().x();
        s.y_m = t.body.translation().y();
        s.heading_rad = res.start.heading_rad + heading.change_rad();
        s.ball_x_m = t.ball.x();
        s.ball_y_m = t.ball.y();
        s.pan_rad = js.position_rad[gait::kHeadPan];
        s.tilt_rad = js.position_rad[gait::kHeadTilt];
        s.state = ctl->attacker().state();
        s.command = out.decided_command;
        const behaviors::LocalMap& map = ctl->attacker().map();
        s.map_ball_known = map.ball().known;
        s.map_goal_known = map.goal().known;
        s.map_ball_dist_m = map.ball().distance_m();
        s.map_ball_bearing_rad = map.ball().bearing_rad();
        s.map_goal_bearing_rad = map.goal().bearing_rad();
        s.ball_px = map.ball_px();
        res.samples.push_back(s);
      }
    }
    world->step();
    const sim::Truth t = world->truth();
    track_truth(res, heading, t);
    if (k % truth_every == 0) log.publish(channels::kTruth, truth_message(t));
    if (world->diverged())
      throw std::runtime_error("the simulation diverged at " +
                               std::to_string(static_cast<double>(world->utime()) * 1e-6) + " s");
    if (opt.stop_at_end) {
      const bool ended = (task.kind == scenario::TaskSpec::Kind::kAttack && res.scored) ||
                         (task.kind == scenario::TaskSpec::Kind::kApproach && res.arrived) ||
                         (task.kind != scenario::TaskSpec::Kind::kWalk && res.fell);
      over = ended;
    }
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.end = world->truth();
  res.sim_time_s = static_cast<double>(world->utime()) * 1e-6;
  res.steps = ctl->decisions();
  res.heading_change_rad = heading.change_rad();
  res.final = final_state(res.end, spec.field);
  res.motion = ctl->motion().counters();
  res.last_record = ctl->attacker().record();
  switch (task.kind) {
    case scenario::TaskSpec::Kind::kWalk:
      res.success = !res.fell;
      break;
    case scenario::TaskSpec::Kind::kAttack:
      res.success = res.scored;
      break;
    case scenario::TaskSpec::Kind::kApproach:
      res.success = !res.fell && in_success_region(task, res.final);
      break;
  }
  return res;
}

}  // namespace quadfuzz::runtime
