# cmake -P script: cmake --install into a prefix, copy the prefix elsewhere (the install
# location and the source tree play no part after that), then run the installed programs
# from the copy on their default data: quadfuzz-robot for a few seconds on an in-process
# bus, and quadfuzz sim on an installed scenario.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE "${PREFIX}" "${COPY}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}")
file(COPY "${PREFIX}/" DESTINATION "${COPY}")
file(REMOVE_RECURSE "${PREFIX}")
foreach(f bin/quadfuzz-robot bin/quadfuzz share/quadfuzz/config/approach_learned.fll
          share/quadfuzz/config/robot.toml share/quadfuzz/models/quadfuzz_ers7.urdf)
  if(NOT EXISTS "${COPY}/${f}")
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
# The default FLC and the defaults in code, then the installed robot configuration.
run("${COPY}/bin/quadfuzz-robot" --lcm-url memq:// --seconds 2)
if(NOT out MATCHES "\"ticks\": 2[0-9][0-9]")
  message(FATAL_ERROR "quadfuzz-robot from the prefix did not run its ticks:\n${out}")
endif()
run("${COPY}/bin/quadfuzz-robot" --lcm-url memq:// --seconds 1
    --config "${COPY}/share/quadfuzz/config/robot.toml")
# The installed scenario finds the installed model and FLC beside it.
run("${COPY}/bin/quadfuzz" sim --scenario "${COPY}/share/quadfuzz/config/attacker.toml"
    --seconds 2 --json)
if(NOT out MATCHES "\"fell\": false")
  message(FATAL_ERROR "quadfuzz sim from the prefix:\n${out}")
endif()
message(STATUS "the installed programs ran from a copy of the prefix (${COPY})")
