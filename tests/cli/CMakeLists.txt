# The CLI as users run it: its output, and one-line errors with a non-zero exit for bad input.
set(cli $<TARGET_FILE:momentum>)
add_test(NAME cli.inspect_json COMMAND ${cli} model inspect --json)
set_tests_properties(cli.inspect_json PROPERTIES PASS_REGULAR_EXPRESSION "\"total_mass\": 102.654")
add_test(NAME cli.inspect_state COMMAND ${cli} model inspect --json
  --q 0.5 0 0 0 0  0 0 0 0 0 0 0  0 0 0 0 0 0 0 --qd 1 0 0 0 0  0 0 0 0 0 0 0  0 0 0 0 0 0 0)
set_tests_properties(cli.inspect_state PROPERTIES PASS_REGULAR_EXPRESSION "\"x\": 102.654")
add_test(NAME cli.inspect_wrong_count COMMAND ${cli} model inspect --q 1 2 3)
set_tests_properties(cli.inspect_wrong_count PROPERTIES WILL_FAIL ON)
add_test(NAME cli.inspect_wrong_count_message COMMAND ${cli} model inspect --q 1 2 3)
set_tests_properties(cli.inspect_wrong_count_message PROPERTIES PASS_REGULAR_EXPRESSION "--q needs 19 numbers, got 3")
add_test(NAME cli.inspect_nan COMMAND ${cli} model inspect --q nan 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0)
set_tests_properties(cli.inspect_nan PROPERTIES PASS_REGULAR_EXPRESSION "not finite")
add_test(NAME cli.inspect_unknown_file COMMAND ${cli} model inspect --model /nonexistent.pbtxt)
set_tests_properties(cli.inspect_unknown_file PROPERTIES PASS_REGULAR_EXPRESSION "cannot open '/nonexistent.pbtxt'")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/broken/model.pbtxt "urdf: \"broken.urdf\"\nbody_link: \"b\"\nball_link: \"w\"\nball_radius: 0.1\nend_effectors { name: \"e\" frame: \"t\" }\nbase_limits { ball_velocity: 1 ball_acceleration: 1 lean_angle: 1 lean_rate: 1 lean_acceleration: 1 yaw_rate: 1 yaw_acceleration: 1 ball_drive_force: 1 yaw_torque: 1 }\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/broken/broken.urdf "<robot name='x'><link name='b'>\n")
add_test(NAME cli.inspect_malformed_urdf COMMAND ${cli} model inspect --model ${CMAKE_CURRENT_BINARY_DIR}/broken/model.pbtxt)
set_tests_properties(cli.inspect_malformed_urdf PROPERTIES PASS_REGULAR_EXPRESSION "malformed URDF")

# `momentum plan`: bad task files get a one-line error naming the problem and a non-zero exit.
add_test(NAME cli.plan_missing_file COMMAND ${cli} plan /nonexistent/task.pbtxt)
set_tests_properties(cli.plan_missing_file PROPERTIES PASS_REGULAR_EXPRESSION "cannot open '/nonexistent/task.pbtxt'")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_syntax.pbtxt "name: \"x\"\nknots: forty\n")
add_test(NAME cli.plan_malformed_task COMMAND ${cli} plan ${CMAKE_CURRENT_BINARY_DIR}/bad_syntax.pbtxt)
set_tests_properties(cli.plan_malformed_task PROPERTIES PASS_REGULAR_EXPRESSION "bad_syntax.pbtxt:2:")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_horizon.pbtxt "name: \"x\"\nknots: 1\ndt: 0.1\n")
add_test(NAME cli.plan_invalid_horizon COMMAND ${cli} plan ${CMAKE_CURRENT_BINARY_DIR}/bad_horizon.pbtxt)
set_tests_properties(cli.plan_invalid_horizon PROPERTIES PASS_REGULAR_EXPRESSION "INVALID_REQUEST \\(intervals must be in \\[2, 1000\\], got 1\\)")
add_test(NAME cli.plan_invalid_exit COMMAND ${cli} plan ${CMAKE_CURRENT_BINARY_DIR}/bad_horizon.pbtxt)
set_tests_properties(cli.plan_invalid_exit PROPERTIES WILL_FAIL ON)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_goal.json "{\"name\": \"x\", \"knots\": 40, \"dt\": 0.1, \"end_effectors\": [{\"name\": \"tail\"}]}")
add_test(NAME cli.plan_unknown_end_effector COMMAND ${cli} plan ${CMAKE_CURRENT_BINARY_DIR}/bad_goal.json)
set_tests_properties(cli.plan_unknown_end_effector PROPERTIES PASS_REGULAR_EXPRESSION "unknown end effector 'tail'")

# momentumd refuses a bad config with a message naming the field, and exits non-zero.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_daemon.pbtxt "model: \"x\"\nworker_count: 3\n")
add_test(NAME daemon.config_unknown_field COMMAND $<TARGET_FILE:momentumd> --config ${CMAKE_CURRENT_BINARY_DIR}/bad_daemon.pbtxt)
set_tests_properties(daemon.config_unknown_field PROPERTIES PASS_REGULAR_EXPRESSION "bad_daemon.pbtxt:2:.*worker_count")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_queue.pbtxt "model: \"${MOMENTUM_CONFIG_DIR}/ballbot/model.pbtxt\"\nqueue_limit: 0\n")
add_test(NAME daemon.config_bad_queue COMMAND $<TARGET_FILE:momentumd> --config ${CMAKE_CURRENT_BINARY_DIR}/bad_queue.pbtxt)
set_tests_properties(daemon.config_bad_queue PROPERTIES PASS_REGULAR_EXPRESSION "queue_limit must be >= 1")
add_test(NAME daemon.config_bad_exit COMMAND $<TARGET_FILE:momentumd> --config ${CMAKE_CURRENT_BINARY_DIR}/bad_queue.pbtxt)
set_tests_properties(daemon.config_bad_exit PROPERTIES WILL_FAIL ON)

# The three binaries share one argument parser: a bad number names its flag, exit code 2.
add_test(NAME daemon.bad_domain_named COMMAND $<TARGET_FILE:momentumd> --domain abc)
set_tests_properties(daemon.bad_domain_named PROPERTIES PASS_REGULAR_EXPRESSION "momentumd: --domain: 'abc' is not a number")
add_test(NAME controller.bad_runs_named COMMAND $<TARGET_FILE:momentum-controller> bench --runs 1.5)
set_tests_properties(controller.bad_runs_named PROPERTIES PASS_REGULAR_EXPRESSION "--runs: '1.5' is not a whole number")
add_test(NAME cli.version COMMAND $<TARGET_FILE:momentum> --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^momentum [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli.command_help COMMAND $<TARGET_FILE:momentum> plan --help)
set_tests_properties(cli.command_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: momentum plan \\[OPTIONS\\] TASK_FILE")

# Every command's --help, --version, errors naming option and value, exit codes, --json, the
# progress line on a terminal only (and `momentum plan` of base_goal to OK, exit 0).
add_test(NAME cli.command_line COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/command_line_test.sh $<TARGET_FILE:momentum>
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum-controller> ${MOMENTUM_CONFIG_DIR})
