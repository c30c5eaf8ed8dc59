# Google Benchmark programs (docs/architecture.md §11: benchmarks, not timed tests).
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)  # the baseline, bench only

add_executable(bench_fuzzy bench_fuzzy.cpp)
target_link_libraries(bench_fuzzy PRIVATE quadfuzz::fuzzy PkgConfig::FUZZYLITE benchmark::benchmark)
target_compile_definitions(bench_fuzzy PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
qf_warnings(bench_fuzzy)

# Instruction counts under callgrind: runs N inferences of one engine (tools/bench-callgrind).
add_executable(fuzzy_inference_loop fuzzy_inference_loop.cpp)
target_link_libraries(fuzzy_inference_loop PRIVATE quadfuzz::fuzzy PkgConfig::FUZZYLITE)
target_compile_definitions(fuzzy_inference_loop PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
qf_warnings(fuzzy_inference_loop)

add_executable(bench_gait bench_gait.cpp)
target_link_libraries(bench_gait PRIVATE quadfuzz::gait quadfuzz::runtime benchmark::benchmark)
qf_warnings(bench_gait)

add_executable(gait_tick_loop gait_tick_loop.cpp)
target_link_libraries(gait_tick_loop PRIVATE quadfuzz::gait)
qf_warnings(gait_tick_loop)

add_executable(bench_localisation bench_localisation.cpp)
target_link_libraries(bench_localisation PRIVATE quadfuzz::localisation benchmark::benchmark)
qf_warnings(bench_localisation)

add_executable(localisation_step_loop localisation_step_loop.cpp)
target_link_libraries(localisation_step_loop PRIVATE quadfuzz::localisation)
qf_warnings(localisation_step_loop)

# A long soak of the ODE trot under random commands (falls per seed); not a timed test.
find_package(CLI11 CONFIG REQUIRED)
add_executable(gait_soak gait_soak.cpp)
target_link_libraries(gait_soak PRIVATE quadfuzz::sim quadfuzz::runtime quadfuzz::config CLI11::CLI11)
target_compile_definitions(gait_soak PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
qf_warnings(gait_soak)

# The paw kick's reach in ODE by where the ball lies (docs/behaviours.md §5).
add_executable(paw_kick_reach paw_kick_reach.cpp)
target_link_libraries(paw_kick_reach PRIVATE quadfuzz::sim quadfuzz::gait quadfuzz::config CLI11::CLI11)
target_compile_definitions(paw_kick_reach PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
qf_warnings(paw_kick_reach)
