# A downstream project: finds an installed quadfuzz and links its targets.
cmake_minimum_required(VERSION 3.25)
project(quadfuzz_consumer LANGUAGES CXX)
find_package(quadfuzz CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE quadfuzz::lcmtypes quadfuzz::fuzzy quadfuzz::gait)
