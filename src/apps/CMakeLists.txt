# The programs. `quadfuzz` is the host CLI (exceptions, heap and I/O are fine here).
find_package(CLI11 CONFIG REQUIRED)
add_executable(quadfuzz main.cpp flc_command.cpp)
target_link_libraries(quadfuzz PRIVATE quadfuzz::fuzzy CLI11::CLI11)
qf_warnings(quadfuzz)
install(TARGETS quadfuzz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
