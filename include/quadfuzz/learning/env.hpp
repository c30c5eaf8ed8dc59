// The learners' environments: one trial of the approach-ball task -- the attacker
// FSM with a given FLC, from a start, with a noise seed -- and what it leaves for the payoff.
// Two implementations of one interface, so that every learner runs on either:
//   StepEnv  the paper's simulator: the same field, ball, camera model and noise, the same
//            behaviours (FSM, head control, local map, FLC) and the same one-step actuation
//            delay, but the body is moved by the identified step model (one Gaussian draw
//            per step) and the head follows its targets a tick late. Fast, thread-safe.
//   OdeEnv   the lockstep ODE simulation (runtime::run_lockstep): the proof. One trial at a
//            time (ODE's random generator is process-wide).
// Both score a trial the same way: s at every decision is the local map's ball size (the
// FLC's s2), the final theta and alpha come from the ground truth, and the final s is the
// pinhole size of the ball at the true final distance.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "quadfuzz/behaviors/attacker.hpp"
#include "quadfuzz/behaviors/behaviors.hpp"
#include "quadfuzz/learning/payoff.hpp"
#include "quadfuzz/learning/step_model.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/robot_description.hpp"

namespace quadfuzz::learning {

/// Where a trial starts: the robot's pose and the ball, field frame, SI.
struct Start {
  double x_m = 0, y_m = 0, heading_rad = 0, ball_x_m = 1, ball_y_m = 0;
  double ball_vx_m_s = 0, ball_vy_m_s = 0;  // a shot (the block task): rolling at the start
};

/// `n` starts drawn uniformly on the field as tools/make-starts draws them (robot and ball
/// 0.3 m inside the lines, the ball not in the last 0.3 m before the goal line, at least
/// 0.5 m apart), from their own random stream: deterministic for a seed.
std::vector<Start> random_starts(const sim::FieldSpec& field, int n, uint64_t seed);
/// `n` shots at the own goal (the block task) as `tools/make-starts --shots` draws them: the
/// robot 0.25 m in front of the goal line at -x (+-0.1 m across, facing the field +-10 deg),
/// the ball 2.5-4.0 m out and up to 1 m across, rolling at a point of the goal mouth (up to
/// the half width less 0.07 m from its centre) fast enough to cross the line at 0.25-0.6
/// m/s by `ball`'s rolling resistance (deceleration 5/7 rho g / r); deterministic for a seed.
std::vector<Start> random_shots(const sim::FieldSpec& field, const sim::BallSpec& ball,
                                double gravity_m_s2, int n, uint64_t seed);

struct TrialResult {
  TrialOutcome outcome;  // for the payoff
  int steps = 0;         // decisions taken
  bool arrived = false;  // the FLC said STOP at the ball
  bool fell = false;
  bool success = false;  // the scenario's approach criteria on the final state
  behaviors::State final_state = behaviors::State::kLookForBall;  // the FSM's, at the end
  double final_dist_m = 0, final_theta_rad = 0, final_alpha_rad = 0;
  // Where it ended (field frame) and the time it took (simulated).
  double final_x_m = 0, final_y_m = 0, final_heading_rad = 0, final_ball_x_m = 0,
         final_ball_y_m = 0;
  double sim_time_s = 0;
};

/// A lockstep run's result as a trial's (what OdeEnv returns): s from the recorded steps
/// (the run needs RunOptions::record_samples), the final state from its ground truth.
TrialResult trial_result(const runtime::RunResult& run, const scenario::Scenario& scenario);

/// The pinhole size of the ball at a distance (the final s of the payoff), px.
double ball_px_at(const sim::CameraSpec& camera, double ball_radius_m, double distance_m);

/// A trial's result as a record and back (worker processes send them over a pipe); every
/// field, doubles to the last bit. trial_from_json throws nlohmann's exceptions on a record
/// that is not one.
nlohmann::json trial_to_json(const TrialResult& t);
TrialResult trial_from_json(const nlohmann::json& j);

/// A batch of n independent trials: trial(i)'s result at [i], in index order.
using TrialFn = std::function<TrialResult(size_t)>;
using TrialBatch = std::function<std::vector<TrialResult>(size_t n, const TrialFn& trial)>;

class Env {
 public:
  virtual ~Env() = default;
  virtual const char* name() const = 0;
  /// Whether run() may be called from several threads at once.
  virtual bool thread_safe() const = 0;
  /// One trial of the scenario's approach task with this FLC (and its chooser, if set) from
  /// `start`, its noise drawn from `seed`. Deterministic for (approach, start, seed).
  virtual TrialResult run(const behaviors::ApproachBall& approach, const Start& start,
                          uint64_t seed) const = 0;
  const scenario::Scenario& scenario() const { return scenario_; }

