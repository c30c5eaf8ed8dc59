# cmake -P: `quadfuzz sim --starts FILE --start N [--seed B]` replays run N of `quadfuzz eval
# --starts FILE [--seed B]` to the digit: the same seed, steps and final poses of robot and ball.
execute_process(COMMAND ${QUADFUZZ} eval --scenario ${SCENARIO} --starts ${STARTS} --seed 5
                        --workers 1 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE eval_out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "quadfuzz eval failed (${rc}): ${err}")
endif()
string(JSON n LENGTH "${eval_out}" runs)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  math(EXPR row "${i} + 1")
  execute_process(COMMAND ${QUADFUZZ} sim --scenario ${SCENARIO} --starts ${STARTS} --start ${row}
                          --seed 5 --json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE sim_out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz sim --start ${row} failed (${rc}): ${err}")
  endif()
  foreach(key seed steps final_x_mm final_y_mm final_heading_deg final_ball_x_mm final_ball_y_mm)
    string(JSON want GET "${eval_out}" runs ${i} ${key})
    string(JSON got GET "${sim_out}" ${key})
    if(NOT want STREQUAL got)
      message(FATAL_ERROR "start ${row}: ${key} is ${got} in sim, ${want} in eval's run")
    endif()
  endforeach()
endforeach()
