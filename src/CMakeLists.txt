# The core (on-robot) libraries first; the simulator and the host programs only in the host
# build (QF_CORE_ONLY off).
add_subdirectory(fuzzy)
add_subdirectory(gait)
add_subdirectory(behaviors)
add_subdirectory(runtime)
if(NOT QF_CORE_ONLY)
  add_subdirectory(sim)
  add_subdirectory(learning)
endif()
if(QF_WITH_LCM)
  add_subdirectory(apps)  # the on-robot build: quadfuzz-robot only
endif()
