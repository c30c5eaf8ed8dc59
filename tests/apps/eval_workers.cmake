# cmake -P: quadfuzz eval in ODE over 1, 2 and 3 worker processes gives the same records and
# aggregate (every field but the wall-clock ones and the worker count), in start order.
foreach(w 1 2 3)
  execute_process(COMMAND ${QUADFUZZ} eval --scenario ${SCENARIO} --starts ${STARTS} --json
                          --workers ${w}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out_${w} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz eval --workers ${w} failed (${rc}): ${err}")
  endif()
  string(REGEX REPLACE "\"(wall_time_s|workers|trials_in)\": [^,\n]*" "" out_${w} "${out_${w}}")
endforeach()
foreach(w 2 3)
  if(NOT out_1 STREQUAL out_${w})
    message(FATAL_ERROR "--workers ${w} differs from --workers 1:\n${out_1}\n---\n${out_${w}}")
  endif()
endforeach()
string(REGEX MATCHALL "\"start\": [0-9]+" order "${out_1}")
if(NOT order STREQUAL "\"start\": 1;\"start\": 2;\"start\": 3")
  message(FATAL_ERROR "runs not in start order: ${order}")
endif()
