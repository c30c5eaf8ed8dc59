// `quadfuzz motion`: the motion node as a process on LCM, paced by the fixed-rate loop.
#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

void add_motion_command(CLI::App& app);

}  // namespace quadfuzz::apps
