# The CLI, end to end: golden input -> output tables and bad-input errors.
set(cmp "${CMAKE_CURRENT_SOURCE_DIR}/run_and_compare.cmake")
set(hand "${PROJECT_SOURCE_DIR}/tests/fuzzy/data/hand.fll")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")
foreach(scalar double float fixed)
  add_test(NAME cli.flc_eval.${scalar}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand};--scalar;${scalar}"
                   -DINPUT=${here}/flc_eval_input.csv -DEXPECTED=${here}/flc_eval_expected.txt -P ${cmp})
  add_test(NAME cli.flc_eval_clamp.${scalar}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand};--scalar;${scalar};--clamp"
                   -DINPUT=${here}/flc_eval_input.csv -DEXPECTED=${here}/flc_eval_clamped_expected.txt
                   -P ${cmp})
endforeach()
add_test(NAME cli.flc_eval_bad_row
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand}"
                 -DINPUT=${here}/flc_eval_bad_input.csv -DEXIT=2
                 "-DSTDERR_HAS=stdin:3: expected 3 columns (one per input), got 2" -P ${cmp})
add_test(NAME cli.flc_check_shipped
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;check;--fll;${PROJECT_SOURCE_DIR}/config/approach_ball.fll" -P ${cmp})
add_test(NAME cli.flc_check_malformed
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;check;--fll;${PROJECT_SOURCE_DIR}/tests/fuzzy/data/bad_order.fll"
                 -DEXIT=2 "-DSTDERR_HAS=bad_order.fll:23: input 'size' set 'Middle': b <= c broken" -P ${cmp})
set_tests_properties(cli.flc_eval.double cli.flc_eval.float cli.flc_eval.fixed
  cli.flc_eval_clamp.double cli.flc_eval_clamp.float cli.flc_eval_clamp.fixed
  cli.flc_eval_bad_row cli.flc_check_shipped cli.flc_check_malformed PROPERTIES LABELS cli)

add_test(NAME cli.sim_deterministic_across_processes
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz> -P ${here}/sim_deterministic.cmake)
add_test(NAME cli.sim_bad_command
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;JUMP;--seconds;1" -DEXIT=2
                 "-DSTDERR_HAS=--command 'JUMP': expected one of MF LF RF LT RT BACKWARD STOP" -P ${cmp})
add_test(NAME cli.sim_broken_model
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;MF;--model;${PROJECT_SOURCE_DIR}/config/approach_ball.fll"
                 -DEXIT=2 "-DSTDERR_HAS=approach_ball.fll: not a valid URDF" -P ${cmp})
set_tests_properties(cli.sim_deterministic_across_processes cli.sim_bad_command cli.sim_broken_model
                     PROPERTIES LABELS cli)
add_test(NAME cli.sim_bad_scenario
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;MF;--scenario;${here}/bad_scenario.toml"
                 -DEXIT=2 "-DSTDERR_HAS=bad_scenario.toml:3: camera.ball_dropout: expected a number in [0, 1]" -P ${cmp})
add_test(NAME cli.sim_walk_scenario
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;STOP;--scenario;${PROJECT_SOURCE_DIR}/config/walk.toml;--seconds;1" -P ${cmp})
set_tests_properties(cli.sim_bad_scenario cli.sim_walk_scenario PROPERTIES LABELS cli)
add_test(NAME cli.sim_actuation_delay_shifts_by_one_step
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz> -P ${here}/sim_delay.cmake)
set_tests_properties(cli.sim_actuation_delay_shifts_by_one_step PROPERTIES LABELS cli)
add_test(NAME cli.sim_step_must_divide_the_tick
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;MF;--scenario;${here}/bad_step.toml"
                 -DEXIT=2 "-DSTDERR_HAS=bad_step.toml: physics.step_s = 0.003000 s: expected a divisor of the controller's tick" -P ${cmp})
add_test(NAME cli.eval_bad_starts
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/approach.toml;--starts;${here}/bad_starts.csv"
                 -DEXIT=2 "-DSTDERR_HAS=bad_starts.csv:3: expected 5 numbers x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm" -P ${cmp})
set_tests_properties(cli.sim_step_must_divide_the_tick cli.eval_bad_starts PROPERTIES LABELS cli)
# The improved form's scenario and its learned FLC run, and eval names each run's class.
add_test(NAME cli.eval_reports_the_failure_classes
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/approach_strongest.toml;--starts;${here}/three_starts.csv;--env;step"
                 "-DSTDOUT_HAS=; runs by class: " -P ${cmp})
add_test(NAME cli.eval_same_results_whatever_the_worker_count
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/approach_strongest.toml
                 -DSTARTS=${here}/three_starts.csv -P ${here}/eval_workers.cmake)
set_tests_properties(cli.eval_reports_the_failure_classes
                     cli.eval_same_results_whatever_the_worker_count PROPERTIES LABELS cli)
add_test(NAME cli.identify_writes_a_model
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;identify;--steps;12;--json" -P ${cmp})
add_test(NAME cli.identify_bad_step
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;identify;--scenario;${here}/bad_step.toml"
                 -DEXIT=2 "-DSTDERR_HAS=bad_step.toml: physics.step_s = 0.003000 s: expected a divisor of the controller's tick" -P ${cmp})
set_tests_properties(cli.identify_writes_a_model cli.identify_bad_step PROPERTIES LABELS cli)
add_test(NAME cli.learn_resumes_to_the_same_result
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz>
                 -DPLOT=${PROJECT_SOURCE_DIR}/tools/plot-learning
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/learn_resume -P ${here}/learn_resume.cmake)
add_test(NAME cli.learn_resume_without_a_run
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;learn;--resume;${CMAKE_CURRENT_BINARY_DIR}/no_such_run"
                 -DEXIT=2 "-DSTDERR_HAS=no_such_run/command.json: cannot open for reading" -P ${cmp})
add_test(NAME cli.learn_needs_an_approach_scenario
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;learn;structure;--scenario;${PROJECT_SOURCE_DIR}/config/attacker.toml;--out;${CMAKE_CURRENT_BINARY_DIR}/learn_attack"
                 -DEXIT=2 "-DSTDERR_HAS=attacker.toml: task.kind: expected \"approach\"" -P ${cmp})
set_tests_properties(cli.learn_resumes_to_the_same_result cli.learn_resume_without_a_run
                     cli.learn_needs_an_approach_scenario PROPERTIES LABELS cli)

# The controller's parameters from a file (config/robot.toml).
add_test(NAME cli.robot_config_reaches_the_controller
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/approach_strongest.toml
                 -DSTARTS=${here}/three_starts.csv -DSHIPPED=${PROJECT_SOURCE_DIR}/config/robot.toml
                 -DCHANGED=${here}/slow_head.toml -P ${here}/robot_config.cmake)
add_test(NAME cli.sim_bad_robot_config
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--config;${here}/bad_robot.toml;--seconds;1"
                 -DEXIT=2 "-DSTDERR_HAS=bad_robot.toml:3: attacker.near_m: expected a number in [0, 10] m" -P ${cmp})
add_test(NAME cli.robot_bad_robot_config
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz-robot>;--config;${here}/bad_robot.toml;--lcm-url;memq://;--seconds;1"
                 -DEXIT=2 "-DSTDERR_HAS=quadfuzz-robot: ${here}/bad_robot.toml:3: attacker.near_m: expected" -P ${cmp})
set_tests_properties(cli.robot_config_reaches_the_controller cli.sim_bad_robot_config
                     cli.robot_bad_robot_config PROPERTIES LABELS cli)
# A bad gait file is named by line and key, in every program that walks.
add_test(NAME cli.sim_bad_gait
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;MF;--gait;${here}/bad_gait.toml;--seconds;1"
                 -DEXIT=2 "-DSTDERR_HAS=bad_gait.toml:3: stance.height: unknown key" -P ${cmp})
add_test(NAME cli.robot_bad_gait
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz-robot>;--gait;${here}/bad_gait.toml;--lcm-url;memq://;--seconds;1"
                 -DEXIT=2 "-DSTDERR_HAS=bad_gait.toml:4: stance.step_height_m: expected a number in [0, 0.2] m" -P ${cmp})
add_test(NAME cli.sim_the_learned_gait_runs
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--command;MF;--gait;${PROJECT_SOURCE_DIR}/config/gait_learned.toml;--seconds;2;--json"
                 "-DSTDOUT_HAS=\"fell\": false" -P ${cmp})
set_tests_properties(cli.sim_bad_gait cli.robot_bad_gait cli.sim_the_learned_gait_runs
                     PROPERTIES LABELS cli)
