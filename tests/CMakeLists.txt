find_package(GTest REQUIRED)
find_package(DART 6.12 REQUIRED COMPONENTS utils-urdf CONFIG)
include(GoogleTest)

add_library(momentum_test_support INTERFACE)
target_include_directories(momentum_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(momentum_test_support INTERFACE momentum_planner GTest::gtest_main)

function(momentum_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE momentum_test_support)
  momentum_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

momentum_test(model_loader_test solver/model_loader_test.cpp)
momentum_test(derivatives_test solver/derivatives_test.cpp)
momentum_test(invariants_test solver/invariants_test.cpp)
momentum_test(actuation_test solver/actuation_test.cpp)
momentum_test(argument_check_test solver/argument_check_test.cpp)
momentum_test(collision_test solver/collision_test.cpp)
momentum_test(dart_crosscheck_test solver/dart_crosscheck_test.cpp)
target_link_libraries(dart_crosscheck_test PRIVATE momentum_sim)

if(NOT MOMENTUM_SANITIZE)
  momentum_test(no_allocation_test solver/no_allocation_test.cpp)
  target_link_libraries(no_allocation_test PRIVATE momentum_controller)
endif()
momentum_test(kkt_solver_test linear_solver/kkt_solver_test.cpp)
# Our KKT solver's internals (solver/src/linear_solver/) against LAPACK.
momentum_test(bunch_kaufman_test linear_solver/bunch_kaufman_test.cpp)
target_include_directories(bunch_kaufman_test PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
momentum_test(task_validation_test planner/task_validation_test.cpp)
momentum_test(plan_warnings_test planner/plan_warnings_test.cpp)
momentum_test(nlp_derivatives_test planner/nlp_derivatives_test.cpp)
momentum_test(nlp_terms_test planner/nlp_terms_test.cpp)
momentum_test(nlp_scaling_test planner/nlp_scaling_test.cpp)
momentum_test(solution_shift_test planner/solution_shift_test.cpp)
add_executable(experiments_test planner/experiments_test.cpp)
target_link_libraries(experiments_test PRIVATE momentum_test_support)
momentum_target_defaults(experiments_test)
gtest_discover_tests(experiments_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 600)
add_executable(discretization_convergence_test planner/discretization_convergence_test.cpp)
target_link_libraries(discretization_convergence_test PRIVATE momentum_test_support)
momentum_target_defaults(discretization_convergence_test)
gtest_discover_tests(discretization_convergence_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 900)

find_program(CHECK_URDF check_urdf REQUIRED)
add_test(NAME urdf.check_urdf COMMAND ${CHECK_URDF} ${MOMENTUM_CONFIG_DIR}/ballbot/ballbot.urdf)
set_tests_properties(urdf.check_urdf PROPERTIES PASS_REGULAR_EXPRESSION "Successfully Parsed XML")

add_subdirectory(cli)
add_subdirectory(interop)
add_subdirectory(ros2)

if(MOMENTUM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(model_bench bench/model_bench.cpp)
  target_include_directories(model_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(model_bench PRIVATE momentum_planner benchmark::benchmark)
  momentum_target_defaults(model_bench)
  # How the balance residual on the tracked reference converges as dt halves (issue 13).
  add_executable(reference_convergence bench/reference_convergence.cpp)
  target_link_libraries(reference_convergence PRIVATE momentum_planner)
  momentum_target_defaults(reference_convergence)
  # Our KKT solver against MUMPS on the experiments' own KKT matrices.
  find_library(DMUMPS_SEQ dmumps_seq REQUIRED)
  add_executable(kkt_solver_bench bench/kkt_solver_bench.cpp)
  target_include_directories(kkt_solver_bench PRIVATE /usr/include/mumps_seq)
  target_link_libraries(kkt_solver_bench PRIVATE momentum_planner ${DMUMPS_SEQ})
  momentum_target_defaults(kkt_solver_bench)
endif()

# momentumd and the client over DDS, as separate processes; dds_probe is a raw DDS participant.
add_executable(dds_probe dds/dds_probe.cpp dds/probe_ros_nodes.cpp)
target_link_libraries(dds_probe PRIVATE momentum_transport)
momentum_target_defaults(dds_probe)
momentum_test(profile_test dds/profile_test.cpp)
momentum_test(convert_test dds/convert_test.cpp)
target_link_libraries(convert_test PRIVATE momentum_transport)
momentum_test(ros_trajectories_test dds/ros_trajectories_test.cpp)
target_link_libraries(ros_trajectories_test PRIVATE momentum_transport urdfdom::urdfdom_model)
momentum_test(ros_markers_test dds/ros_markers_test.cpp)
target_link_libraries(ros_markers_test PRIVATE momentum_transport)
momentum_test(ros_tf_test dds/ros_tf_test.cpp)
target_link_libraries(ros_tf_test PRIVATE momentum_transport urdfdom::urdfdom_model)
momentum_test(ros_graph_test dds/ros_graph_test.cpp)
target_link_libraries(ros_graph_test PRIVATE momentum_transport)
target_link_libraries(profile_test PRIVATE momentum_transport)
momentum_test(listener_dispatch_test dds/listener_dispatch_test.cpp)
target_link_libraries(listener_dispatch_test PRIVATE momentum_client)
add_test(NAME dds.daemon_end_to_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/daemon_end_to_end.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 71 $<TARGET_FILE:dds_probe>)
set_tests_properties(dds.daemon_end_to_end PROPERTIES TIMEOUT 900 LABELS dds)

# The controller and its simulated plant.
momentum_test(controller_plant_test controller/plant_test.cpp)
target_link_libraries(controller_plant_test PRIVATE momentum_sim)
momentum_test(controller_reference_test controller/plan_reference_test.cpp)
target_link_libraries(controller_reference_test PRIVATE momentum_controller)
momentum_test(reference_consistency_test planner/reference_consistency_test.cpp)
target_link_libraries(reference_consistency_test PRIVATE momentum_sim)
momentum_test(controller_balance_test controller/balance_test.cpp)
target_link_libraries(controller_balance_test PRIVATE momentum_sim)
momentum_test(controller_mass_estimator_test controller/mass_estimator_test.cpp)
target_link_libraries(controller_mass_estimator_test PRIVATE momentum_sim)
add_executable(closed_loop_test controller/closed_loop_test.cpp)
target_link_libraries(closed_loop_test PRIVATE momentum_test_support momentum_sim)
momentum_target_defaults(closed_loop_test)
gtest_discover_tests(closed_loop_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 600)
add_test(NAME dds.controller_end_to_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/controller/controller_end_to_end.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:momentum-controller> $<TARGET_FILE:dds_probe>
  ${MOMENTUM_CONFIG_DIR} 74)
set_tests_properties(dds.controller_end_to_end PROPERTIES TIMEOUT 900 LABELS dds)
# Re-planning from the measured state on the simulated robot, in lock-step with the planner.
add_test(NAME controller.replan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/controller/replan_test.sh
  $<TARGET_FILE:momentum-controller> ${MOMENTUM_CONFIG_DIR})
set_tests_properties(controller.replan PROPERTIES TIMEOUT 900)
# The same loop through the real processes: momentumd solves, momentum-controller executes.
add_test(NAME dds.replan_daemon COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/controller/replan_daemon.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum-controller> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 87)
set_tests_properties(dds.replan_daemon PROPERTIES TIMEOUT 900 LABELS dds)

# The plan report in headless Chromium.
find_program(CHROMIUM chromium)
find_program(NODE node)
if(CHROMIUM AND NODE)
  add_test(NAME report.browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/report_test.sh $<TARGET_FILE:momentum>
    $<TARGET_FILE:momentum-controller> ${MOMENTUM_CONFIG_DIR} ${PROJECT_SOURCE_DIR}/report
    ${CMAKE_BINARY_DIR}/test-artifacts/report)
  set_tests_properties(report.browser PROPERTIES TIMEOUT 300)
else()
  message(STATUS "chromium or node not found: the report's browser test is skipped")
endif()

find_program(FASTDDS_TOOL fastdds)
if(FASTDDS_TOOL)
  add_test(NAME dds.discovery_server COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/discovery_server.sh
    $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 75 11875)
  set_tests_properties(dds.discovery_server PROPERTIES TIMEOUT 600 LABELS dds)
endif()
add_test(NAME security.dds COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security/secure_daemon.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:dds_probe> ${MOMENTUM_CONFIG_DIR} 80
  ${PROJECT_SOURCE_DIR}/deploy/security/identities.sh)
set_tests_properties(security.dds PROPERTIES TIMEOUT 600 LABELS dds)
# SIGINT / SIGTERM to `momentum submit` cancels its job on the daemon.
add_test(NAME dds.client_interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/client_interrupt.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 82)
set_tests_properties(dds.client_interrupt PROPERTIES TIMEOUT 900 LABELS dds)
# Only the requester cancels its job: a participant cancelling every job on the progress topic.
add_test(NAME dds.foreign_cancel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/foreign_cancel.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:dds_probe> ${MOMENTUM_CONFIG_DIR} 84)
set_tests_properties(dds.foreign_cancel PROPERTIES TIMEOUT 900 LABELS dds)
# Plan results only in their requester's partition: passive readers get none.
add_test(NAME dds.results_private COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/results_private.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:dds_probe> ${MOMENTUM_CONFIG_DIR} 92)
set_tests_properties(dds.results_private PROPERTIES TIMEOUT 900 LABELS dds)
# kill -9 of a client: the daemon cancels its jobs within its liveliness lease (1 s).
add_test(NAME dds.client_vanished COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/client_vanished.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 85)
set_tests_properties(dds.client_vanished PROPERTIES TIMEOUT 900 LABELS dds)
# Daemons sharing a domain: duplicate ids, untargeted requests, another model, fake heartbeats.
add_test(NAME dds.shared_daemons COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/shared_daemons.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:dds_probe> ${MOMENTUM_CONFIG_DIR} 88)
set_tests_properties(dds.shared_daemons PROPERTIES TIMEOUT 900 LABELS dds)
# Memory comes back after a 1,000-interval job (Release only: the sanitizers' allocators keep what
# is freed).
if(NOT MOMENTUM_SANITIZE)
  add_test(NAME dds.memory_return COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/memory_return.sh
    $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 86)
  set_tests_properties(dds.memory_return PROPERTIES TIMEOUT 600 LABELS dds)
endif()
add_test(NAME dds.load_small COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/load_small.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> ${MOMENTUM_CONFIG_DIR} 76)
set_tests_properties(dds.load_small PROPERTIES TIMEOUT 900 LABELS dds)

# The daemon's job logic (admission, dedup, cache, cancel, shutdown), in-process.
momentum_test(job_board_test server/job_board_test.cpp)
target_link_libraries(job_board_test PRIVATE momentum_daemon)
momentum_test(request_checks_test server/request_checks_test.cpp)
target_link_libraries(request_checks_test PRIVATE momentum_daemon)

# cmake --install, the prefix moved: the binaries find their data beside themselves.
add_test(NAME install.relocated COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/relocated_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install.relocated PROPERTIES TIMEOUT 900)