  /// How the learners' batches of trials run: through `batch` once set (the host program
  /// gives OdeEnv its worker processes: `quadfuzz learn --env ode --workers N`), else in
  /// this process, on `threads` threads where thread_safe() (0: every core), in turn where
  /// not. A trial's result depends on its index alone, so a run's result does not depend on
  /// the way.
  void set_batch(TrialBatch batch) { batch_ = std::move(batch); }
  std::vector<TrialResult> run_batch(size_t n, const TrialFn& trial, int threads) const;

 protected:
  explicit Env(const scenario::Scenario& scenario) : scenario_(scenario) {}
  scenario::Scenario scenario_;

 private:
  TrialBatch batch_;
};

/// The body's height above the ground and its pitch (sim::Truth's: + nose down) standing
/// in the scenario's ODE world after `settle_s`: where the step model's camera sits.
struct Stance {
  double height_m = 0, pitch_rad = 0;
};
Stance measure_stance(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
                      const runtime::RobotConfig& config, double settle_s = 0.5);

/// The camera in the field frame for a body at (x, y, heading) standing as `stance`, with
/// the head at `head`: the step model's camera, through the behaviours' head geometry.
sim::Pose camera_in_field(const Stance& stance, const behaviors::HeadGeometry& geometry, double x_m,
                          double y_m, double heading_rad, const behaviors::HeadAngles& head);

struct StepEnvParams {
  int ticks_per_step = 6;       // behaviour ticks per step (6: 64 ms; a camera frame each)
  double body_height_m = 0.11;  // body centre above the ground (measure_stance)
  double body_pitch_rad = 0;    // + nose down (measure_stance)
  // A ball closer to the body centre than this, ahead of it, is pushed along (the body's
  // front and the chest: the ball's radius plus the head's reach in front of the centre).
  double push_distance_m = 0.17;
  std::vector<std::string> validate() const;
};

class StepEnv final : public Env {
 public:
  /// Throws std::invalid_argument for invalid params or a config that does not validate.
  StepEnv(const scenario::Scenario& scenario, const StepModel& model,
          const runtime::RobotConfig& config, const StepEnvParams& params);
  const char* name() const override { return "step"; }
  bool thread_safe() const override { return true; }
  TrialResult run(const behaviors::ApproachBall& approach, const Start& start,
                  uint64_t seed) const override;
  const StepEnvParams& params() const { return p_; }

 private:
  StepModel model_;
  runtime::RobotConfig config_;
  StepEnvParams p_;
  std::array<gait::Vec3, gait::kNumLegs> homes_;
};

class OdeEnv final : public Env {
 public:
  OdeEnv(const scenario::Scenario& scenario, const sim::RobotDescription& robot,
         const runtime::RobotConfig& config);
  const char* name() const override { return "ode"; }
  bool thread_safe() const override { return false; }
  /// Throws std::runtime_error if the simulation diverges.
  TrialResult run(const behaviors::ApproachBall& approach, const Start& start,
                  uint64_t seed) const override;

 private:
  sim::RobotDescription robot_;
  runtime::RobotConfig config_;
};

/// The scenario with the robot and ball at `start` and the world's seed `seed`.
scenario::Scenario at_start(const scenario::Scenario& scenario, const Start& start, uint64_t seed);

}  // namespace quadfuzz::learning
