qf_add_test(test_behaviors
  SOURCES test_perception.cpp test_attacker.cpp test_localiser.cpp test_team.cpp
  DEPS quadfuzz::behaviors qf_alloc_counter LABELS behaviors)
target_compile_definitions(test_behaviors PRIVATE QF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
