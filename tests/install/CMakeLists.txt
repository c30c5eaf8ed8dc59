# Install into a scratch prefix, then build and run a consumer that uses find_package(quadfuzz).
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(consumer_build "${CMAKE_CURRENT_BINARY_DIR}/consumer")
add_test(NAME install.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCONSUMER_BUILD=${consumer_build}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 180)

# The installed programs run from the prefix alone (a copy of it, elsewhere).
add_test(NAME install.programs_run_from_the_prefix
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix_programs
    -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/moved_prefix
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_from_prefix.cmake)
set_tests_properties(install.programs_run_from_the_prefix PROPERTIES LABELS install TIMEOUT 180)
