qf_add_test(test_gait
  SOURCES test_leg_kinematics.cpp test_paw_trajectory.cpp test_walk_engine.cpp test_kick.cpp
  DEPS quadfuzz::gait qf_alloc_counter LABELS gait)
