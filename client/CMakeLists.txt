# The client library (momentum_client) and the command-line tool `momentum`.
add_library(momentum_client STATIC src/client.cpp src/tracking_listener.cpp src/loop_steering.cpp)
target_include_directories(momentum_client PUBLIC include)
target_link_libraries(momentum_client PUBLIC momentum_transport momentum_proto)
momentum_target_defaults(momentum_client)

add_executable(momentum cli/main.cpp cli/model_inspect.cpp cli/plan.cpp cli/plan_summary.cpp cli/solve_progress_line.cpp
  cli/demo.cpp cli/bench.cpp cli/submit.cpp cli/load.cpp cli/bench_daemon.cpp cli/report.cpp cli/report_mcap.cpp cli/report_scene.cpp
  cli/loop.cpp cli/mpc.cpp)
target_link_libraries(momentum PRIVATE momentum_planner momentum_client momentum_command_line urdfdom::urdfdom_model)
# The build tree's report viewer and template, where an uninstalled binary finds them.
set_source_files_properties(cli/report.cpp PROPERTIES COMPILE_DEFINITIONS
  "MOMENTUM_REPORT_VIEWER=\"${viewer}\";MOMENTUM_REPORT_DIR=\"${PROJECT_SOURCE_DIR}/report\"")
add_dependencies(momentum report_viewer)
momentum_target_defaults(momentum)
