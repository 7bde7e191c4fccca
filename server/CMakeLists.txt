# momentumd: the planning daemon.
find_package(spdlog REQUIRED)
add_library(momentum_daemon STATIC src/daemon.cpp src/plan_action.cpp src/service_reply_writer.cpp
  src/client_result_writers.cpp)
target_include_directories(momentum_daemon PUBLIC src)
target_link_libraries(momentum_daemon PUBLIC momentum_planner momentum_transport spdlog::spdlog)
momentum_target_defaults(momentum_daemon)

add_executable(momentumd src/main.cpp)
target_link_libraries(momentumd PRIVATE momentum_daemon momentum_command_line)
momentum_target_defaults(momentumd)
