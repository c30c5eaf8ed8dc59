# The footprint probe (tools/footprint-report builds it for each target): sizes of the core's
# objects and the stack a controller tick uses, measured on the target (or its emulator).
find_package(Threads REQUIRED)
add_executable(footprint_probe probe.cpp)
target_link_libraries(footprint_probe PRIVATE quadfuzz::runtime Threads::Threads)
qf_warnings(footprint_probe)
