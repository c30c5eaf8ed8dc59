# quadfuzz::learning -- the payoff of eq. (5), the GA over membership functions, the step
# model and its identification in the ODE world (issue 7; structure learning and the trial
# runner follow). Host side: threads for parallel evaluation, toml++ for the model's file.
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
qf_add_module(learning SOURCES payoff.cpp ga.cpp step_model.cpp identify.cpp
              DEPS quadfuzz::fuzzy quadfuzz::gait quadfuzz::runtime quadfuzz::sim Eigen3::Eigen
                   Threads::Threads)
