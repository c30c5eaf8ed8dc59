qf_add_test(test_scenario SOURCES test_scenario.cpp DEPS quadfuzz::scenario LABELS scenario)
target_compile_definitions(test_scenario PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
