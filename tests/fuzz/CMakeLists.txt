# libFuzzer targets (QF_FUZZ: clang, with QF_SANITIZE's ASan + UBSan): every reader of
# outside input -- the FLL reader, the scenario, step-model, robot-configuration, gait and
# URDF readers, the starts file, every LCM message decoder, the checkpoint readers.
#
# ctest runs each for QF_FUZZ_SECONDS (label fuzz) from its seed corpus: the shipped files
# of that kind (config/, models/, tests/...) and tests/fuzz/corpus/<target>/, which holds the
# inputs a reader needs a selector byte for and every regression input a finding left. New
# inputs go to the build tree's corpus, never into the sources. Longer runs: docs/reliability.md.
set(QF_FUZZ_SECONDS 4 CACHE STRING "seconds each fuzz target runs in ctest")
set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

function(qf_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE ${QF_FUZZ_COVERAGE})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  qf_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  set(work "${CMAKE_BINARY_DIR}/fuzz/corpus/${name}")
  file(MAKE_DIRECTORY "${work}")
  set(seeds "")
  foreach(s IN LISTS ARG_SEEDS)
    list(APPEND seeds "${s}")
  endforeach()
  if(EXISTS "${corpus}/${name}")
    list(APPEND seeds "${corpus}/${name}")
  endif()
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz/findings")
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=${QF_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -max_len=65536 -print_final_stats=1
                   -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/findings/${name}- "${work}" ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

set(src "${PROJECT_SOURCE_DIR}")
qf_fuzz_target(fuzz_fll SOURCES fuzz_fll.cpp DEPS quadfuzz::fuzzy
               SEEDS ${src}/config ${src}/tests/fuzzy/data)
qf_fuzz_target(fuzz_scenario SOURCES fuzz_scenario.cpp DEPS quadfuzz::scenario
               SEEDS ${src}/config ${src}/tests/apps)
qf_fuzz_target(fuzz_step_model SOURCES fuzz_step_model.cpp DEPS quadfuzz::learning
               SEEDS ${src}/config ${src}/tests/apps)
qf_fuzz_target(fuzz_robot_config SOURCES fuzz_robot_config.cpp DEPS quadfuzz::config)
qf_fuzz_target(fuzz_urdf SOURCES fuzz_urdf.cpp DEPS quadfuzz::sim SEEDS ${src}/models)
qf_fuzz_target(fuzz_starts SOURCES fuzz_starts.cpp ${src}/src/apps/csv.cpp DEPS quadfuzz::sim
               SEEDS ${src}/config ${src}/tests/apps ${src}/tests/apps/hostile)
qf_fuzz_target(fuzz_lcm_messages SOURCES fuzz_lcm_messages.cpp DEPS quadfuzz::lcmtypes)
qf_fuzz_target(fuzz_checkpoint SOURCES fuzz_checkpoint.cpp DEPS quadfuzz::learning)
