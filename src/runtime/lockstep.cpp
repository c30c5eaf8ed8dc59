#include "quadfuzz/runtime/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/truth_t.hpp>

#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/sim_body.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"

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

void judge(RunResult& r, const scenario::TaskSpec& task) noexcept {
  switch (task.kind) {
    case scenario::TaskSpec::Kind::kWalk:
      r.success = !r.fell;
      break;
    case scenario::TaskSpec::Kind::kAttack:
      r.success = r.scored;
      break;
    case scenario::TaskSpec::Kind::kApproach:
      r.success = !r.fell && in_success_region(task, r.final);
      break;
    case scenario::TaskSpec::Kind::kDribble:
      r.success = !r.fell && r.arrived;
      break;
    case scenario::TaskSpec::Kind::kBlock:  // the shot over (at rest or out), not in
      r.success = !r.fell && r.arrived && !r.conceded;
      break;
    case scenario::TaskSpec::Kind::kIntercept:
    case scenario::TaskSpec::Kind::kPass:
      r.success = !r.fell && r.arrived;
      break;
  }
}

bool task_over(const scenario::TaskSpec& task, bool scored, bool arrived, bool fell,
               bool out_of_play) noexcept {
  using Kind = scenario::TaskSpec::Kind;
  // With kick-offs neither a goal nor a ball out of play is the end: the body puts the ball
  // back on its spot.
  return (task.kind == Kind::kAttack && (scored || out_of_play) && !task.kickoffs) ||
         (task.kind == Kind::kPass && out_of_play) ||
         ((task.kind == Kind::kApproach || task.kind == Kind::kDribble ||
           task.kind == Kind::kBlock || task.kind == Kind::kIntercept ||
           task.kind == Kind::kPass) &&
          arrived) ||
         (task.kind != Kind::kWalk && fell);
}

namespace {

// The lockstep runner's side of the body: the controller in this process, every message
// into the log.
class LockstepDriver {
 public:
  LockstepDriver(const scenario::Scenario& sc, const RobotConfig& config,
                 const behaviors::ApproachBall& approach, const RunOptions& opt)
      : task_(sc.task),
        config_(config),
        opt_(opt),
        log_(opt.log_path, nullptr),
        ctl_(std::make_unique<RobotController>(config, approach, opt.task_flc)) {}

  const RobotController& controller() const { return *ctl_; }
  std::vector<StepSample>& samples() { return samples_; }
  bool arrived() const { return arrived_; }
  bool conceded() const { return conceded_; }
  bool out_of_play() const { return out_of_play_; }
  double ball_to_robot_min_m() const { return ball_robot_min_m_; }
  double ball_to_target_min_m() const { return ball_target_min_m_; }
  void attach(const SimBody& body) { body_ = &body; }

  void vision(const vision_t& m) {
    log_.publish(channels::kVision, m);
    pending_ = from_message(m);
  }

