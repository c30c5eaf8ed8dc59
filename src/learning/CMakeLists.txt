# quadfuzz::learning -- the payoff of eq. (5) and the GA over membership functions (issue 7;
# structure learning, the step model and the trial runner follow). Host side: threads for
# parallel evaluation.
find_package(Threads REQUIRED)
qf_add_module(learning SOURCES payoff.cpp ga.cpp DEPS quadfuzz::fuzzy Threads::Threads)
