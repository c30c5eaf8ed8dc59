# Tests mirror src/: one folder per module, plus the install/export check.
find_package(PkgConfig REQUIRED)
# QF_CORE_ONLY (the on-robot build) keeps the tests of the core libraries and of the message
# encoding, and drops those that need the simulator, LCM's library or a host-only oracle.

add_library(qf_alloc_counter STATIC support/alloc_counter.cpp)  # counts heap allocations
qf_warnings(qf_alloc_counter)

add_subdirectory(lcmtypes)
if(QF_TESTS_BYTE_ORDER_ONLY)
  return()
endif()
add_subdirectory(core)
add_subdirectory(fuzzy)
add_subdirectory(gait)
add_subdirectory(localisation)
add_subdirectory(behaviors)
add_subdirectory(runtime)
if(QF_WITH_LCM OR NOT QF_CORE_ONLY)
  add_subdirectory(config)
endif()
if(NOT QF_CORE_ONLY)
  add_subdirectory(sim)
  add_subdirectory(scenario)
  add_subdirectory(learning)
  add_subdirectory(trials)
  add_subdirectory(match)
  add_subdirectory(apps)
  add_subdirectory(install)
  if(QF_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
