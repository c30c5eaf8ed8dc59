add_subdirectory(fuzzy)
add_subdirectory(apps)
