qf_add_test(test_sim SOURCES test_sim.cpp test_camera.cpp test_robots.cpp DEPS quadfuzz::sim quadfuzz::gait LABELS sim)
target_compile_definitions(test_sim PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
