qf_add_test(test_core SOURCES test_check.cpp DEPS quadfuzz::core LABELS core)
