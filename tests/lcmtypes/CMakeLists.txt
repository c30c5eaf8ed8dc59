qf_add_test(test_lcmtypes SOURCES test_messages.cpp DEPS quadfuzz::lcmtypes LABELS lcmtypes)
# The byte-order check: the same bytes on every target as in a table written on the host.
qf_add_test(test_lcm_golden SOURCES test_lcm_golden.cpp DEPS quadfuzz::lcmtypes LABELS lcmtypes)
target_compile_definitions(test_lcm_golden PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(QF_CORE_ONLY)
  return()
endif()

# Writes tests/lcmtypes/data/encoded_golden.txt (see encoded.hpp); not a test.
add_executable(make_lcm_golden make_lcm_golden.cpp)
target_link_libraries(make_lcm_golden PRIVATE quadfuzz::lcmtypes)
qf_warnings(make_lcm_golden)
set_target_properties(make_lcm_golden PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")

# The bus tests need liblcm itself.
add_executable(test_lcm_bus test_bus.cpp)
target_link_libraries(test_lcm_bus PRIVATE quadfuzz::lcmtypes PkgConfig::LCM GTest::gtest
                                           GTest::gtest_main)
qf_warnings(test_lcm_bus)
set_target_properties(test_lcm_bus PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
add_test(NAME lcm_bus.memq COMMAND test_lcm_bus --gtest_filter=Memq*)
# udpm needs a multicast route: the wrapper runs the test in a network namespace of its own
# with `ip route add 239.0.0.0/8 dev lo` when the host has none (or the test skips and says so).
add_test(NAME lcm_bus.udpm
         COMMAND "${PROJECT_SOURCE_DIR}/tools/with-multicast-route" $<TARGET_FILE:test_lcm_bus>
                 --gtest_filter=Udpm*)
set_tests_properties(lcm_bus.memq lcm_bus.udpm PROPERTIES LABELS "lcmtypes;tsan" TIMEOUT 60)
set_tests_properties(lcm_bus.udpm PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
