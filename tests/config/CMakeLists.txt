qf_add_test(test_config SOURCES test_toml_reader.cpp test_robot_config.cpp test_gait_config.cpp
            DEPS quadfuzz::config LABELS config)
target_compile_definitions(test_config PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
