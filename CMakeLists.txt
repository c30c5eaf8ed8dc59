cmake_minimum_required(VERSION 3.25)
project(quadfuzz VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Hybrid-learning fuzzy control stack for small quadruped robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(QF_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
option(QF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(QF_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset; not with QF_SANITIZE)" OFF)
if(QF_SANITIZE AND QF_SANITIZE_THREAD)
  message(FATAL_ERROR "QF_SANITIZE and QF_SANITIZE_THREAD exclude each other")
endif()
# The libFuzzer targets of tests/fuzz (clang only; meant beside QF_SANITIZE: the asan preset).
option(QF_FUZZ "Build the libFuzzer targets and their ctest runs (label fuzz)" OFF)
if(QF_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QF_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
# The on-robot build (the cross presets): only what runs on the robot -- fuzzy, gait,
# behaviors, the LCM-free runtime, the message types' encoding -- and their tests; no
# simulator, no host programs, no host-only test oracles.
option(QF_CORE_ONLY "Build only the on-robot libraries and their tests" OFF)
option(QF_CORE_NO_EXCEPTIONS "Compile the core libraries with -fno-exceptions -fno-rtti" OFF)
# The big-endian mips preset: the byte-order check alone (the message encoding's tests
# against the host's table); the other core tests run on mipsel, armhf and aarch64.
option(QF_TESTS_BYTE_ORDER_ONLY "Build only the message encoding's tests" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(QuadfuzzTargets)   # qf_add_module(), warnings, sanitizers

if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()

# LCM's library: the host's through pkg-config (lcmtypes/), or, in the on-robot build, the
# target's from Debian's packages of its architecture (tools/fetch-target-lcm), which builds
# quadfuzz-robot for the target; without it the core alone.
set(QF_LCM_LIB PkgConfig::LCM)
set(QF_WITH_LCM ON)
if(QF_CORE_ONLY)
  set(QF_TARGET_LCM_ROOT "" CACHE PATH "LCM unpacked for the target (tools/fetch-target-lcm)")
  set(_lcm_dir "${QF_TARGET_LCM_ROOT}/usr/lib/${QF_TRIPLET}")
  if(QF_TARGET_LCM_ROOT AND EXISTS "${_lcm_dir}/liblcm.so")
    add_library(qf_target_lcm SHARED IMPORTED GLOBAL)
    set_target_properties(qf_target_lcm PROPERTIES
      IMPORTED_LOCATION "${_lcm_dir}/liblcm.so"
      INTERFACE_INCLUDE_DIRECTORIES "${QF_TARGET_LCM_ROOT}/usr/include"
      INTERFACE_LINK_OPTIONS "-Wl,-rpath-link,${_lcm_dir}")
    set(QF_LCM_LIB qf_target_lcm)
    # liblcm and glib for the target's loader (tests pass it to qemu as LD_LIBRARY_PATH).
    set(QF_TARGET_LIBRARY_PATH "${_lcm_dir}")
    message(STATUS "quadfuzz: LCM for ${QF_TRIPLET} from ${QF_TARGET_LCM_ROOT}: quadfuzz-robot")
  else()
    set(QF_WITH_LCM OFF)
    message(STATUS "quadfuzz: no LCM for the target (QF_TARGET_LCM_ROOT='${QF_TARGET_LCM_ROOT}'): "
                   "the core libraries only, no quadfuzz-robot")
  endif()
endif()

add_subdirectory(lcmtypes)
add_subdirectory(src)
if(QF_CORE_ONLY)
  add_subdirectory(tools/footprint)
endif()

if(QF_BUILD_TESTS)
  enable_testing()
  if(CMAKE_CROSSCOMPILING)
    # Debian's GoogleTest sources, built with the cross compiler (the host's libgtest is
    # x86-64). gtest_discover_tests runs the binaries through CMAKE_CROSSCOMPILING_EMULATOR.
    set(QF_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources (Debian googletest)")
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory(${QF_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
  else()
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(QF_BUILD_BENCHMARKS AND NOT QF_CORE_ONLY AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

if(QF_CORE_ONLY)
  return()  # the package export below describes the host build's targets
endif()

# --- install and export: find_package(quadfuzz CONFIG) in another project -----------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/quadfuzz DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT quadfuzzTargets NAMESPACE quadfuzz:: FILE quadfuzzTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadfuzz)
configure_package_config_file(cmake/quadfuzzConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/quadfuzzConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadfuzz)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/quadfuzzConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/quadfuzzConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/quadfuzzConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadfuzz)
