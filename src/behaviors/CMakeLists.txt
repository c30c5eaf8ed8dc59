# quadfuzz::behaviors -- the FSM and its reactive behaviours, head control and the local
# map, the pose on the pitch (localisation): vision -> one-step command. Standard library and
# Eigen only (via fuzzy and gait).
qf_add_module(behaviors CORE
  SOURCES perception.cpp local_map.cpp head_control.cpp behaviors.cpp attacker.cpp localiser.cpp
          team.cpp
  DEPS quadfuzz::fuzzy quadfuzz::gait quadfuzz::localisation)
