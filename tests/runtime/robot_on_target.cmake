# cmake -P: quadfuzz-robot, built for a target, runs under the emulator on LCM (memq://, in
# one process) for SECONDS: it must tick at its rate for the whole time, decide, look for
# the ball (it sees none), publish, and exit 0 with its JSON summary.
#   -DRUN=<emulator;args;binary> -DFLC=<fll> -DSECONDS=<s>
execute_process(COMMAND ${RUN} --lcm-url memq:// --flc ${FLC} --seconds ${SECONDS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
string(JSON ticks GET "${out}" ticks)
string(JSON decisions GET "${out}" decisions)
string(JSON state GET "${out}" state)
string(JSON published GET "${out}" published)
string(JSON bad GET "${out}" bad_messages)
math(EXPR want_ticks "${SECONDS} * 125")
if(NOT ticks EQUAL want_ticks OR decisions LESS 1 OR NOT state STREQUAL "LookForBall"
   OR published LESS ticks OR NOT bad EQUAL 0)
  message(FATAL_ERROR "unexpected summary (want ${want_ticks} ticks, >= 1 decision, "
                      "LookForBall, >= one message per tick, no bad messages):\n${out}")
endif()
message(STATUS "quadfuzz-robot on the target: ${ticks} ticks, ${decisions} decisions, ${published} published")
