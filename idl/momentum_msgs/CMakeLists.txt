# momentum_msgs as a ROS 2 interface package, for colcon: `colcon build --packages-select
# momentum_msgs` in a ROS 2 workspace generates every language's types (rosidl_default_generators).
# Momentum's own build does not use this file: idl/CMakeLists.txt translates the same files
# with Debian's rosidl into the DDS IDL that fastddsgen compiles.
cmake_minimum_required(VERSION 3.8)
project(momentum_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(action_msgs REQUIRED)
file(GLOB messages RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS msg/*.msg)
file(GLOB services RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS srv/*.srv)
file(GLOB actions RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS action/*.action)
rosidl_generate_interfaces(${PROJECT_NAME} ${messages} ${services} ${actions} DEPENDENCIES action_msgs)
ament_export_dependencies(rosidl_default_runtime)
ament_package()
