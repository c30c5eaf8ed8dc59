# Tests mirror src/: one folder per module, plus the install/export check.
find_package(PkgConfig REQUIRED)
add_subdirectory(lcmtypes)
add_subdirectory(fuzzy)
add_subdirectory(apps)
add_subdirectory(install)
