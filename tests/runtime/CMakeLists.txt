# Label tsan: the tests of threads (the triple buffer, the fixed-rate loop, the LCM
# transports, the distributed processes) that the tsan preset runs under ThreadSanitizer.
qf_add_test(test_runtime SOURCES test_runtime.cpp DEPS quadfuzz::runtime qf_alloc_counter
            LABELS runtime tsan)
qf_add_test(test_robot_controller SOURCES test_robot_controller.cpp
            DEPS quadfuzz::runtime qf_alloc_counter LABELS runtime)
target_compile_definitions(test_robot_controller PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(QF_CORE_ONLY)
  if(QF_WITH_LCM)
    # quadfuzz-robot built for the target, run through the emulator with the target's LCM.
    set(run ${CMAKE_CROSSCOMPILING_EMULATOR} -E LD_LIBRARY_PATH=${QF_TARGET_LIBRARY_PATH}
        $<TARGET_FILE:quadfuzz-robot>)
    add_test(NAME robot.runs_on_the_target
             COMMAND ${CMAKE_COMMAND} "-DRUN=${run}" -DFLC=${PROJECT_SOURCE_DIR}/config/approach_ball.fll
                     -DSECONDS=4 -P ${CMAKE_CURRENT_SOURCE_DIR}/robot_on_target.cmake)
    set_tests_properties(robot.runs_on_the_target PROPERTIES LABELS runtime TIMEOUT 150)
  endif()
  return()
endif()
qf_add_test(test_runtime_lcm SOURCES test_lcm_motion_transport.cpp DEPS quadfuzz::runtime_lcm
            LABELS runtime tsan)

# Tests that run the `quadfuzz` program as processes on udpm (in a network namespace with a
# multicast route if the host has none; see tools/with-multicast-route).
find_package(nlohmann_json 3 REQUIRED)
# Labelled runtime and tsan; with LABELS, runtime and those instead (the fault tests run the
# same threads as the plain pairs, which tsan already covers).
function(qf_add_process_test name source)
  cmake_parse_arguments(PT "" "" "LABELS" ${ARGN})
  if(PT_LABELS)
    set(labels "runtime;${PT_LABELS}")
  else()
    set(labels "runtime;tsan")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE quadfuzz::lcmtypes PkgConfig::LCM
                        nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE QF_QUADFUZZ_BIN="$<TARGET_FILE:quadfuzz>"
                             QF_ROBOT_BIN="$<TARGET_FILE:quadfuzz-robot>"
                             QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} quadfuzz quadfuzz-robot)
  qf_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  add_test(NAME runtime.${name}
           COMMAND "${PROJECT_SOURCE_DIR}/tools/with-multicast-route" $<TARGET_FILE:${name}>)
  # RUN_SERIAL: the processes are paced in real time, and sharing the two cores with another
  # test (under tsan, another pair of slowed processes) once left the robot's pose 700 mm off
  # in runtime.distributed_sim_and_robot (59-144 mm alone).
  set_tests_properties(runtime.${name} PROPERTIES LABELS "${labels}" TIMEOUT 120 RUN_SERIAL TRUE
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()
# the motion node alone; the simulator and the motion node together (distributed mode)
qf_add_process_test(motion_node_udpm test_motion_udpm.cpp)
qf_add_process_test(distributed_sim_and_motion test_distributed_sim.cpp)
# the simulator and quadfuzz-robot (behaviours + gait) playing the attacker scenario
qf_add_process_test(distributed_sim_and_robot test_distributed_robot.cpp)
# ... over a faulty bus with a stalled simulator; and under a flood of garbage on every channel
qf_add_process_test(distributed_bus_faults test_distributed_faults.cpp LABELS fault)
qf_add_process_test(distributed_flood test_distributed_flood.cpp LABELS fault)
# a 2 v 2 match: the simulator and four quadfuzz-robot programs
# (its threads are the pair's and the queue's, which test_runtime runs under tsan)
qf_add_process_test(distributed_match test_distributed_match.cpp LABELS match)

# The lockstep runtime: the ODE world and the whole controller (behaviours + gait).
qf_add_test(test_lockstep SOURCES test_lockstep.cpp DEPS quadfuzz::lockstep LABELS runtime)
target_compile_definitions(test_lockstep PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
qf_add_test(test_sim_body SOURCES test_sim_body.cpp DEPS quadfuzz::lockstep LABELS runtime)
qf_add_test(test_faults SOURCES test_faults.cpp DEPS quadfuzz::lockstep LABELS runtime fault)
target_compile_definitions(test_faults PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_sim_body PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
