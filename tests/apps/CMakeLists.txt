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
# A Shoot FLC sets up the paw kick: with the robot file's paw kick off it is refused, naming it.
add_test(NAME cli.sim_shoot_flc_needs_the_paw_kick
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--scenario;${PROJECT_SOURCE_DIR}/config/attacker_shoot.toml;--seconds;1"
                 -DEXIT=2 "-DSTDERR_HAS=shoot.fll: the scenario's Shoot FLC (task.shoot_flc) sets up the paw kick, which the robot file has off" -P ${cmp})
set_tests_properties(cli.sim_bad_scenario cli.sim_walk_scenario cli.sim_shoot_flc_needs_the_paw_kick
                     PROPERTIES LABELS cli)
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
add_test(NAME cli.sim_replays_an_eval_run
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/config/approach_strongest.toml
                 -DSTARTS=${here}/three_starts.csv -P ${here}/sim_replays_eval.cmake)
add_test(NAME cli.sim_start_beyond_the_file
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--scenario;${PROJECT_SOURCE_DIR}/config/approach.toml;--starts;${here}/three_starts.csv;--start;4"
                 -DEXIT=2 "-DSTDERR_HAS=--start 4: ${here}/three_starts.csv has 3 starts (expected 1 to 3)" -P ${cmp})
set_tests_properties(cli.eval_reports_the_failure_classes
                     cli.eval_same_results_whatever_the_worker_count cli.sim_replays_an_eval_run
                     cli.sim_start_beyond_the_file PROPERTIES LABELS cli)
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
add_test(NAME cli.learn_block_only_its_sets_in_ode
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;learn;all;--scenario;${PROJECT_SOURCE_DIR}/config/block.toml;--env;ode;--out;${CMAKE_CURRENT_BINARY_DIR}/learn_block"
                 -DEXIT=2 "-DSTDERR_HAS=block.toml: task.kind: \"block\": its FLC's sets are learned in ODE only" -P ${cmp})
# The success payoff's margins from the command line: paid for, kept, resumed.
add_test(NAME cli.learn_margins_narrow_the_payoffs_test
         COMMAND ${CMAKE_COMMAND} -DQUADFUZZ=$<TARGET_FILE:quadfuzz> -DSRC=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/learn_margins -P ${here}/learn_margins.cmake)
add_test(NAME cli.learn_margins_need_the_success_payoff
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;learn;params;--scenario;${PROJECT_SOURCE_DIR}/config/approach.toml;--theta-margin-deg;6;--out;${CMAKE_CURRENT_BINARY_DIR}/learn_margins_paper"
                 -DEXIT=2 "-DSTDERR_HAS=--theta-margin-deg: ${PROJECT_SOURCE_DIR}/config/approach.toml: expected [payoff] form = \"success\"" -P ${cmp})
set_tests_properties(cli.learn_resumes_to_the_same_result cli.learn_resume_without_a_run
                     cli.learn_needs_an_approach_scenario cli.learn_block_only_its_sets_in_ode
                     cli.learn_margins_narrow_the_payoffs_test cli.learn_margins_need_the_success_payoff
                     PROPERTIES LABELS cli)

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
# A match: a bad match file is named by line and key; a short 2 v 2 prints the JSON keys.
add_test(NAME cli.match_bad_file
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;match;--scenario;${here}/bad_match.toml"
                 -DEXIT=2 "-DSTDERR_HAS=bad_match.toml:5: red.robots: robot number 2 twice" -P ${cmp})
add_test(NAME cli.match_json
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;match;--scenario;${PROJECT_SOURCE_DIR}/config/match_2v2.toml;--seconds;4;--json"
                 "-DSTDOUT_HAS=\"real_time_factor\"" -P ${cmp})
add_test(NAME cli.match_first_kickoff
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;match;--scenario;${PROJECT_SOURCE_DIR}/config/match_2v2.toml;--seconds;4;--first-kickoff;blue;--json"
                 "-DSTDOUT_HAS=\"first_kickoff\": \"blue\"" -P ${cmp})
add_test(NAME cli.match_first_kickoff_bad
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;match;--scenario;${PROJECT_SOURCE_DIR}/config/match_2v2.toml;--first-kickoff;green"
                 -DEXIT=2 "-DSTDERR_HAS=--first-kickoff: green not in {red,blue}" -P ${cmp})
