# quadfuzz::gait -- pattern generator, rectangular paw loci, leg IK/FK, command -> gait
# parameters, joint clipping, and the walk engine's tick. Standard library and Eigen only.
find_package(Eigen3 REQUIRED NO_MODULE)
qf_add_module(gait CORE
  SOURCES leg_kinematics.cpp pattern_generator.cpp paw_trajectory.cpp gait_params.cpp
          joint_clipper.cpp walk_engine.cpp
  DEPS Eigen3::Eigen)
