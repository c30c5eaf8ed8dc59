#pragma once

#include <CLI/CLI.hpp>

namespace quadfuzz::apps {

/// `quadfuzz learn-gait`: the trot's parameters learned in ODE (learning::GaitRun) by the GA
/// or the policy gradient, its trials in worker processes or across MPI ranks, with a
/// progress bar, checkpoints and --resume.
void add_learn_gait_command(CLI::App& app);

}  // namespace quadfuzz::apps
