# quadfuzz::scenario -- a scenario file: the simulated world's and camera's specs (sim), the
# robot's and the ball's start, and the task with its success test and payoff. Host side.
qf_add_module(scenario SOURCES scenario.cpp DEPS quadfuzz::sim quadfuzz::runtime quadfuzz::config)
