# Two libraries, one above the other:
# - momentum_model: the robot model (model/, loaded from URDF and its config), spatial algebra
#   (spatial/) and the rigid-body algorithms (algorithms/). What the 500 Hz controller links.
# - momentum_planner: the trajectory optimization (nlp/), its Ipopt adapter and the Planner
#   (planner/), on top of the model.
add_library(momentum_model
  src/common/text_proto.cpp src/common/install_paths.cpp
  src/model/model.cpp
  src/model/model_loader.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/centroidal.cpp
  src/algorithms/dynamics.cpp
  src/algorithms/collision.cpp
)
target_include_directories(momentum_model PUBLIC include)
target_link_libraries(momentum_model PUBLIC momentum_proto Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_model)
# The checkout's config directory, the last place a binary looks (install_paths.hpp).
set_source_files_properties(src/common/install_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS MOMENTUM_CONFIG_DIR="${MOMENTUM_CONFIG_DIR}")

# Each cost and constraint term is a file of its own in nlp/costs/ and nlp/constraints/ (and one
# line in its registry): the folders are globbed, so a new term needs no line here.
file(GLOB MOMENTUM_TERM_SOURCES CONFIGURE_DEPENDS src/nlp/costs/*.cpp src/nlp/constraints/*.cpp)
add_library(momentum_planner ${MOMENTUM_TERM_SOURCES}
  src/nlp/knot_evaluator.cpp
  src/nlp/scaling.cpp
  src/nlp/cost_term.cpp
  src/nlp/cost_terms.cpp
  src/nlp/cost_sum.cpp
  src/nlp/constraint_term.cpp
  src/nlp/constraint_set.cpp
  src/nlp/lagrangian_hessian.cpp
  src/nlp/trajectory_problem.cpp
  src/nlp/ipopt_adapter.cpp
  src/planner/task_validation.cpp
  src/planner/plan_report.cpp
  src/planner/planner.cpp
)
target_link_libraries(momentum_planner PUBLIC momentum_model PkgConfig::IPOPT Threads::Threads)
momentum_target_defaults(momentum_planner)

# The three binaries' command line (CLI11): help, version, validators, exit codes.
add_library(momentum_command_line STATIC src/common/command_line.cpp)
target_include_directories(momentum_command_line PUBLIC include PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(momentum_command_line PUBLIC CLI11::CLI11)
add_dependencies(momentum_command_line momentum_version_header)
momentum_target_defaults(momentum_command_line)
