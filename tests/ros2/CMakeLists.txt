# A third-party ROS 2 node: npm installs @foxglove/ros2 from the lock file at build time.
find_program(NPM npm REQUIRED)
find_program(NODE node REQUIRED)
add_custom_command(OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.package-lock.json
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "npm ci (the ROS 2 node of the tests)")
add_custom_target(ros2_test_node ALL DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.package-lock.json)

add_test(NAME ros2.foxglove_node COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_node.sh
  $<TARGET_FILE:momentumd> $<TARGET_FILE:momentum> $<TARGET_FILE:momentum-controller> ${MOMENTUM_CONFIG_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR} 68)
set_tests_properties(ros2.foxglove_node PROPERTIES TIMEOUT 900 LABELS dds)

add_test(NAME ros2.plan_interfaces COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_interfaces.sh
  $<TARGET_FILE:momentumd> ${MOMENTUM_CONFIG_DIR} ${CMAKE_CURRENT_SOURCE_DIR} 69)
set_tests_properties(ros2.plan_interfaces PROPERTIES TIMEOUT 900 LABELS dds)
