# Tests mirror src/: one folder per module, plus the install/export check.
add_subdirectory(lcmtypes)
add_subdirectory(install)
