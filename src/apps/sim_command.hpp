// `quadfuzz sim`: the simulated robot, headless, in lockstep with the controller objects.
#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

void add_sim_command(CLI::App& app);

}  // namespace quadfuzz::apps
