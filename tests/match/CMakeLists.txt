qf_add_test(test_match SOURCES test_match.cpp DEPS quadfuzz::match LABELS match)
target_compile_definitions(test_match PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
