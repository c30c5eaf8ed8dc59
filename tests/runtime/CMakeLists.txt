qf_add_test(test_runtime SOURCES test_runtime.cpp DEPS quadfuzz::runtime qf_alloc_counter
            LABELS runtime)
qf_add_test(test_runtime_lcm SOURCES test_lcm_motion_transport.cpp DEPS quadfuzz::runtime_lcm
            LABELS runtime)

# The motion node as a process on udpm (in a network namespace with a multicast route if
# the host has none; see tools/with-multicast-route).
find_package(nlohmann_json 3 REQUIRED)
add_executable(test_motion_udpm test_motion_udpm.cpp)
target_link_libraries(test_motion_udpm PRIVATE quadfuzz::lcmtypes PkgConfig::LCM
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_motion_udpm PRIVATE QF_QUADFUZZ_BIN="$<TARGET_FILE:quadfuzz>")
add_dependencies(test_motion_udpm quadfuzz)
qf_warnings(test_motion_udpm)
set_target_properties(test_motion_udpm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
add_test(NAME runtime.motion_node_udpm
         COMMAND "${PROJECT_SOURCE_DIR}/tools/with-multicast-route" $<TARGET_FILE:test_motion_udpm>)
set_tests_properties(runtime.motion_node_udpm PROPERTIES LABELS runtime TIMEOUT 60
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

add_executable(test_distributed_sim test_distributed_sim.cpp)
target_link_libraries(test_distributed_sim PRIVATE quadfuzz::lcmtypes PkgConfig::LCM
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_distributed_sim PRIVATE QF_QUADFUZZ_BIN="$<TARGET_FILE:quadfuzz>")
add_dependencies(test_distributed_sim quadfuzz)
qf_warnings(test_distributed_sim)
set_target_properties(test_distributed_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
add_test(NAME runtime.distributed_sim_and_motion
         COMMAND "${PROJECT_SOURCE_DIR}/tools/with-multicast-route" $<TARGET_FILE:test_distributed_sim>)
set_tests_properties(runtime.distributed_sim_and_motion PROPERTIES LABELS runtime TIMEOUT 60
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
