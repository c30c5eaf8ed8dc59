# cmake -P: the same simulation twice in two processes gives the same trajectory (every
# field of the JSON summary but the wall-clock ones is identical, to the last digit).
foreach(run a b)
  execute_process(COMMAND ${QUADFUZZ} sim --command LF --seconds 3 --seed 11 --json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out_${run} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz sim failed (${rc}): ${err}")
  endif()
  # the wall clock's fields: times, the tick's timing, resident memory
  string(REGEX REPLACE "\"(wall_time_s|real_time_factor|tick_p50_us|tick_p99_us|tick_max_us)\": [^,\n]*" ""
         out_${run} "${out_${run}}")
  string(REGEX REPLACE "\"rss_kib\": \\[[-0-9, \n]*\\]" "" out_${run} "${out_${run}}")
endforeach()
if(NOT out_a STREQUAL out_b)
  message(FATAL_ERROR "runs differ:\n${out_a}\n---\n${out_b}")
endif()
string(FIND "${out_a}" "\"final_x_mm\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "no final_x_mm in the summary:\n${out_a}")
endif()
