# cmake -P: one more step of actuation delay starts the robot's motion one step (one gait
# cycle, 0.384 s) later, within +-4 ms: the detector (5 mm of body motion, 1 ms steps) and the
# stance's settling, which makes the physics not exactly time-invariant (a few ms).
foreach(d 0 1 2)
  execute_process(COMMAND ${QUADFUZZ} sim --command MF --seconds 3 --delay-steps ${d} --json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz sim failed (${rc}): ${err}")
  endif()
  string(JSON t${d} GET "${out}" first_motion_s)
endforeach()
foreach(pair "0;1" "1;2")
  list(GET pair 0 a)
  list(GET pair 1 b)
  # CMake has no floating point: awk compares.
  execute_process(COMMAND awk "BEGIN { d = ${t${b}} - ${t${a}}; exit (d > 0.380 && d < 0.388) ? 0 : 1 }"
                  RESULT_VARIABLE ok)
  if(NOT ok EQUAL 0)
    message(FATAL_ERROR "delay ${a} -> ${b}: motion started at ${t${a}} s and ${t${b}} s; expected one step (0.384 s) apart")
  endif()
endforeach()
message(STATUS "first motion at ${t0}, ${t1}, ${t2} s for delays 0, 1, 2")
