#include "setup.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/sim/robot_description.hpp"

namespace quadfuzz::apps {
namespace {

[[noreturn]] void fail(const std::string& program, const std::vector<std::string>& errors) {
  for (const auto& e : errors)
    std::cerr << program << ": " << e << "\n";
  throw CLI::RuntimeError(2);
}

}  // namespace

sim::Scenario load_scenario_or_exit(const std::string& program, const std::string& path) {
  auto r = sim::load_scenario(path, kDefaultModel);
  if (!r.scenario) fail(program, r.errors);
  return *r.scenario;
}

sim::RobotDescription load_robot_or_exit(const std::string& program, const std::string& urdf) {
  auto r = sim::load_robot(urdf);
  if (!r.robot) fail(program, r.errors);
  return *r.robot;
}

behaviors::ApproachBall load_flc_or_exit(const std::string& program, const std::string& fll) {
  auto r = fuzzy::read_fll_file(fll);
  if (!r.spec) fail(program, r.errors);
  std::vector<std::string> errors;
  auto a = behaviors::ApproachBall::build(*r.spec, &errors);
  if (!a) {
    for (auto& e : errors)
      e = fll + ": " + e;
    fail(program, errors);
  }
  return *a;
}

runtime::RobotConfig robot_config_or_exit(const std::string& program, const sim::Scenario& s) {
  runtime::RobotConfig c;
  c.behavior.dt_s = c.motion.gait.tick_s;
  c.behavior.task = s.task.kind == sim::TaskSpec::Kind::kApproach ? behaviors::Task::kApproach
                                                                  : behaviors::Task::kAttack;
  c.behavior.map.focal_px = s.camera.focal_px;
  c.behavior.map.ball_diameter_m = 2 * s.world.ball.radius_m;
  c.behavior.map.goal_width_m = s.world.field.goal_width_m;
  c.delay_steps = s.task.delay_steps;
  if (const auto errors = c.validate(); !errors.empty()) fail(program, errors);
  return c;
}

}  // namespace quadfuzz::apps
