# Tests mirror src/: one folder per module, plus the install/export check.
find_package(PkgConfig REQUIRED)

add_library(qf_alloc_counter STATIC support/alloc_counter.cpp)  # counts heap allocations
qf_warnings(qf_alloc_counter)

add_subdirectory(lcmtypes)
add_subdirectory(fuzzy)
add_subdirectory(gait)
add_subdirectory(behaviors)
add_subdirectory(runtime)
add_subdirectory(sim)
add_subdirectory(apps)
add_subdirectory(install)
