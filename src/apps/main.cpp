// quadfuzz: the host command-line tool. Units at this interface are the paper's (mm, deg,
// px); the field frame has its origin at the centre spot, +x toward the opponent goal.
#include <CLI/CLI.hpp>

#include "cli_checks.hpp"
#include "eval_command.hpp"
#include "flc_command.hpp"
#include "identify_command.hpp"
#include "learn_command.hpp"
#include "learn_gait_command.hpp"
#include "match_command.hpp"
#include "motion_command.hpp"
#include "sim_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"quadfuzz: hybrid-learning fuzzy control for quadruped robots"};
  app.require_subcommand(1);
  quadfuzz::apps::add_flc_command(app);
  quadfuzz::apps::add_motion_command(app);
  quadfuzz::apps::add_sim_command(app);
  quadfuzz::apps::add_eval_command(app);
  quadfuzz::apps::add_identify_command(app);
  quadfuzz::apps::add_learn_command(app);
  quadfuzz::apps::add_learn_gait_command(app);
  quadfuzz::apps::add_match_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return quadfuzz::apps::exit_status(app, e);
  }
  return 0;
}
