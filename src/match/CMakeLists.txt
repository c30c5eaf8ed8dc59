# quadfuzz::match -- a simulated match: several robots in one ODE world, their team layer's
# messages through a simulated wireless, the game controller (docs/match.md). Host side.
qf_add_module(match SOURCES match.cpp game_controller.cpp bus_robots.cpp
              DEPS quadfuzz::lockstep quadfuzz::scenario quadfuzz::sim quadfuzz::behaviors)
