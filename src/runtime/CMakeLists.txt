# quadfuzz::runtime -- the fixed-rate loop and its statistics, the motion node core, and
# transport adapters. The LCM adapter is a separate target so that the LCM-free parts
# cross-compile without LCM.
find_package(Threads REQUIRED)
qf_add_module(runtime CORE SOURCES fixed_rate_loop.cpp motion_node.cpp robot_controller.cpp
              DEPS quadfuzz::gait quadfuzz::behaviors)
if(NOT QF_WITH_LCM)
  return()
endif()
qf_add_module(runtime_lcm SOURCES lcm_motion_transport.cpp lcm_robot_transport.cpp messages.cpp
              DEPS quadfuzz::runtime quadfuzz::lcmtypes ${QF_LCM_LIB} Threads::Threads)
if(QF_CORE_ONLY)
  return()  # the lockstep runtime needs the simulator
endif()
# The lockstep runtime: the ODE world and the robot controller in one process.
qf_add_module(lockstep SOURCES lockstep.cpp sim_body.cpp sim_node.cpp sim_messages.cpp faults.cpp
              DEPS quadfuzz::runtime_lcm quadfuzz::sim quadfuzz::scenario quadfuzz::behaviors)
