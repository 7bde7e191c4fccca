# Protobuf schemas of the config, task and plan files.
set(MOMENTUM_PROTOS
  momentum/model_config.proto
  momentum/model_inspection.proto
  momentum/geometry.proto
  momentum/task.proto
  momentum/plan.proto
  momentum/daemon_config.proto
  momentum/controller_config.proto
  momentum/tracking_log.proto
)
add_library(momentum_proto STATIC ${MOMENTUM_PROTOS})
protobuf_generate(TARGET momentum_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(momentum_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(momentum_proto PUBLIC protobuf::libprotobuf)
set_target_properties(momentum_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
