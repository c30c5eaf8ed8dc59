#include "robot_setup.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/config/robot_config.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::apps {

void fail_and_exit(const std::string& program, const std::vector<std::string>& errors) {
  for (const auto& e : errors)
    std::cerr << program << ": " << e << "\n";
  throw CLI::RuntimeError(2);
}

void cannot_open_lcm_and_exit(const std::string& program, const std::string& url) {
  fail_and_exit(program, {"cannot open LCM at '" + url +
                          "' (no multicast route? sudo ip route add 239.0.0.0/8 dev lo)"});
}

behaviors::ApproachBall load_flc_or_exit(const std::string& program, const std::string& fll,
                                         bool kicks) {
  auto r = fuzzy::read_fll_file(fll);
  if (!r.spec) fail_and_exit(program, r.errors);
  std::vector<std::string> errors;
  auto a = behaviors::ApproachBall::build(*r.spec, &errors, kicks);
  if (!a) {
    for (auto& e : errors)
      e = fll + ": " + e;
    fail_and_exit(program, errors);
  }
  return *a;
}

runtime::RobotConfig load_robot_config_or_exit(const std::string& program,
                                               const std::string& path) {
  if (path.empty()) return {};
  config::RobotConfigLoad r = config::load_robot_config(path);
  if (!r.config) fail_and_exit(program, r.errors);
  return *r.config;
}

gait::GaitParams load_gait_or_exit(const std::string& program, const std::string& path) {
  if (path.empty()) return {};
  config::GaitLoad r = config::load_gait_params(path);
  if (!r.params) fail_and_exit(program, r.errors);
  return *r.params;
}

runtime::RobotConfig robot_config_or_exit(const std::string& program, behaviors::Task task,
                                          int delay_steps, runtime::RobotConfig c) {
  c.behavior.task = task;
  c.delay_steps = delay_steps;
  if (const auto errors = c.validate(); !errors.empty()) fail_and_exit(program, errors);
  return c;
}

void add_robot_config_option(CLI::App& app, std::string& path) {
  app.add_option("--config", path,
                 "the controller's parameters (TOML; config/robot.toml lists every key at its "
                 "default); default: the defaults in code")
      ->check(CLI::ExistingFile);
}

void add_gait_option(CLI::App& app, std::string& path) {
  app.add_option("--gait", path,
                 "the gait's parameters (TOML; config/gait.toml is the shipped gait and lists "
                 "every key); default: the compiled defaults")
      ->check(CLI::ExistingFile);
}

}  // namespace quadfuzz::apps
