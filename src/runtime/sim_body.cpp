#include "quadfuzz/runtime/sim_body.hpp"

#include <cmath>
#include <stdexcept>

#include "quadfuzz/runtime/sim_messages.hpp"

namespace quadfuzz::runtime {

SimBody::SimBody(const scenario::Scenario& sc, const sim::RobotDescription& robot,
                 const gait::JointArray& stance, double tick_s)
    : field_(sc.world.field),
      kickoffs_(sc.task.kind == scenario::TaskSpec::Kind::kAttack && sc.task.kickoffs),
      kickoff_spot_(sc.ball),
      world_(std::make_unique<sim::World>(robot, sc.world)),
      camera_(sc.camera, sim::Camera::seed_for(sc.world.seed)),
      faults_(sc.faults, sc.world.seed),
      per_tick_(sim::physics_steps_per_tick(sc.world.physics.step_s, tick_s)),
      truth_every_(truth_every_steps(sc.world.physics.step_s)),
      steps_(static_cast<int64_t>(std::llround(sc.seconds / sc.world.physics.step_s))),
      heading_(0),
      steady_from_(steps_ / 2),
      kidnap_at_us_(sc.faults.kidnap_at_s < 0
                        ? -1
                        : static_cast<int64_t>(std::llround(sc.faults.kidnap_at_s * 1e6))),
      kidnap_to_{sc.faults.kidnap_x_m, sc.faults.kidnap_y_m, sc.faults.kidnap_heading_rad} {
  world_->reset(sc.robot, stance, sc.ball);
  if (sc.ball_velocity.squaredNorm() > 0) world_->kick_ball(sc.ball_velocity);  // a shot
  targets_ = stance;
  result_.start = truth_ = world_->truth();
  heading_ = HeadingUnwrap(result_.start.heading_rad);
}

bool SimBody::step() {
  if (kidnap_at_us_ >= 0 && world_->utime() >= kidnap_at_us_) {
    world_->place_robot(kidnap_to_);
    result_.kidnapped_at_s = static_cast<double>(world_->utime()) * 1e-6;
    kidnap_at_us_ = -1;
    truth_ = world_->truth();
    heading_ = HeadingUnwrap(truth_.heading_rad);  // the drift counts from here
  }
  const Eigen::Vector3d before = truth_.body.translation();
  world_->step();
  truth_ = world_->truth();
  track_truth(result_, heading_, truth_);
  if (kickoffs_) kick_off_when_due();
  if (k_ == steady_from_) {
    steady_heading0_ = heading_.change_rad();
    steady_utime0_ = world_->utime();
  } else if (k_ > steady_from_) {
    const Eigen::Vector3d d = truth_.body.translation() - before;
    const double c = std::cos(truth_.heading_rad), s = std::sin(truth_.heading_rad);
    steady_path_m_ += d.x() * c + d.y() * s;
    steady_side_m_ += -d.x() * s + d.y() * c;
  }
  return k_++ % truth_every_ == 0;
}

void SimBody::kick_off_when_due() {
  if (!kickoff_due_ && truth_.scored) {
    ++result_.goals;
    result_.goal_times_s.push_back(static_cast<double>(truth_.utime) * 1e-6);
    kickoff_due_ = true;
  } else if (!kickoff_due_ &&
             sim::ball_out_of_play(field_, world_->spec().ball.radius_m, truth_.ball)) {
    ++result_.outs;
    kickoff_due_ = true;
  }
  if (kickoff_due_ && world_->place_ball(kickoff_spot_)) kickoff_due_ = false;
}

RunResult SimBody::finish(std::chrono::steady_clock::time_point started) const {
  if (world_->diverged())
    throw std::runtime_error("the simulation diverged at " +
                             std::to_string(static_cast<double>(world_->utime()) * 1e-6) + " s");
  RunResult r = result_;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  r.end = world_->truth();
  r.sim_time_s = static_cast<double>(world_->utime()) * 1e-6;
  r.heading_change_rad = heading_.change_rad();
  const double steady_s = static_cast<double>(world_->utime() - steady_utime0_) * 1e-6;
  if (k_ > steady_from_ + 1 && steady_s > 0) {
    r.steady_forward_m_s = steady_path_m_ / steady_s;
    r.steady_sideways_m_s = steady_side_m_ / steady_s;
    r.steady_turn_rad_s = (r.heading_change_rad - steady_heading0_) / steady_s;
  }
  r.final = final_state(r.end, field_);
  r.faults = faults_.counters();
  return r;
}

}  // namespace quadfuzz::runtime
