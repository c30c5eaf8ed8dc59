#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

/// `quadfuzz learn structure|params|all`: the two-stage learning of the approach-ball FLC
/// (learning::LearningRun) with a progress bar, learning_t on LCM, checkpoints and --resume.
void add_learn_command(CLI::App& app);

}  // namespace quadfuzz::apps
