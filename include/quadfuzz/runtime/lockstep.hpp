// The lockstep runtime (docs/architecture.md §4): one process, the simulator is the clock. The ODE
// world, the camera and the robot controller advance together -- physics every step,
// the controller every tick, the camera at its frame rate -- and every message is
// written to an LCM log (lcm-logplayer replays it; lcm-spy reads it). Deterministic for a
// given scenario and seed. Tests, `quadfuzz sim`, `quadfuzz eval` and learning in ODE run
// the controller through this. Host side (allocates, may throw on a log it cannot open).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/runtime/faults.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::runtime {

/// The robot at one decision (a step), for plots and tests. Field frame, SI.
struct StepSample {
  int64_t utime = 0;
  int32_t step = 0;
  double x_m = 0, y_m = 0, heading_rad = 0;  // heading unwrapped from the start
  double ball_x_m = 0, ball_y_m = 0;
  double pan_rad = 0, tilt_rad = 0;  // measured head joints
  behaviors::State state = behaviors::State::kLookForBall;
  gait::StepCommand command = gait::StepCommand::kStop;  // decided this step
  // What the robot believed (its local map, body frame) when it decided.
  bool map_ball_known = false, map_goal_known = false;
  double map_ball_dist_m = 0, map_ball_bearing_rad = 0, map_goal_bearing_rad = 0;
  double ball_px = 0;  // the FLC's s2
  // Where it believed it was (its localisation, field frame) and how sure.
  double pose_x_m = 0, pose_y_m = 0, pose_heading_rad = 0, pose_sigma_m = 0;
};

/// The final state relative to ball and goal, from ground truth (docs/architecture.md §6's θ and
/// α): distance body centre -> ball centre, ball direction relative to the heading, and the goal's
/// direction relative to the ball's.
struct FinalState {
  double dist_m = 0, theta_rad = 0, alpha_rad = 0;
};
FinalState final_state(const sim::Truth& t, const sim::FieldSpec& field);
/// The approach task's success test on a state: within the success distance, |theta| and
/// |alpha| of the scenario's task (a fall is the caller's to rule out).
bool in_success_region(const scenario::TaskSpec& task, const FinalState& s) noexcept;

/// Accumulates a heading across the ±pi wrap.
class HeadingUnwrap {
 public:
  explicit HeadingUnwrap(double start_rad) : last_(start_rad) {}
  /// The total change since the start after this reading.
  double update(double heading_rad);
  double change_rad() const { return total_; }

 private:
  double last_, total_ = 0;
};

struct RunResult;

struct RunOptions {
  std::string log_path;  // LCM log to write; empty: none
  bool record_samples = false;
  bool stop_at_end = true;  // stop when the task is over (scored, arrived, fell)
  // Called with the run so far every progress_every_s of simulated time (a soak's memory
  // samples); none when empty.
  std::function<void(const RunResult&)> progress;
  double progress_every_s = 60;
  // The task's second FLC: the Dribble FLC (scenario task "dribble"; null: that task never
  // dribbles). Not owned. (The block task's Block FLC is the run's `approach` FLC.)
  const behaviors::ApproachBall* task_flc = nullptr;
};

