qf_add_test(test_lcmtypes SOURCES test_messages.cpp DEPS quadfuzz::lcmtypes LABELS lcmtypes)
if(QF_CORE_ONLY)
  return()
endif()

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
set_tests_properties(lcm_bus.memq lcm_bus.udpm PROPERTIES LABELS lcmtypes TIMEOUT 60)
set_tests_properties(lcm_bus.udpm PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
