# The tracking controller (library momentum_controller), the DART-simulated plant
# (momentum_sim) and the controller process (momentum-controller).
find_package(DART 6.12 REQUIRED COMPONENTS utils-urdf CONFIG)

add_library(momentum_controller STATIC src/plan_reference.cpp src/tracking_controller.cpp src/gain_design.cpp
  src/controller_config.cpp
  src/tracking_monitor.cpp src/closed_loop.cpp src/mass_estimator.cpp)
target_include_directories(momentum_controller PUBLIC include)
target_link_libraries(momentum_controller PUBLIC momentum_model momentum_proto)
momentum_target_defaults(momentum_controller)

add_library(momentum_sim STATIC sim/ballbot_skeleton.cpp sim/dart_plant.cpp)
target_include_directories(momentum_sim PUBLIC sim)
target_link_libraries(momentum_sim PUBLIC momentum_controller dart dart-utils-urdf PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_sim)

find_package(spdlog REQUIRED)
add_executable(momentum-controller app/main.cpp app/options.cpp app/run.cpp app/serve.cpp app/design_gains.cpp
  app/bench.cpp app/replan.cpp app/replan_loop.cpp app/replan_planner.cpp)
target_link_libraries(momentum-controller PRIVATE momentum_sim momentum_command_line momentum_planner momentum_client
  momentum_transport spdlog::spdlog)
momentum_target_defaults(momentum-controller)
