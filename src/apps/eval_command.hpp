#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

/// `quadfuzz eval`: a scenario from many starts (lockstep in ODE), per-start and aggregate
/// results as JSON -- how behaviours and learned FLCs are compared.
void add_eval_command(CLI::App& app);

}  // namespace quadfuzz::apps
