# The programs. `quadfuzz` is the host CLI (exceptions, heap and I/O are fine here);
# quadfuzz-robot also builds for the targets.
#
# Their data (config/, models/) is share/quadfuzz/ beside bin/ (data_dir.hpp): installed there,
# and linked there in the build tree, so neither the programs nor an install prefix need the
# source tree.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share/quadfuzz")
foreach(dir config models)
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${dir}" "${CMAKE_BINARY_DIR}/share/quadfuzz/${dir}" SYMBOLIC)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}/" DESTINATION ${CMAKE_INSTALL_DATADIR}/quadfuzz/${dir})
endforeach()
if(NOT QF_CORE_ONLY)
add_executable(quadfuzz main.cpp flc_command.cpp motion_command.cpp sim_command.cpp setup.cpp robot_setup.cpp
                        data_dir.cpp csv.cpp eval_command.cpp identify_command.cpp learn_command.cpp learn_gait_command.cpp
                        match_command.cpp)
target_link_libraries(quadfuzz PRIVATE quadfuzz::fuzzy quadfuzz::runtime_lcm quadfuzz::lockstep quadfuzz::learning quadfuzz::config quadfuzz::trials quadfuzz::match CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
qf_warnings(quadfuzz)
install(TARGETS quadfuzz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The on-robot controller program: behaviours + gait on LCM.
add_executable(quadfuzz-robot robot_main.cpp robot_setup.cpp data_dir.cpp)
target_link_libraries(quadfuzz-robot PRIVATE quadfuzz::runtime_lcm quadfuzz::config CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
if(NOT QF_CORE_ONLY)  # on the host it also reads scenario files (--scenario)
  target_link_libraries(quadfuzz-robot PRIVATE quadfuzz::scenario quadfuzz::match)
  target_compile_definitions(quadfuzz-robot PRIVATE QF_ROBOT_READS_SCENARIOS)
endif()
qf_warnings(quadfuzz-robot)
install(TARGETS quadfuzz-robot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
