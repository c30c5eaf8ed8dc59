#include "robot_setup.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::apps {

void fail_and_exit(const std::string& program, const std::vector<std::string>& errors) {
  for (const auto& e : errors)
    std::cerr << program << ": " << e << "\n";
  throw CLI::RuntimeError(2);
}

behaviors::ApproachBall load_flc_or_exit(const std::string& program, const std::string& fll) {
  auto r = fuzzy::read_fll_file(fll);
  if (!r.spec) fail_and_exit(program, r.errors);
  std::vector<std::string> errors;
  auto a = behaviors::ApproachBall::build(*r.spec, &errors);
  if (!a) {
    for (auto& e : errors)
      e = fll + ": " + e;
    fail_and_exit(program, errors);
  }
  return *a;
}

runtime::RobotConfig robot_config_or_exit(const std::string& program, behaviors::Task task,
                                          int delay_steps, const behaviors::LocalMapParams& map) {
  runtime::RobotConfig c;
  c.behavior.task = task;
  c.behavior.map = map;
  c.delay_steps = delay_steps;
  if (const auto errors = c.validate(); !errors.empty()) fail_and_exit(program, errors);
  return c;
}

}  // namespace quadfuzz::apps
