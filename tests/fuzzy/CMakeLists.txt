qf_add_test(test_fuzzy
  SOURCES test_fixed.cpp test_flc_hand.cpp test_fll.cpp test_q_rule_base.cpp
  DEPS quadfuzz::fuzzy LABELS fuzzy)
target_compile_definitions(test_fuzzy PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

qf_add_test(test_fuzzy_alloc SOURCES test_flc_alloc.cpp DEPS quadfuzz::fuzzy qf_alloc_counter
            LABELS fuzzy)

# Bit-identical results across targets against a table written on the host.
qf_add_test(test_fuzzy_golden SOURCES test_fuzzy_golden.cpp DEPS quadfuzz::fuzzy LABELS fuzzy)
target_compile_definitions(test_fuzzy_golden PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(QF_CORE_ONLY)
  return()  # fuzzylite, the oracle, is a host library
endif()
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)  # test oracle only
qf_add_test(test_fuzzy_oracle SOURCES test_flc_oracle.cpp DEPS quadfuzz::fuzzy
            PkgConfig::FUZZYLITE LABELS fuzzy)
target_compile_definitions(test_fuzzy_oracle PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Writes tests/fuzzy/data/approach_golden.csv (see its header); not a test.
add_executable(make_fuzzy_golden make_fuzzy_golden.cpp)
target_link_libraries(make_fuzzy_golden PRIVATE quadfuzz::fuzzy)
qf_warnings(make_fuzzy_golden)
set_target_properties(make_fuzzy_golden PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
