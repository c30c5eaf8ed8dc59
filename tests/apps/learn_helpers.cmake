# Helpers of the cmake -P scripts that run `quadfuzz learn` (learn_resume.cmake,
# learn_margins.cmake); QUADFUZZ is the program.

# learn(ARGS...): quadfuzz learn ARGS, a fatal error naming them if it fails.
function(learn)
  execute_process(COMMAND ${QUADFUZZ} learn ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz learn ${ARGN} failed (${rc}): ${err}")
  endif()
endfunction()

# fitness_rows(FILE VAR): a run's fitness.csv, each line without its last field (elapsed_s,
# the wall clock), as a list in VAR.
function(fitness_rows file var)
  file(STRINGS ${file} rows)
  set(kept "")
  foreach(row IN LISTS rows)
    string(REGEX REPLACE ",[^,]*$" "" row "${row}")
    list(APPEND kept "${row}")
  endforeach()
  set(${var} "${kept}" PARENT_SCOPE)
endfunction()
