# libFuzzer targets (clang, -DMOMENTUM_FUZZ=ON): request validation and task-file parsing.
# Run: deploy/fuzz.sh (bounded time, corpus in tests/fuzz/corpus/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOMENTUM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(task_file_fuzzer task_file_fuzzer.cpp)
target_link_libraries(task_file_fuzzer PRIVATE momentum_planner)
target_link_options(task_file_fuzzer PRIVATE -fsanitize=fuzzer)
momentum_target_defaults(task_file_fuzzer)

add_executable(plan_request_fuzzer plan_request_fuzzer.cpp)
target_link_libraries(plan_request_fuzzer PRIVATE momentum_planner momentum_transport)
target_link_options(plan_request_fuzzer PRIVATE -fsanitize=fuzzer)
momentum_target_defaults(plan_request_fuzzer)

add_executable(write_fuzz_seeds write_seeds.cpp)
target_link_libraries(write_fuzz_seeds PRIVATE momentum_planner momentum_transport)
momentum_target_defaults(write_fuzz_seeds)