  TickTargets targets(const joint_state_t& js, gait::JointArray& targets) {
    const int64_t now = js.utime;
    log_.publish(channels::kJointState, js);
    if (task_.max_steps > 0 && ctl_->decisions() >= task_.max_steps &&
        ctl_->ticks() % config_.motion.gait.cycle_ticks == 0)
      return TickTargets::kEnd;  // the budget is spent: end at the next step boundary
    RobotInput in;
    in.utime = now;
    in.vision = pending_;
    pending_.reset();
    in.accel_m_s2 = {js.accel_m_s2[0], js.accel_m_s2[1], js.accel_m_s2[2]};
    const RobotOutput out = ctl_->step(in);
    const bool pass = task_.kind == scenario::TaskSpec::Kind::kPass;
    if ((task_.kind == scenario::TaskSpec::Kind::kDribble || pass) && body_) {
      const sim::Truth& t = body_->truth();
      const double d = std::hypot(t.ball.x() - task_.target_x_m, t.ball.y() - task_.target_y_m);
      if (ball_target_min_m_ < 0 || d < ball_target_min_m_) ball_target_min_m_ = d;
      // A pass arrives kicked: the robot away from the ball.
      const bool released =
          !pass || (t.ball - t.body.translation()).head<2>().norm() >= task_.release_m;
      arrived_ = arrived_ || (d <= task_.target_radius_m && released);
    }
    if (task_.kind == scenario::TaskSpec::Kind::kBlock && body_) judge_shot(now);
    if ((task_.kind == scenario::TaskSpec::Kind::kAttack || pass) && !task_.kickoffs && body_ &&
        !body_->truth().scored)
      out_of_play_ = out_of_play_ || sim::ball_out_of_play(body_->world().spec().field,
                                                           body_->world().spec().ball.radius_m,
                                                           body_->truth().ball);
    if (task_.kind == scenario::TaskSpec::Kind::kIntercept && body_) {
      const sim::Truth& t = body_->truth();
      const double d = (t.ball - t.body.translation()).head<2>().norm();
      if (ball_robot_min_m_ < 0 || d < ball_robot_min_m_) ball_robot_min_m_ = d;
      arrived_ = arrived_ || d <= task_.meet_radius_m;
    }
    targets = out.motion.walk.joints;
    for (double q : targets)
      if (!std::isfinite(q)) {
        ++nonfinite_targets_;
        break;
      }
    log_.publish(channels::kStepCommand, to_message(out.sent));
    log_.publish(channels::kJointTargets, to_message(now, out.sent.seq, out.motion.walk));
    if (out.decided && !config_.fixed_command) {
      const behaviors::DecisionRecord& r = ctl_->attacker().record();
      log_.publish(channels::kBehavior, to_message(r, 0));
      if (task_.kind == scenario::TaskSpec::Kind::kApproach) arrived_ = arrived_ || r.done;
      if (ctl_->attacker().localiser().enabled()) judge_pose(r.pose, now);
    }
    if (out.decided && opt_.record_samples) record(js, now, out.decided_command);
    return TickTargets::kSet;
  }

  void truth(const truth_t& m) { log_.publish(channels::kTruth, m); }

  bool ended(const RunResult& r) const {
    return opt_.stop_at_end && task_over(task_, r.scored, arrived_, r.fell, out_of_play_);
  }
  int64_t nonfinite_targets() const { return nonfinite_targets_; }

  RunResult::Localisation localisation() const { return pose_judge_.result(); }

 private:
  // The controller's pose against the truth at a decision; after a kidnap, the recovery.
  void judge_pose(const localisation::PoseEstimate& e, int64_t now) {
    const sim::Truth& t = body_->truth();
    pose_judge_.judge(e.x_m, e.y_m, e.heading_rad,
                      {t.body.translation().x(), t.body.translation().y(), t.heading_rad},
                      body_->result().kidnapped_at_s, now);
  }

  // The block task's shot: in the own goal (the field is symmetric: the opponent goal's test
  // on the ball turned half round), out of play, or at rest for task.rest_s.
  void judge_shot(int64_t now) {
    const sim::Truth& t = body_->truth();
    const sim::WorldSpec& w = body_->world().spec();
    const double r = w.ball.radius_m;
    if (sim::ball_in_goal(w.field, r, sim::Vec3(-t.ball.x(), -t.ball.y(), t.ball.z()))) {
      conceded_ = arrived_ = true;
      return;
    }
    if (sim::ball_out_of_play(w.field, r, t.ball)) arrived_ = true;
    if (t.ball_velocity.head<2>().norm() >= task_.rest_speed_m_s) {
      rest_since_us_ = -1;
      return;
    }
    if (rest_since_us_ < 0) rest_since_us_ = now;
    if (static_cast<double>(now - rest_since_us_) * 1e-6 >= task_.rest_s) arrived_ = true;
  }

  void record(const joint_state_t& js, int64_t now, gait::StepCommand command) {
    const sim::Truth& t = body_->truth();
    StepSample s;
    s.utime = now;
    s.step = ctl_->decisions();
    s.x_m = t.body.translation().x();
    s.y_m = t.body.translation().y();
    s.heading_rad = body_->result().start.heading_rad + body_->heading_change_rad();
    s.ball_x_m = t.ball.x();
    s.ball_y_m = t.ball.y();
    s.pan_rad = js.position_rad[gait::kHeadPan];
    s.tilt_rad = js.position_rad[gait::kHeadTilt];
    s.state = ctl_->attacker().state();
    s.command = command;
    const behaviors::LocalMap& map = ctl_->attacker().map();
    s.map_ball_known = map.ball().known;
    s.map_goal_known = map.goal().known;
    s.map_ball_dist_m = map.ball().distance_m();
    s.map_ball_bearing_rad = map.ball().bearing_rad();
    s.map_goal_bearing_rad = map.goal().bearing_rad();
    s.ball_px = map.ball_px();
    const localisation::PoseEstimate& e = ctl_->attacker().record().pose;
    s.pose_x_m = e.x_m;
    s.pose_y_m = e.y_m;
    s.pose_heading_rad = e.heading_rad;
    s.pose_sigma_m = e.sigma_m;
    samples_.push_back(s);
  }

