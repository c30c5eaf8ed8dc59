# Install into a scratch prefix, then build and run a consumer that uses find_package(quadfuzz).
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(consumer_build "${CMAKE_CURRENT_BINARY_DIR}/consumer")
add_test(NAME install.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCONSUMER_BUILD=${consumer_build}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 180)
