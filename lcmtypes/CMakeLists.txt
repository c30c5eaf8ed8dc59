# Message types: generated at build time by lcm-gen into the build tree, never committed.
#   quadfuzz::lcmtypes      header-only C++ interface target (generated headers + channels.hpp)
#   quadfuzz_lcmtypes_jar   the Java classes, for lcm-spy (host builds with a JDK only)

find_program(LCM_GEN lcm-gen REQUIRED)  # a host program, also when cross-compiling
if(NOT QF_CORE_ONLY)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCM REQUIRED IMPORTED_TARGET GLOBAL lcm)
endif()

file(GLOB QF_LCM_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.lcm")
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(cpp_out "")
set(java_out "")
foreach(lcm_file IN LISTS QF_LCM_FILES)
  get_filename_component(type ${lcm_file} NAME_WE)
  list(APPEND cpp_out "${gen_dir}/cpp/quadfuzz/${type}.hpp")
  list(APPEND java_out "${gen_dir}/java/quadfuzz/${type}.java")
endforeach()

add_custom_command(
  OUTPUT ${cpp_out}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath "${gen_dir}/cpp" ${QF_LCM_FILES}
  DEPENDS ${QF_LCM_FILES}
  COMMENT "lcm-gen: C++ message types"
  VERBATIM)
add_custom_target(quadfuzz_lcmtypes_cpp DEPENDS ${cpp_out})

add_library(quadfuzz_lcmtypes INTERFACE)
add_library(quadfuzz::lcmtypes ALIAS quadfuzz_lcmtypes)
set_target_properties(quadfuzz_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)
add_dependencies(quadfuzz_lcmtypes quadfuzz_lcmtypes_cpp)
# SYSTEM: the generated code is not ours to warn about.
target_include_directories(quadfuzz_lcmtypes SYSTEM INTERFACE
  $<BUILD_INTERFACE:${gen_dir}/cpp>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(quadfuzz_lcmtypes INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The generated code needs only <lcm/lcm_coretypes.h> (header-only, Debian liblcm-dev);
# code that talks on the bus links PkgConfig::LCM itself. The on-robot build takes that one
# header from the host's package (it is plain C99 and the same for every target) into the
# build tree, so that the host's /usr/include never reaches the cross compiler.
if(QF_CORE_ONLY)
  find_file(QF_LCM_CORETYPES lcm_coretypes.h PATHS /usr/include/lcm NO_DEFAULT_PATH
            NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(COPY ${QF_LCM_CORETYPES} DESTINATION "${gen_dir}/cpp/lcm")
endif()
target_compile_features(quadfuzz_lcmtypes INTERFACE cxx_std_20)
# LCM 1.3.1's lcm_coretypes.h encodes and decodes doubles through int64_t pointers, which
# breaks strict aliasing: at -O2 GCC reads a decoded double before the decode has written it
# (seen: joint_targets_t.position_rad read as 0). Every user of the generated types needs
# -fno-strict-aliasing.
target_compile_options(quadfuzz_lcmtypes INTERFACE -fno-strict-aliasing)
install(TARGETS quadfuzz_lcmtypes EXPORT quadfuzzTargets)
install(DIRECTORY "${gen_dir}/cpp/quadfuzz" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*_t.hpp")

# Java classes for lcm-spy / lcm-logplayer-gui.
if(QF_CORE_ONLY)
  return()
endif()
find_package(Java COMPONENTS Development)
set(LCM_JAR "/usr/share/java/lcm.jar" CACHE FILEPATH "LCM's Java runtime (Debian liblcm-java)")
if(Java_FOUND AND EXISTS "${LCM_JAR}" AND NOT CMAKE_CROSSCOMPILING)
  include(UseJava)
  add_custom_command(
    OUTPUT ${java_out}
    COMMAND ${LCM_GEN} --java --jpath "${gen_dir}/java" ${QF_LCM_FILES}
    DEPENDS ${QF_LCM_FILES}
    COMMENT "lcm-gen: Java message types"
    VERBATIM)
  add_jar(quadfuzz_lcmtypes_jar SOURCES ${java_out} INCLUDE_JARS "${LCM_JAR}"
          OUTPUT_NAME quadfuzz-lcmtypes OUTPUT_DIR "${CMAKE_BINARY_DIR}/share/java")
  install_jar(quadfuzz_lcmtypes_jar DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
else()
  message(STATUS "quadfuzz: no JDK or ${LCM_JAR}: the Java types jar for lcm-spy is not built")
endif()
