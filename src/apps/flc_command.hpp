// `quadfuzz flc ...`: the fuzzy engine's public face for scripting.
#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

/// Adds `flc eval` and `flc check` to the CLI.
void add_flc_command(CLI::App& app);

}  // namespace quadfuzz::apps
