add_subdirectory(fuzzy)
add_subdirectory(apps)
add_subdirectory(gait)
add_subdirectory(runtime)
