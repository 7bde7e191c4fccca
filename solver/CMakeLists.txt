# Two libraries, one above the other:
# - momentum_model: the robot model (model/, loaded from URDF and its config), spatial algebra
#   (spatial/) and the rigid-body algorithms (algorithms/). What the 500 Hz controller links.
# - momentum_planner: the trajectory optimization (nlp/), its Ipopt adapter and the Planner
#   (planner/), on top of the model.
add_library(momentum_model
  src/common/text_proto.cpp
  src/model/model.cpp
  src/model/model_loader.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/centroidal.cpp
  src/algorithms/dynamics.cpp
)
target_include_directories(momentum_model PUBLIC include)
target_link_libraries(momentum_model PUBLIC momentum_proto Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_model)

add_library(momentum_planner
  src/nlp/knot_evaluator.cpp
  src/nlp/scaling.cpp
  src/nlp/cost_term.cpp
  src/nlp/cost_terms.cpp
  src/nlp/cost_sum.cpp
  src/nlp/costs/end_effector_position.cpp
  src/nlp/costs/end_effector_orientation.cpp
  src/nlp/costs/base_position.cpp
  src/nlp/costs/momentum_rate.cpp
  src/nlp/costs/com_over_contact.cpp
  src/nlp/costs/joint_acceleration.cpp
  src/nlp/constraint_term.cpp
  src/nlp/constraint_set.cpp
  src/nlp/constraints/com_dynamics.cpp
  src/nlp/constraints/centroidal_dynamics.cpp
  src/nlp/constraints/linear_momentum.cpp
  src/nlp/constraints/angular_momentum.cpp
  src/nlp/constraints/com_position.cpp
  src/nlp/constraints/friction_cone.cpp
  src/nlp/constraints/backward_euler.cpp
  src/nlp/constraints/com_trapezoid.cpp
  src/nlp/lagrangian_hessian.cpp
  src/nlp/trajectory_problem.cpp
  src/nlp/ipopt_adapter.cpp
  src/planner/task_validation.cpp
  src/planner/plan_report.cpp
  src/planner/planner.cpp
)
target_link_libraries(momentum_planner PUBLIC momentum_model PkgConfig::IPOPT Threads::Threads)
momentum_target_defaults(momentum_planner)
