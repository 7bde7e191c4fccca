find_package(GTest REQUIRED)
find_package(DART 6.12 REQUIRED COMPONENTS utils-urdf CONFIG)
include(GoogleTest)

add_library(momentum_test_support INTERFACE)
target_include_directories(momentum_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(momentum_test_support INTERFACE momentum_solver GTest::gtest_main)

function(momentum_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE momentum_test_support)
  momentum_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

momentum_test(model_loader_test solver/model_loader_test.cpp)
momentum_test(derivatives_test solver/derivatives_test.cpp)
momentum_test(invariants_test solver/invariants_test.cpp)
momentum_test(dart_crosscheck_test solver/dart_crosscheck_test.cpp)
target_link_libraries(dart_crosscheck_test PRIVATE dart dart-utils-urdf urdfdom::urdfdom_model)

find_program(CHECK_URDF check_urdf REQUIRED)
add_test(NAME urdf.check_urdf COMMAND ${CHECK_URDF} ${MOMENTUM_CONFIG_DIR}/ballbot/ballbot.urdf)
set_tests_properties(urdf.check_urdf PROPERTIES PASS_REGULAR_EXPRESSION "Successfully Parsed XML")

add_subdirectory(cli)

if(MOMENTUM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(model_bench bench/model_bench.cpp)
  target_include_directories(model_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(model_bench PRIVATE momentum_solver benchmark::benchmark)
  momentum_target_defaults(model_bench)
endif()
