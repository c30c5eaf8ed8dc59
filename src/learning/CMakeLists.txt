# quadfuzz::learning -- the payoff of eq. (5), the GA over membership functions, the step
# model and its identification in the ODE world, the step-model and ODE environments,
# structure learning (grid backup, fuzzy Q-learning) and the checkpointed learning run.
# Host side: threads for parallel evaluation, toml++ for the model's file, JSON checkpoints.
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
qf_add_module(learning SOURCES payoff.cpp checkpoint.cpp ga.cpp gait_learning.cpp gait_run.cpp step_model.cpp identify.cpp env.cpp parallel.cpp structure.cpp run.cpp run_files.cpp diagnosis.cpp
              DEPS quadfuzz::fuzzy quadfuzz::gait quadfuzz::runtime quadfuzz::lockstep quadfuzz::sim quadfuzz::scenario quadfuzz::config Eigen3::Eigen
                   nlohmann_json::nlohmann_json
                   Threads::Threads)
