# Helpers shared by every module: one warning set, sanitizers, and the
# qf_add_module() convention (static library quadfuzz_<name>, alias
# quadfuzz::<name>, public headers in include/quadfuzz/<name>/, exported).

set(QF_WARNINGS -Wall -Wextra -Werror)
# Bit-identical floating point across targets: no fused multiply-add contraction (GCC fuses
# a*b+c on ARM and MIPS by default).
add_compile_options(-ffp-contract=off)

set(QF_SANITIZER_LINK "")
if(QF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  set(QF_SANITIZER_LINK -fsanitize=address,undefined)
elseif(QF_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  set(QF_SANITIZER_LINK -fsanitize=thread)
endif()
add_link_options(${QF_SANITIZER_LINK})
# Coverage for libFuzzer where the fuzz targets reach: the libraries (qf_add_module) and the
# targets' own sources; main() only in the targets. Tests and programs go without it (it cost
# about 9 % of an app's TU compile under asan, and its callbacks ran in every test).
set(QF_FUZZ_COVERAGE "")
if(QF_FUZZ)
  set(QF_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

# qf_warnings(<target>): the project's own code compiles warning-free.
function(qf_warnings target)
  target_compile_options(${target} PRIVATE ${QF_WARNINGS})
endfunction()

# qf_add_module(<name> [CORE] SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# CORE: an on-robot library; with QF_CORE_NO_EXCEPTIONS it compiles without exceptions and
# RTTI (it uses neither: docs/architecture.md §8).
function(qf_add_module name)
  cmake_parse_arguments(ARG "CORE" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(quadfuzz_${name} STATIC ${ARG_SOURCES})
  add_library(quadfuzz::${name} ALIAS quadfuzz_${name})
  set_target_properties(quadfuzz_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME quadfuzz_${name}
                                                   POSITION_INDEPENDENT_CODE ON)
  target_include_directories(quadfuzz_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(quadfuzz_${name} PUBLIC cxx_std_20)
  target_link_libraries(quadfuzz_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  qf_warnings(quadfuzz_${name})
  target_compile_options(quadfuzz_${name} PRIVATE ${QF_FUZZ_COVERAGE})
  if(ARG_CORE AND QF_CORE_NO_EXCEPTIONS)
    target_compile_options(quadfuzz_${name} PRIVATE -fno-exceptions -fno-rtti)
  endif()
  if(QF_SANITIZER_LINK)  # instrumented archives need the sanitizer runtimes wherever linked
    target_link_options(quadfuzz_${name} INTERFACE ${QF_SANITIZER_LINK})
  endif()
  install(TARGETS quadfuzz_${name} EXPORT quadfuzzTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# qf_add_test(<name> SOURCES ... DEPS ...): one GoogleTest binary, tests discovered by ctest.
function(qf_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  qf_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)
  # The labels, set after discovery on the tests it found (<name>_TESTS): gtest_discover_tests
  # (CMake 3.25) cannot pass a property holding a list, such as two labels.
  if(ARG_LABELS)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_file}"
         "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()
