# quadfuzz::learning -- the payoff of eq. (5), the GA over membership functions and the
# identified step model (issue 7; structure learning and the trial runner follow). Host
# side: threads for parallel evaluation, toml++ for the step model's file.
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
qf_add_module(learning SOURCES payoff.cpp ga.cpp step_model.cpp
              DEPS quadfuzz::fuzzy quadfuzz::gait Eigen3::Eigen Threads::Threads)
