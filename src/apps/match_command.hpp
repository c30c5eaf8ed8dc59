// `quadfuzz match`: a simulated match, two teams of up to four robots in one ODE world
// (docs/match.md), headless, in lockstep.
#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

void add_match_command(CLI::App& app);

}  // namespace quadfuzz::apps
