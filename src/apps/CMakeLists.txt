# The programs. `quadfuzz` is the host CLI (exceptions, heap and I/O are fine here);
# quadfuzz-robot also builds for the targets.
if(QF_CORE_ONLY)
  # CLI11 and nlohmann/json are headers only and the same for every target: the host's
  # packages' headers, copied into the build tree so that /usr/include stays out of the
  # cross compiler's path.
  set(host_headers "${CMAKE_BINARY_DIR}/host-headers")
  foreach(dir CLI nlohmann)
    if(NOT EXISTS "/usr/include/${dir}")
      message(FATAL_ERROR "quadfuzz-robot needs /usr/include/${dir} (tools/install-deps)")
    endif()
    file(COPY "/usr/include/${dir}" DESTINATION "${host_headers}")
  endforeach()
  add_library(qf_host_headers INTERFACE)
  target_include_directories(qf_host_headers SYSTEM INTERFACE "${host_headers}")
  add_library(CLI11::CLI11 ALIAS qf_host_headers)
  add_library(nlohmann_json::nlohmann_json ALIAS qf_host_headers)
else()
  find_package(CLI11 CONFIG REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
endif()

if(NOT QF_CORE_ONLY)
add_executable(quadfuzz main.cpp flc_command.cpp motion_command.cpp sim_command.cpp setup.cpp robot_setup.cpp
                        eval_command.cpp workers.cpp identify_command.cpp learn_command.cpp)
target_compile_definitions(quadfuzz PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(quadfuzz PRIVATE quadfuzz::fuzzy quadfuzz::runtime_lcm quadfuzz::lockstep quadfuzz::learning CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
qf_warnings(quadfuzz)
install(TARGETS quadfuzz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The on-robot controller program: behaviours + gait on LCM.
add_executable(quadfuzz-robot robot_main.cpp robot_setup.cpp)
target_compile_definitions(quadfuzz-robot PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(quadfuzz-robot PRIVATE quadfuzz::runtime_lcm CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
qf_warnings(quadfuzz-robot)
install(TARGETS quadfuzz-robot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
