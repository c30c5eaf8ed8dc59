#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

/// `quadfuzz identify`: the step model from random one-step commands in ODE, as TOML.
void add_identify_command(CLI::App& app);

}  // namespace quadfuzz::apps