  const scenario::TaskSpec& task_;
  const RobotConfig& config_;
  const RunOptions& opt_;
  LogPublisher log_;
  std::unique_ptr<RobotController> ctl_;
  const SimBody* body_ = nullptr;
  std::optional<behaviors::VisionFrame> pending_;
  std::vector<StepSample> samples_;
  bool arrived_ = false, conceded_ = false, out_of_play_ = false;
  int64_t rest_since_us_ = -1;    // block: the ball slower than task.rest_speed since
  double ball_robot_min_m_ = -1;  // intercept: the ball's closest approach to the body
  double ball_target_min_m_ = -1;
  int64_t nonfinite_targets_ = 0;
  PoseJudge pose_judge_;
};

}  // namespace

void PoseJudge::judge(double x_m, double y_m, double heading_rad, const sim::RobotPose2D& truth,
                      double kidnapped_at_s, int64_t now) {
  const double err = std::hypot(x_m - truth.x_m, y_m - truth.y_m);
  const double heading_err = std::fabs(std::remainder(heading_rad - truth.heading_rad, 2 * M_PI));
  err_m_.push_back(err);
  heading_err_rad_.push_back(heading_err);
  if (kidnapped_at_s >= 0 && recovery_s_ < 0 && err < 0.3 && heading_err < 15 * M_PI / 180)
    recovery_s_ = static_cast<double>(now) * 1e-6 - kidnapped_at_s;
}

RunResult::Localisation PoseJudge::result() const {
  auto pick = [](std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  };
  RunResult::Localisation l;
  l.samples = static_cast<int32_t>(err_m_.size());
  l.median_m = pick(err_m_, 0.5);
  l.p95_m = pick(err_m_, 0.95);
  l.median_heading_rad = pick(heading_err_rad_, 0.5);
  l.p95_heading_rad = pick(heading_err_rad_, 0.95);
  l.recovery_s = recovery_s_;
  return l;
}

RunResult run_lockstep(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                       const RobotConfig& config, const behaviors::ApproachBall& approach,
                       const RunOptions& opt) {
  LockstepDriver driver(sc, config, approach, opt);
  SimBody body(sc, robot, driver.controller().motion().walk().stance_pose(),
               config.motion.gait.tick_s);
  driver.attach(body);
  const auto t0 = std::chrono::steady_clock::now();
  Histogram tick_ns(1000);  // 1 us bins
  const auto progress_us = static_cast<int64_t>(std::llround(opt.progress_every_s * 1e6));
  int64_t next_progress_us = progress_us;
  for (bool running = true; running;) {
    const int64_t a = monotonic_ns();
    running = body.tick(driver);
    tick_ns.record(monotonic_ns() - a);
    if (opt.progress && progress_us > 0 && body.world().utime() >= next_progress_us) {
      next_progress_us += progress_us;
      opt.progress(body.result());
    }
  }
  RunResult res = body.finish(t0);
  res.nonfinite_targets = driver.nonfinite_targets();
  res.tilt_trips = driver.controller().tilt_trips();
  res.loc = driver.localisation();
  res.tick_p50_us = static_cast<double>(tick_ns.percentile(0.5)) * 1e-3;
  res.tick_p99_us = static_cast<double>(tick_ns.percentile(0.99)) * 1e-3;
  res.tick_max_us = static_cast<double>(tick_ns.max_ns()) * 1e-3;
  res.arrived = driver.arrived();
  res.conceded = driver.conceded();
  res.out_of_play = driver.out_of_play();
  res.ball_to_robot_min_m = driver.ball_to_robot_min_m();
  res.ball_to_target_min_m = driver.ball_to_target_min_m();
  res.steps = driver.controller().decisions();
  res.samples = std::move(driver.samples());
  res.motion = driver.controller().motion().counters();
  res.last_record = driver.controller().attacker().record();
  judge(res, sc.task);
  return res;
}

}  // namespace quadfuzz::runtime
