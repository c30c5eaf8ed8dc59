// Set-up of the host CLI's simulator runs: scenario, robot model, and the controller for a
// scenario's task (see robot_setup.hpp for the FLC),
// each loaded and checked before any loop runs; errors are printed (file, line, what was
// expected) and end the program with exit status 2.
#pragma once

#include <lcm/lcm.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "csv.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/run.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/trials/trials.hpp"
#include "robot_setup.hpp"

namespace quadfuzz::apps {

inline std::string default_model() {
  return data_path("models/quadfuzz_ers7.urdf");
}

/// Each prints "<program>: ..." errors to stderr and throws CLI::RuntimeError(2).
scenario::Scenario load_scenario_or_exit(const std::string& program, const std::string& path);
sim::RobotDescription load_robot_or_exit(const std::string& program, const std::string& urdf);
/// The starts file at `path` (`--starts`), every row checked: on the pitch, clear of the
/// goals (a start ODE cannot take is named before any run).
std::vector<Start> read_starts_or_exit(const std::string& program, const std::string& path,
                                       const sim::WorldSpec& world);
/// Puts `start` into `sc` (the robot's pose, the ball and its velocity) with the seed of run
/// `index` (0-based) of a batch from `base_seed`: base_seed + index. The one conversion
/// `quadfuzz eval --starts` and `quadfuzz sim --starts --start` use, so that sim replays an
/// eval run to the digit (the same start written into a scenario file may differ in the last
/// bit, mm times 1e-3 not being mm / 1000, and the physics is chaotic).
void place_start(const Start& start, size_t index, uint64_t base_seed, scenario::Scenario& sc);
/// The FLC a run uses: the one given on the command line, else the scenario's, else the
/// shipped config/approach_learned.fll (learned; config/approach_ball.fll is the hand-made one).
std::string flc_path_for(const std::string& given, const scenario::Scenario& s);
/// The scenario's second FLC for its task, loaded and checked: the Dribble FLC (task kind
/// "dribble"), the Shoot FLC (`shoot_flc`, attack and pass; it needs `cfg`'s paw kick on);
/// none for other tasks (the block task's Block FLC is its `flc`).
std::optional<behaviors::ApproachBall> load_task_flc_or_exit(const std::string& program,
                                                             const scenario::Scenario& s,
                                                             const runtime::RobotConfig& cfg);
/// Checks that the scenario's physics step divides the controller's tick and, for a lockstep
/// run (not `distributed`), that it sets none of the faults only the distributed mode applies.
void check_scenario_or_exit(const std::string& program, const scenario::Scenario& s,
                            const std::string& source, bool distributed = false);
/// The controller for a scenario's task (attack or approach; the actuation delay; the
/// world's facts) on `base` (load_robot_config_or_exit), checked.
runtime::RobotConfig robot_config_or_exit(const std::string& program, const scenario::Scenario& s,
                                          const runtime::RobotConfig& base);
/// The learners' step-model environment for a scenario: the model read from its TOML file,
/// the camera's height and pitch measured standing in the scenario's ODE world.
std::unique_ptr<learning::StepEnv> make_step_env(const std::string& program,
                                                 const scenario::Scenario& sc,
                                                 const sim::RobotDescription& robot,
                                                 const runtime::RobotConfig& cfg,
                                                 const std::string& step_model);

/// The lock on a learning run's folder (learning::RunLock), to hold until the program ends;
/// a new run's folder is made first. None when the folder does not exist (a resume of
/// nothing: whoever reads the run next says so). Errors: printed, exit 2.
std::optional<learning::RunLock> lock_run_folder_or_exit(const std::string& program,
                                                         const std::string& dir, bool new_run);

/// The trial runner the options ask for (trials::make_runner); one it cannot make (MPI not
/// in this build, or not starting): printed, exit 2.
std::unique_ptr<trials::Runner> make_runner_or_exit(const std::string& program,
                                                    const trials::RunnerOptions& options);

/// A learner's progress bar on stderr, rewritten in place: the stage, the generations done,
/// this one's best and mean, the time so far and `seconds_left`; a newline after the last.
void print_progress_bar(const learning::GenerationRow& row, double seconds_left);

/// A run's localisation against the truth as the JSON summaries report it (sim and eval):
/// loc_samples, loc_median_error_mm, loc_p95_error_mm, loc_median_heading_error_deg,
/// loc_p95_heading_error_deg, kidnapped_at_s, loc_recovery_s.
nlohmann::json localisation_json(const runtime::RunResult& r);

/// An LCM bus of the program's own, destroyed with the handle; one that cannot be opened
/// ends the program (cannot_open_lcm_and_exit).
using LcmBus = std::unique_ptr<lcm_t, void (*)(lcm_t*)>;
LcmBus open_lcm_or_exit(const std::string& program, const std::string& url);

}  // namespace quadfuzz::apps
