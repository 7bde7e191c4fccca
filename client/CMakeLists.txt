# The command-line tool `momentum`.
add_executable(momentum cli/main.cpp cli/model_inspect.cpp cli/plan.cpp cli/plan_summary.cpp
  cli/demo.cpp cli/bench.cpp)
target_link_libraries(momentum PRIVATE momentum_solver)
momentum_target_defaults(momentum)
