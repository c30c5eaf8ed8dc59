qf_add_test(test_learning SOURCES test_payoff.cpp test_ga.cpp test_step_model.cpp test_identify.cpp test_env.cpp test_structure.cpp test_run.cpp test_diagnosis.cpp test_gait_learning.cpp
            DEPS quadfuzz::learning quadfuzz::trials quadfuzz::config
            LABELS learning)
target_compile_definitions(test_learning PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
