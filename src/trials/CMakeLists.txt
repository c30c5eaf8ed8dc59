# quadfuzz_trials -- batches of independent trials in this process, in worker processes, or
# across MPI ranks (include/quadfuzz/trials/trials.hpp). Host programs only: not installed
# (the programs link it), so an install's find_package(quadfuzz) never needs MPI.
#
# MPI is a build option: QF_WITH_MPI=AUTO (default) uses Open MPI where it is found, ON
# requires it, OFF leaves it out. The core and the cross targets never see it.
find_package(nlohmann_json 3 REQUIRED)
add_library(quadfuzz_trials STATIC runner.cpp workers.cpp)
add_library(quadfuzz::trials ALIAS quadfuzz_trials)
target_include_directories(quadfuzz_trials PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quadfuzz_trials PUBLIC nlohmann_json::nlohmann_json)
target_compile_features(quadfuzz_trials PUBLIC cxx_std_20)
qf_warnings(quadfuzz_trials)
set(QF_WITH_MPI AUTO CACHE STRING "Trials across MPI ranks: AUTO (where Open MPI is found), ON, OFF")
set_property(CACHE QF_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(QF_HAVE_MPI OFF PARENT_SCOPE)
if(NOT QF_WITH_MPI STREQUAL "OFF")
  if(QF_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    target_sources(quadfuzz_trials PRIVATE mpi_runner.cpp)
    target_compile_definitions(quadfuzz_trials PRIVATE QF_HAVE_MPI)
    target_link_libraries(quadfuzz_trials PRIVATE MPI::MPI_CXX)
    set(QF_HAVE_MPI ON PARENT_SCOPE)
    message(STATUS "quadfuzz: trials across MPI ranks (MPI ${MPI_CXX_VERSION})")
  else()
    message(STATUS "quadfuzz: no MPI found; --mpi is not available (tools/install-deps)")
  endif()
endif()
