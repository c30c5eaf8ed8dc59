#include "quadfuzz/learning/diagnosis.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::learning {
namespace {

using gait::StepCommand;

// The command that undoes c (turns, arcs and side steps; forward and backward).
StepCommand opposite(StepCommand c) noexcept {
  c = gait::walks_as(c);
  if (c == StepCommand::kMoveForward) return StepCommand::kBackward;
  if (c == StepCommand::kBackward) return StepCommand::kMoveForward;
  if (c == StepCommand::kStop || gait::is_kick(c)) return StepCommand::kStop;
  return gait::mirror(c);  // the turns, arcs and side steps: the other way
}

// Within this of the ball, the ball's motion is the robot's doing (a push or a knock).
constexpr double kPushReachM = 0.30;
// A ball pushed farther than this: a "far" ending is the push's.
constexpr double kFarPushM = 0.5;

}  // namespace

const char* to_string(RunClass c) noexcept {
  switch (c) {
    case RunClass::kSuccess:
      return "success";
    case RunClass::kFell:
      return "fell";
    case RunClass::kLostBall:
      return "lost_ball";
    case RunClass::kFar:
      return "far";
    case RunClass::kFarPushed:
      return "far_pushed";
    case RunClass::kNotFacing:
      return "not_facing";
    case RunClass::kWrongSide:
      return "wrong_side";
    case RunClass::kOutOfSteps:
      return "out_of_steps";
    case RunClass::kOutOfPlay:
      return "out_of_play";
  }
  return "?";
}

runtime::FinalState state_at(const runtime::StepSample& s, const sim::FieldSpec& field) noexcept {
  sim::Truth t;
  t.body.translation() = sim::Vec3(s.x_m, s.y_m, 0);
  t.heading_rad = s.heading_rad;
  t.ball = sim::Vec3(s.ball_x_m, s.ball_y_m, 0);
  return runtime::final_state(t, field);
}

Diagnosis diagnose(const runtime::RunResult& run, const scenario::Scenario& sc) {
  Diagnosis d;
  const scenario::TaskSpec& task = sc.task;
  d.ball_moved_m = (run.end.ball - run.start.ball).head<2>().norm();
  d.closest_m = run.final.dist_m;
  bool found = false;
  double previous_dist_m = 0;  // the body's distance to the ball at the previous step
  for (size_t i = 0; i < run.samples.size(); ++i) {
    const runtime::StepSample& s = run.samples[i];
    ++d.steps_in_state[static_cast<size_t>(s.state)];
    const StepCommand c = gait::walks_as(s.command);  // SPRINT counted as MF
    if (gait::is_walk(c)) ++d.commands[static_cast<size_t>(c)];
    const runtime::FinalState st = state_at(s, sc.world.field);
    d.closest_m = std::min(d.closest_m, st.dist_m);
    d.steps_in_success += runtime::in_success_region(task, st);
    if (i > 0) {
      const runtime::StepSample& p = run.samples[i - 1];
      if (s.state != p.state) ++d.transitions;
      if (s.state == behaviors::State::kLookForBall && p.state != behaviors::State::kLookForBall &&
          found) {
        ++d.ball_lost;
        d.lost_at_m = previous_dist_m;
      }
      if (s.command != StepCommand::kStop && s.command == opposite(p.command)) ++d.reversals;
      if (previous_dist_m < kPushReachM)
        d.pushed_m += std::hypot(s.ball_x_m - p.ball_x_m, s.ball_y_m - p.ball_y_m);
    }
    if (s.state != behaviors::State::kLookForBall) found = true;
    previous_dist_m = st.dist_m;
  }
  d.passed_success = d.steps_in_success > 0 && !runtime::in_success_region(task, run.final);
  const behaviors::State last_state = run.last_record.state;  // the FSM's at its last decision
  // The attack by its goal; every other task by its own judgement (the approach's region, the
  // dribble's or the pass's arrival, the block's save, the intercept's meeting).
  if (task.kind == scenario::TaskSpec::Kind::kAttack ? run.scored : run.success)
    d.run_class = RunClass::kSuccess;
  else if (run.fell)
    d.run_class = RunClass::kFell;
  else if (run.out_of_play)
    d.run_class = RunClass::kOutOfPlay;
  else if (last_state == behaviors::State::kLookForBall)
    d.run_class = RunClass::kLostBall;
  else if (run.final.dist_m > task.success_dist_m)
    d.run_class = d.pushed_m > kFarPushM ? RunClass::kFarPushed : RunClass::kFar;
  else if (std::fabs(run.final.theta_rad) > task.success_theta_rad)
    d.run_class = RunClass::kNotFacing;
  else if (std::fabs(run.final.alpha_rad) > task.success_alpha_rad)
    d.run_class = RunClass::kWrongSide;
  else
    d.run_class = RunClass::kOutOfSteps;  // attack: in position, but no goal in time
  return d;
}

}  // namespace quadfuzz::learning
