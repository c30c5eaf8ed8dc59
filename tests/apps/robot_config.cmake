# cmake -P: the robot configuration file reaches the controller. quadfuzz eval (step-model
# env, three starts) gives the same records with the shipped config/robot.toml as with the
# defaults in code (it names every default), and other records with a file that changes
# one parameter.
foreach(run defaults shipped changed)
  set(extra "")
  if(run STREQUAL "shipped")
    set(extra --config ${SHIPPED})
  elseif(run STREQUAL "changed")
    set(extra --config ${CHANGED})
  endif()
  execute_process(COMMAND ${QUADFUZZ} eval --scenario ${SCENARIO} --starts ${STARTS} --env step
                          --json ${extra}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out_${run} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quadfuzz eval (${run}) failed (${rc}): ${err}")
  endif()
  string(REGEX REPLACE "\"wall_time_s\": [^,\n]*" "" out_${run} "${out_${run}}")
endforeach()
if(NOT out_defaults STREQUAL out_shipped)
  message(FATAL_ERROR "config/robot.toml differs from the defaults in code:\n${out_defaults}\n---\n${out_shipped}")
endif()
if(out_defaults STREQUAL out_changed)
  message(FATAL_ERROR "${CHANGED} changed nothing:\n${out_changed}")
endif()
