qf_add_test(test_trials SOURCES test_trials.cpp DEPS quadfuzz::trials LABELS trials)

# Across MPI ranks on this machine (2-3 ranks share its cores: --oversubscribe; a root
# shell needs --allow-run-as-root): the same results as one process.
if(QF_HAVE_MPI)
  find_program(QF_MPIRUN NAMES mpirun mpiexec REQUIRED)
  add_test(NAME trials.mpi_ranks_give_the_single_process_result
           COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz> -DMPIRUN=${QF_MPIRUN}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_ranks.cmake)
  set_tests_properties(trials.mpi_ranks_give_the_single_process_result
                       PROPERTIES LABELS "trials;mpi" TIMEOUT 300 RUN_SERIAL ON)
endif()
