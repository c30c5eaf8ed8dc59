# cmake -P: the success payoff's margins from the command line (quadfuzz learn
# --dist-margin-mm, --theta-margin-deg). They change what the learner is paid (fitness.csv
# differs from a run without them), are kept in the run's command.json, and a run stopped and
# resumed with them ends as one uninterrupted run with them.
set(args params --scenario ${SRC}/config/approach_strongest.toml
         --flc ${SRC}/config/approach_strongest_learned.fll
         --step-model ${SRC}/config/step_model_order2.toml --population 4 --generations 3
         --fitness-starts 8 --validation-starts 4 --seed 3 --lcm-url none --no-progress)
set(margins --dist-margin-mm 50 --theta-margin-deg 6)
file(REMOVE_RECURSE ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/learn_helpers.cmake)
learn(${args} --out ${WORK}/plain)
learn(${args} ${margins} --out ${WORK}/whole)
learn(${args} ${margins} --out ${WORK}/cut --stop-after 1)
learn(--resume ${WORK}/cut)
file(READ ${WORK}/whole/command.json command)
if(NOT command MATCHES "\"theta_margin_deg\": 6.0" OR NOT command MATCHES "\"dist_margin_mm\": 50.0")
  message(FATAL_ERROR "the margins are not in the run's command.json:\n${command}")
endif()
foreach(run plain whole cut)
  fitness_rows(${WORK}/${run}/fitness.csv csv_${run})
endforeach()
if(csv_plain STREQUAL csv_whole)
  message(FATAL_ERROR "the margins did not change the payoff:\n${csv_whole}")
endif()
file(READ ${WORK}/whole/learned.fll a)
file(READ ${WORK}/cut/learned.fll b)
if(NOT csv_whole STREQUAL csv_cut OR NOT a STREQUAL b)
  message(FATAL_ERROR "the resumed run with margins ended elsewhere:\n${csv_whole}\n---\n${csv_cut}")
endif()