set_tests_properties(cli.match_bad_file cli.match_json cli.match_first_kickoff
                     cli.match_first_kickoff_bad PROPERTIES LABELS cli)

# Hostile inputs (issue: reliability): each is refused with exit 2 and a message naming the
# option, file or line -- never an abort, a silent default, a dropped row or a wrapped number.
set(hostile "${here}/hostile")
set(sim_cmd "$<TARGET_FILE:quadfuzz>;sim;--seconds;1")
set(hostile_tests "")
function(qf_hostile name expect cmd)  # cmd: the command line, a ;-list; then -DINPUT=...
  add_test(NAME cli.hostile.${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${ARGN} -DEXIT=2 "-DSTDERR_HAS=${expect}" -P ${cmp})
  set_tests_properties(cli.hostile.${name} PROPERTIES LABELS "cli;fault")
endfunction()
qf_hostile(sim_x_nan "--x-mm: expected a finite number, got 'nan'" "${sim_cmd};--x-mm;nan")
qf_hostile(sim_heading_inf "--heading-deg: expected a finite number, got 'inf'" "${sim_cmd};--heading-deg;inf")
qf_hostile(sim_x_huge "--x-mm: expected a number in [-10000, 10000], got 1e300" "${sim_cmd};--x-mm;1e300")
qf_hostile(sim_seconds_nan "--seconds: expected a finite number, got 'nan'" "${sim_cmd};--seconds;nan")
qf_hostile(sim_seconds_beyond_the_file_cap "--seconds: expected a number in [0.001, 3600], got 1e9" "${sim_cmd};--seconds;1e9")
qf_hostile(sim_seed_negative "--seed: expected a whole number in [0, 9223372036854775807], got '-1'" "${sim_cmd};--seed;-1")
qf_hostile(sim_off_pitch "robot: start (5000.0, 0.0) mm is off the pitch" "${sim_cmd};--x-mm;5000")
qf_hostile(sim_ball_on_a_post "ball: start (2720.0, 400.0) mm overlaps a goal post" "${sim_cmd};--ball-x-mm;2720;--ball-y-mm;400")
qf_hostile(scenario_off_pitch "scenario_off_pitch.toml: robot: start (9000.0, 0.0) mm is off the pitch"
           "${sim_cmd};--scenario;${hostile}/scenario_off_pitch.toml")
qf_hostile(scenario_bad_landmarks
           "landmarks_unknown_colour.toml:3: beacon[1].top: expected \"pink\", \"yellow\" or \"skyblue\""
           "${sim_cmd};--scenario;${hostile}/scenario_bad_landmarks.toml")
# The dribble task exists in lockstep only: the distributed mode and the step model refuse it.
qf_hostile(sim_distributed_dribble "dribble.toml: task.kind: \"dribble\" runs in lockstep only"
           "${sim_cmd};--scenario;${PROJECT_SOURCE_DIR}/config/dribble.toml;--lcm-url;memq://")
qf_hostile(robot_dribble "dribble.toml: task.kind: \"dribble\" is not in the distributed mode yet"
           "$<TARGET_FILE:quadfuzz-robot>;--scenario;${PROJECT_SOURCE_DIR}/config/dribble.toml;--lcm-url;memq://;--seconds;1")
qf_hostile(eval_step_dribble "dribble.toml: task kind \"dribble\": --env step has no dribble"
           "$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/dribble.toml;--env;step;--starts;${PROJECT_SOURCE_DIR}/config/starts_100_dribble.csv")
# So does the block task (a shot at the goalie: its step model has no rolling ball).
qf_hostile(sim_distributed_block "block.toml: task.kind: \"block\" runs in lockstep only"
           "${sim_cmd};--scenario;${PROJECT_SOURCE_DIR}/config/block.toml;--lcm-url;memq://")
qf_hostile(robot_intercept "intercept.toml: task.kind: \"intercept\" is not in the distributed mode yet (the distributed simulator does not judge it yet)"
           "$<TARGET_FILE:quadfuzz-robot>;--scenario;${PROJECT_SOURCE_DIR}/config/intercept.toml;--lcm-url;memq://;--seconds;1")
# A distributed match on a bus that cannot be opened: a set-up error (exit 2), named.
qf_hostile(match_bad_lcm_url "quadfuzz match: cannot open LCM at 'bogus://x'"
           "$<TARGET_FILE:quadfuzz>;match;--scenario;${PROJECT_SOURCE_DIR}/config/match_2v2.toml;--lcm-url;bogus://x")
# A robot program for a number its match's team does not have.
qf_hostile(robot_match_no_such_number "match_2v2.toml: red.robots: has no number 3 (--number)"
           "$<TARGET_FILE:quadfuzz-robot>;--match;${PROJECT_SOURCE_DIR}/config/match_2v2.toml;--team;red;--number;3;--lcm-url;memq://;--seconds;1")
qf_hostile(eval_step_block "block.toml: task kind \"block\": --env step has no rolling ball"
           "$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/block.toml;--env;step;--starts;${PROJECT_SOURCE_DIR}/config/starts_100_shots.csv")
# A starts row of 6 numbers: neither a start (5) nor a shot (7).
qf_hostile(eval_start_six_columns "starts_six_columns.csv:3: expected 5 numbers x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm (or 7: then ball_vx_mm_s,ball_vy_mm_s)"
           "$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/block.toml;--starts;${hostile}/starts_six_columns.csv")
# The distributed mode's bus faults in a lockstep run would do nothing: refused by name.
qf_hostile(sim_lockstep_bus_faults "attacker_bus_faults.toml: faults.bus_drop: a fault of the distributed mode's bus"
           "${sim_cmd};--scenario;${PROJECT_SOURCE_DIR}/config/attacker_bus_faults.toml")
set(eval_cmd "$<TARGET_FILE:quadfuzz>;eval;--scenario;${PROJECT_SOURCE_DIR}/config/approach.toml;--env;step;--starts")
qf_hostile(eval_start_off_pitch "starts_off_pitch.csv:3: robot: start (50000.0, 0.0) mm is off the pitch"
           "${eval_cmd};${hostile}/starts_off_pitch.csv")
qf_hostile(eval_start_huge "starts_huge.csv:2: robot: the start pose must be finite and within 1 km"
           "${eval_cmd};${hostile}/starts_huge.csv")
qf_hostile(eval_ball_on_a_post "starts_ball_on_post.csv:2: ball: start (2720.0, 400.0) mm overlaps a goal post"
           "${eval_cmd};${hostile}/starts_ball_on_post.csv")
qf_hostile(flc_check_endless_input "/dev/zero: larger than 1048576 bytes" "$<TARGET_FILE:quadfuzz>;flc;check;--fll;/dev/zero")
qf_hostile(flc_eval_unparseable_first_row "stdin:1: expected 3 comma-separated numbers, got '1e400,16,20'" "$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand}" -DINPUT=${hostile}/flc_eval_unparseable_first_row.csv)
qf_hostile(flc_eval_empty_field_first_row "stdin:1: expected 3 comma-separated numbers, got '0,,0'" "$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand}" -DINPUT=${hostile}/flc_eval_empty_field_first_row.csv)
qf_hostile(flc_check_singletons_merged_in_fixed_point
           "merged_singletons.fll: output command: MF = 0 and LF = 9.9999999999999995e-07 are both 0 in Q16.16"
           "$<TARGET_FILE:quadfuzz>;flc;check;--fll;${hostile}/merged_singletons.fll")
# A UTF-8 byte-order mark is accepted everywhere (toml++ accepts it in TOML).
add_test(NAME cli.hostile.flc_check_bom COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;check;--fll;${hostile}/bom.fll" -P ${cmp})
add_test(NAME cli.hostile.flc_eval_bom_header
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;flc;eval;--fll;${hand}" -DINPUT=${hostile}/flc_eval_bom_header.csv
                 "-DSTDOUT_HAS=0" -P ${cmp})
add_test(NAME cli.hostile.eval_starts_bom_crlf
         COMMAND ${CMAKE_COMMAND} "-DCMD=${eval_cmd};${hostile}/starts_bom_crlf.csv;--json" "-DSTDOUT_HAS=\"starts\": 1" -P ${cmp})
set_tests_properties(cli.hostile.flc_check_bom cli.hostile.flc_eval_bom_header cli.hostile.eval_starts_bom_crlf
                     PROPERTIES LABELS "cli;fault")

# Kill and resume: a learning run SIGKILLed at 20 or more random moments ends with the same
# learned.fll, structure.fll and fitness.csv as one uninterrupted run; a resume with
# run-shaping options is refused by name; a second run into a used folder too.
# 20 kills; under the sanitizers 5 kills of a shorter run (6 generations, 1 sweep of the grid,
# a checkpoint after each of its 27 cells): ASan runs it many times slower; with 10
# generations and 2 sweeps it took 236 s of its 300 s timeout in CI (2026-12-17). The same
# checkpoint and resume paths either way.
if(QF_SANITIZE)
  set(qf_kills 5)
  set(qf_kill_run -- all --starts-per-cell 2 --sweeps 1 --population 8 --generations 6
                  --fitness-starts 4 --validation-starts 8 --seed 3)
else()
  set(qf_kills 20)
  set(qf_kill_run)
endif()
add_test(NAME cli.learn_killed_${qf_kills}_times_resumes_to_the_same_result
         COMMAND "${PROJECT_SOURCE_DIR}/tools/kill-resume" $<TARGET_FILE:quadfuzz> ${CMAKE_CURRENT_BINARY_DIR}/kill_resume --kills ${qf_kills} ${qf_kill_run})
set_tests_properties(cli.learn_killed_${qf_kills}_times_resumes_to_the_same_result PROPERTIES LABELS "cli;fault" TIMEOUT 300)
qf_hostile(learn_workers_in_the_step_model "--workers: only with --env ode"
           "$<TARGET_FILE:quadfuzz>;learn;--workers;2;--out;${CMAKE_CURRENT_BINARY_DIR}/workers_step")
qf_hostile(learn_resume_with_other_settings "--population: not with --resume: the run keeps the settings it started with"
           "$<TARGET_FILE:quadfuzz>;learn;--resume;${CMAKE_CURRENT_BINARY_DIR}/no_such_run;--population;8")

# Soaks, short (label soak; the long ones: bench/attacker-soak, tools/soak-distributed): the
# attacker with kick-offs for 10 simulated minutes in lockstep (about 6 s), and the
# distributed pair for 20 s of wall time.
add_test(NAME soak.attacker_lockstep_10_minutes
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:quadfuzz>;sim;--scenario;${PROJECT_SOURCE_DIR}/config/attacker_soak.toml;--seconds;600;--json"
                 -DMIN_GOALS=2 -P ${here}/soak_check.cmake)
add_test(NAME soak.distributed_pair_20_seconds
         COMMAND "${PROJECT_SOURCE_DIR}/tools/with-multicast-route" "${PROJECT_SOURCE_DIR}/tools/soak-distributed"
                 $<TARGET_FILE_DIR:quadfuzz> --seconds 20 --check)
set_tests_properties(soak.attacker_lockstep_10_minutes soak.distributed_pair_20_seconds
                     PROPERTIES LABELS soak TIMEOUT 120)
# tools/approach-bound on starts whose estimate is known by hand: in the success region (0);
# 2 m behind the ball on its line to the goal, facing it (1550 mm to walk at 61.7 mm a step:
# 25.1); the same facing away (one sweep, 7.8 steps, the turn that brings the ball within the
# head's reach, 2.8, the rest of the half turn, 7.3, and the walk: 43.0). A bad row is named.
add_test(NAME tools.approach_bound_estimates_known_starts
         COMMAND ${CMAKE_COMMAND} "-DCMD=${PROJECT_SOURCE_DIR}/tools/approach-bound;${here}/bound_starts.csv;--per-start"
                 -DEXPECTED=${here}/bound_expected.csv -P ${cmp})
add_test(NAME tools.approach_bound_names_a_bad_row
         COMMAND ${CMAKE_COMMAND} "-DCMD=${PROJECT_SOURCE_DIR}/tools/approach-bound;${here}/bad_starts.csv"
                 -DEXIT=1 "-DSTDERR_HAS=bad_starts.csv:3: expected numbers in x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm" -P ${cmp})
set_tests_properties(tools.approach_bound_estimates_known_starts tools.approach_bound_names_a_bad_row
                     PROPERTIES LABELS cli)
