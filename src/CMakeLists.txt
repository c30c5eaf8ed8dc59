# The core (on-robot) libraries first; the simulator and the host programs only in the host
# build (QF_CORE_ONLY off).
add_subdirectory(core)
add_subdirectory(fuzzy)
add_subdirectory(gait)
add_subdirectory(localisation)
add_subdirectory(behaviors)
add_subdirectory(runtime)

# Headers-only libraries of the host programs and quadfuzz-robot (CLI11, nlohmann/json,
# toml++ used headers-only): from the host's packages; in the on-robot build the same headers
# (they are the same for every target), copied into the build tree so that /usr/include
# stays out of the cross compiler's path.
add_library(qf_toml INTERFACE)
if(QF_CORE_ONLY)
  set(host_headers "${CMAKE_BINARY_DIR}/host-headers")
  foreach(dir CLI nlohmann toml++)
    if(NOT EXISTS "/usr/include/${dir}")
      message(FATAL_ERROR "quadfuzz-robot needs /usr/include/${dir} (tools/install-deps)")
    endif()
    file(COPY "/usr/include/${dir}" DESTINATION "${host_headers}")
  endforeach()
  add_library(qf_host_headers INTERFACE)
  target_include_directories(qf_host_headers SYSTEM INTERFACE "${host_headers}")
  add_library(CLI11::CLI11 ALIAS qf_host_headers)
  add_library(nlohmann_json::nlohmann_json ALIAS qf_host_headers)
  target_link_libraries(qf_toml INTERFACE qf_host_headers)
else()
  find_package(CLI11 CONFIG REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
endif()
install(TARGETS qf_toml EXPORT quadfuzzTargets)

if(QF_WITH_LCM OR NOT QF_CORE_ONLY)
  add_subdirectory(config)  # quadfuzz-robot's parameters and the host's TOML reader
endif()
if(NOT QF_CORE_ONLY)
  add_subdirectory(sim)
  add_subdirectory(scenario)
  add_subdirectory(learning)
  add_subdirectory(trials)
  add_subdirectory(match)
  set(QF_HAVE_MPI ${QF_HAVE_MPI} PARENT_SCOPE)
endif()
if(QF_WITH_LCM)
  add_subdirectory(apps)  # the on-robot build: quadfuzz-robot only
endif()