struct RunResult {
  double sim_time_s = 0, wall_time_s = 0;
  int32_t steps = 0;  // decisions taken
  bool scored = false, fell = false, arrived = false, success = false;
  // arrived: approach, the FLC said STOP at the ball; dribble, the ball came within the
  // target's radius; block, the shot is over. Dribble: the ball's closest approach to the
  // target, m (-1: other tasks).
  bool conceded = false;  // block: the ball went into the own goal
  // attack without kick-offs: the ball went out of play (wholly over a touch line or a goal
  // line outside the opponent goal), which ends the run -- no referee puts it back
  bool out_of_play = false;
  // Intercept: the ball's closest approach to the robot's body centre, m (-1: other tasks).
  double ball_to_robot_min_m = -1;
  double ball_to_target_min_m = -1;
  sim::Truth start, end;
  double heading_change_rad = 0;
  // Over the second half of the scenario's time (what the run had of it): the mean speed
  // along the heading and to its left (the path's increments projected on the heading of
  // each) and the mean yaw rate, so that a walk's speed is not diluted by its start.
  double steady_forward_m_s = 0, steady_sideways_m_s = 0, steady_turn_rad_s = 0;
  double first_motion_s = -1;  // when the body first moved 5 mm (more than its sway in stance)
  int64_t vision_frames = 0;
  FinalState final;
  std::vector<StepSample> samples;
  MotionCounters motion;
  behaviors::DecisionRecord last_record;
  FaultCounters faults;  // what the scenario's [faults] did
  // Kick-offs (scenario task.kickoffs): the goals and when each was scored, simulated s;
  // the times the ball went out of play (put back on its spot too).
  int32_t goals = 0, outs = 0;
  std::vector<double> goal_times_s;
  // The controller's health over the run: ticks whose joint targets were not all finite.
  int64_t nonfinite_targets = 0;
  int32_t tilt_trips = 0;  // times the controller's tilt guard took over
  // The controller's pose estimate against the truth at every decision (lockstep): how many,
  // the median and 95th percentile of the position and heading errors; with a kidnap
  // ([faults]), when it happened and how long until the estimate was within 0.3 m and
  // 15 deg again (-1: never).
  struct Localisation {
    int32_t samples = 0;
    double median_m = 0, p95_m = 0, median_heading_rad = 0, p95_heading_rad = 0;
    double recovery_s = -1;
  } loc;
  double kidnapped_at_s = -1;
  // Wall time of one lockstep tick (physics and controller), us: median, 99th, maximum.
  double tick_p50_us = 0, tick_p99_us = 0, tick_max_us = 0;
};

/// The controller's pose estimate against the truth, once a decision, into
/// RunResult::Localisation: both runtimes judge it (the distributed simulator from the
/// estimate in behavior_t).
class PoseJudge {
 public:
  /// The estimate (x, y, heading) at simulated time `now` against the truth then;
  /// `kidnapped_at_s` < 0 if the robot has not been carried off (yet).
  void judge(double x_m, double y_m, double heading_rad, const sim::RobotPose2D& truth,
             double kidnapped_at_s, int64_t now);
  RunResult::Localisation result() const;

 private:
  std::vector<double> err_m_, heading_err_rad_;
  double recovery_s_ = -1;
};

/// Folds one physics step's ground truth into a run's result (heading, falls, goals, the
/// first motion of 5 mm): the simulated body's (runtime/sim_body.hpp).
void track_truth(RunResult& r, HeadingUnwrap& heading, const sim::Truth& t);
/// The task's verdict on a finished run: walk: did not fall; attack: scored; approach: did
/// not fall and ended in the success region; dribble: the ball reached the target and the
/// robot did not fall; block: the shot is over and did not go in, and the robot did not fall;
/// intercept:
/// the robot met the ball and did not fall. Sets r.success.
void judge(RunResult& r, const scenario::TaskSpec& task) noexcept;
/// The task is over: scored or the ball out of play (attack, unless task.kickoffs), arrived
/// (approach; dribble: the ball reached the target; block: the shot is over; intercept: the
/// robot met the ball) or fell (any but walk).
bool task_over(const scenario::TaskSpec& task, bool scored, bool arrived, bool fell,
               bool out_of_play) noexcept;

/// Runs `scenario` with the controller until its time, its step budget or (with
/// stop_at_end) the end of its task. Throws std::runtime_error if the log cannot be
/// opened or the simulation diverges (with the time).
RunResult run_lockstep(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                       const RobotConfig& config, const behaviors::ApproachBall& approach,
                       const RunOptions& options);

}  // namespace quadfuzz::runtime
