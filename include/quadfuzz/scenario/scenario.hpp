// A scenario file (TOML): the pitch, the physics, the ball, the camera's noise, the robot's
// and the ball's start, the seed and the duration -- every simulator parameter in one file
// -- and the task run in it, with its success test and the learners' payoff. Host side:
// the simulator keeps the world's and the camera's specs (sim/world.hpp, sim/camera.hpp);
// the task and the payoff are read here and interpreted by the runners and the learners.
// Errors name the file, the line and the key, and what was expected; unknown keys are
// errors too (a typo must not silently fall back to a default).
//
//   seconds = 20.0                  # simulated time, s
//   seed = 1
//   model = "models/quadfuzz_ers7.urdf"   # relative to the scenario file's folder
//   [field]   preset = "legged2005"
//   [robot]   x_mm = -1800.0  y_mm = 680.0  heading_deg = 80.0
//   [ball]    x_mm = 1200.0  y_mm = -300.0  radius_m, mass_kg, ground_friction, ...
//             vx_mm_s, vy_mm_s (rolling at the start: a shot; 0 by default)
//   [physics] step_s, quickstep_iterations, erp, cfm, paw_friction, servo_gain_1_s, ...
//   [camera]  rate_hz, focal_px, ball_px_sigma_rel, bearing_sigma_rad, ball_dropout, ...
//   [task]    kind = "attack" | "approach" | "walk" | "dribble" | "block" | "intercept",
//             max_steps = 150,
//             flc = "approach_ball.fll" (relative to the file), delay_steps = 1,
//             success_dist_mm, success_theta_deg, success_alpha_deg (approach),
//             unknown_goal_alpha_deg (the FLC's alpha before the goal is seen; absent:
//             the robot configuration's, 0 by default), kickoffs = true (attack: the
//             ball back on its spot after each goal or ball out of play; a soak)
//   [payoff]  form = "paper" | "success"; paper: w1, w2, w3, w4, w5, A_steps, B_deg, C_deg
//             (eq. 5); success: bonus, w_early, w_dist, w_theta, w_alpha (and A_steps),
//             dist_margin_mm, theta_margin_deg, alpha_margin_deg (the learner's test that
//             much stricter)
//   [faults]  injected faults (FaultSpec below; none by default): seed, vision_drop,
//             vision_burst_every_s, vision_burst_s, vision_duplicate, vision_delay,
//             false_ball, servo_joint, servo ("weak" | "stuck" | "dead"), servo_strength,
//             servo_from_s, controller_silent_from_s, controller_silent_s; the distributed
//             mode's bus and simulator: bus_drop, bus_duplicate, bus_delay, bus_delay_s,
//             bus_reorder, sim_pause_from_s, sim_pause_s
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quadfuzz/runtime/robot_controller.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::scenario {

/// The weights and constants of the learners' payoff (learning interprets them, the
/// simulator does not). Two forms:
///   paper    eq. (5): r = w1 sum_steps s + w2 (A - l) + w3 (B - |theta_l|)
///                         + w4 (C - |alpha_l|) + w5 s_l
///   success  what the task's success test asks:
///            r = [success] (bonus + w_early (A - l))
///                - w_dist (d_l - D)+ / 100 mm - w_theta (|theta_l| - T)+ / 10 deg
///                - w_alpha (|alpha_l| - Al)+ / 10 deg
///            with D, T, Al the success test's distance and angles and (x)+ = max(x, 0):
///            a successful trial scores the bonus and the steps it saved; any other is
///            scored by how far it ended outside the test, each excess on its own scale.
///            The learner's test may be stricter than the task's by a margin on each part
///            (dist_margin_mm, theta_margin_deg, alpha_margin_deg; 0: the task's own): D, T
///            and Al above are then the task's less the margins, so that what is learned on the
///            step model still passes the task's test in ODE, where a stop a few degrees off lands
///            outside it. The task's success test itself is never changed by them.
struct PayoffSpec {
  enum class Form : uint8_t { kPaper, kSuccess };
  Form form = Form::kPaper;
  double w1 = 0.01, w2 = 1.0, w3 = 1.0, w4 = 1.0, w5 = 1.0;
  double A = 100;  // steps: the budget the step term counts down from (both forms)
  double B = 90;   // deg: |theta| at which the theta term is zero
  double C = 180;  // deg: |alpha| at which the alpha term is zero
  double bonus = 100, w_early = 0.5, w_dist = 10, w_theta = 5, w_alpha = 5;
  double dist_margin_mm = 0, theta_margin_deg = 0, alpha_margin_deg = 0;  // the learner's test
  /// Every broken condition (empty: valid): finite values, non-negative weights, A, B, C > 0.
  std::vector<std::string> validate() const;
  /// Every number with its name in the scenario file (form as 0 paper / 1 success): what a
  /// checkpoint records and compares.
  std::vector<std::pair<std::string, double>> fields() const;
};
const char* to_string(PayoffSpec::Form f);

/// What the controller is to do in the scenario, and when a run has succeeded. Plain data:
/// the runners interpret it (the simulator itself does not).
struct TaskSpec {
  enum class Kind {
    kWalk,
    kAttack,
    kApproach,
    kDribble,
    kBlock,
    kIntercept,
    kPass
  } kind = Kind::kWalk;
  int max_steps = 0;     // decisions (one per step); 0: bounded by `seconds` only
  std::string flc_path;  // the approach-ball FLC (resolved); empty: none given
  int delay_steps = 1;   // the one-step actuation delay
  // kAttack: after a goal, and when the ball goes out of play (wholly over a touch or goal
  // line outside the opponent goal), the ball goes back to its start spot (the robot plays on
  // from where it is) until the scenario's time or step budget is spent; goals are counted.
  bool kickoffs = false;
  // kApproach succeeds when the run ends this close to the ball, facing it, and with the
  // goal behind it: distance body centre -> ball centre, |theta|, |alpha|
  // (docs/architecture.md §6).
  double success_dist_m = 0.30;
  double success_theta_rad = 20 * M_PI / 180, success_alpha_rad = 20 * M_PI / 180;
  // The approach FLC's alpha input while the robot has not seen the goal: 0 (the paper's
  // convention: the ball alone is approached) or, e.g., 180 (an unseen goal counts as
  // behind: the FLC goes round the ball until it sees it). Unset: the robot
  // configuration's (behaviors::AttackerParams::unknown_goal_alpha_deg).
  std::optional<double> unknown_goal_alpha_rad;
  // kDribble: walk the ball to (target_x, target_y) (field frame); success when the ball's
  // centre comes within target_radius of it; dribble_flc: the Dribble FLC (resolved).
  double target_x_m = 2.0, target_y_m = 0, target_radius_m = 0.3;
  std::string dribble_flc_path;
  // kAttack, kPass: the Shoot FLC (resolved; config/shoot.fll), which sets up the paw kick
  // (the robot file's [kick] paw) in place of the crisp set-up. Empty: the crisp one.
  std::string shoot_flc_path;
  // kBlock: keep the shot (the ball rolling at the start, [ball] vx_mm_s, vy_mm_s) out of the
  // own goal (at -x); the shot is over when the ball is in that goal, out of play, or has
  // rolled slower than rest_speed for rest_s; success when it is over, did not go in, and the
  // robot did not fall. The task's FLC (`flc`, required) is the Block FLC
  // (behaviors::block_inputs).
  double rest_speed_m_s = 0.03, rest_s = 0.5;
  // kIntercept: meet the ball (rolling at the start: [ball] vx_mm_s, vy_mm_s); success when
  // it comes within meet_radius of the robot's body centre (the run then ends) without a fall.
  double meet_radius_m = 0.25;
  // kPass: kick the ball to a team-mate at (target_x, target_y) (field frame, given to the
  // robot as an input); success when the ball's centre comes within target_radius of it
  // while the robot is at least release from the ball (kicked, not carried), without a fall.
  // The run also ends when the ball goes out of play.
  double release_m = 0.5;
  PayoffSpec payoff;  // [payoff]
};
const char* to_string(TaskSpec::Kind k);
/// Why the distributed mode (quadfuzz sim --lcm-url, quadfuzz-robot) cannot run a task yet;
/// nullptr when it can.
const char* lockstep_only_reason(TaskSpec::Kind k);

/// Faults injected into a run (docs/reliability.md), between the simulated body and the
/// controller, in lockstep and in the distributed mode alike (runtime::SimBody applies
/// them): the camera's frames on their way to the controller, one servo, and the controller
/// falling silent. Each draw comes from the faults' own random stream (`seed`; 0: the
/// world's seed), so a faulty run repeats exactly. Defaults: no fault.
struct FaultSpec {
  uint64_t seed = 0;
  // vision_t frames: each lost, delivered twice, or held back one frame period (so that it
  // arrives after the next one: reordered), with these probabilities; dropout bursts of
  // burst_s every burst_every_s (0: none), every frame in them lost; a frame without the ball
  // reports one anyway (a false detection: a random size and bearing) with false_ball.
  double vision_drop = 0, vision_duplicate = 0, vision_delay = 0, false_ball = 0;
  double vision_burst_every_s = 0, vision_burst_s = 0;
  // One servo (servo_joint: a URDF joint name, empty: none) from servo_from_s on: weak (its
  // torque times servo_strength), stuck (held where it is) or dead (limp).
  enum class Servo : uint8_t { kNone, kWeak, kStuck, kDead } servo = Servo::kNone;
  std::string servo_joint;
  double servo_strength = 0.5, servo_from_s = 0;
  // The controller falls silent (sends no targets, takes no frames; the servos hold the last
  // targets) for controller_silent_s from controller_silent_from_s (< 0: never).
  double controller_silent_from_s = -1, controller_silent_s = 0;
  // The distributed mode only (runtime/bus_faults.hpp; a lockstep run refuses them): every
  // LCM message the simulator node sends or receives is lost, delivered twice, delayed by
  // bus_delay_s, or held behind the next message on its channel, with these probabilities;
  // and the simulator pauses (no physics, no messages) for sim_pause_s of wall time when its
  // clock reaches sim_pause_from_s (< 0: never).
  double bus_drop = 0, bus_duplicate = 0, bus_delay = 0, bus_delay_s = 0.05, bus_reorder = 0;
  double sim_pause_from_s = -1, sim_pause_s = 0;
  // A kidnap: at kidnap_at_s (< 0: never) the robot is carried to (kidnap_x_m, kidnap_y_m)
  // facing kidnap_heading_rad, its controller told nothing (localisation must find it).
  double kidnap_at_s = -1, kidnap_x_m = 0, kidnap_y_m = 0, kidnap_heading_rad = 0;
  bool any() const {
    return vision_drop > 0 || vision_duplicate > 0 || vision_delay > 0 || false_ball > 0 ||
           (vision_burst_every_s > 0 && vision_burst_s > 0) || servo != Servo::kNone ||
           (controller_silent_from_s >= 0 && controller_silent_s > 0);
  }
  bool bus_any() const {
    return bus_drop > 0 || bus_duplicate > 0 || bus_delay > 0 || bus_reorder > 0;
  }
  bool pauses() const { return sim_pause_from_s >= 0 && sim_pause_s > 0; }
  /// The keys that only the distributed mode applies, those set (for a lockstep run's refusal).
  std::vector<std::string> distributed_only_keys() const;
};

struct Scenario {
  std::string name;        // the file's stem
  std::string model_path;  // resolved
  sim::WorldSpec world;
  sim::CameraSpec camera;
  sim::RobotPose2D robot;  // field frame, SI
  sim::Vec3 ball = sim::Vec3(1, 0, 0);
  sim::Vec3 ball_velocity = sim::Vec3::Zero();  // rolling at the start (a shot), m/s, field frame
  double seconds = 10;
  TaskSpec task;
  FaultSpec faults;  // [faults]
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;
  std::vector<std::string> errors;  // "FILE:LINE: key: expected ..."
};

/// `default_model` is used when the file names none.
ScenarioLoad load_scenario(const std::string& path, const std::string& default_model);
ScenarioLoad parse_scenario(const std::string& toml_text, const std::string& source,
                            const std::string& base_dir, const std::string& default_model);

/// A landmark table ([field] landmarks = "FILE" in a scenario): [[beacon]] tables of top,
/// bottom ("pink", "yellow" or "skyblue", two different), x_mm and y_mm (field frame, within
/// kLandmarkMarginM of the lines), at most kMaxBeacons, no two of the same colours. The
/// beacons, or nullopt with every problem appended as "SOURCE:LINE: beacon[i].key: ...".
inline constexpr double kLandmarkMarginM = 0.5;
inline constexpr size_t kMaxBeacons = 8;
std::optional<std::vector<sim::Beacon>> parse_landmark_table(const std::string& text,
                                                             const std::string& source,
                                                             const sim::FieldSpec& field,
                                                             std::vector<std::string>& errors);

/// The pitch as the robot's localisation should know it: the world's beacons and goals.
localisation::FieldMap field_map(const sim::FieldSpec& f);

/// The controller for a scenario's task, on `base` (the defaults, or a robot configuration
/// file's: config::load_robot_config): the attack or the approach, the scenario's actuation
/// delay, the local map's ball diameter, goal width and focal length from the scenario's
/// world (the simulated world is what it is), and the scenario's alpha for an unseen goal
/// when it gives one. Check it with RobotConfig::validate().
runtime::RobotConfig controller_config(const Scenario& s, const runtime::RobotConfig& base = {});
/// Of those, only what the scenario's world and task fix whatever a robot file says (the local
/// map's ball diameter, goal width and focal length, the localisation's pitch, the alpha for
/// an unseen goal when the scenario gives one), on `c`: controller_config applies them, and
/// so does a match over a team's own robot file, leaving the caller's task and delay alone.
runtime::RobotConfig with_world_facts(const Scenario& s, runtime::RobotConfig c);

}  // namespace quadfuzz::scenario
