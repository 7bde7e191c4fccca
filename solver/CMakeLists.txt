# The robot model, its rigid-body algorithms, the trajectory optimization and its Ipopt solver.
add_library(momentum_solver
  src/common/text_proto.cpp
  src/model/model.cpp
  src/model/model_loader.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/centroidal.cpp
  src/algorithms/dynamics.cpp
  src/nlp/knot_evaluator.cpp
  src/nlp/costs.cpp
  src/nlp/constraints.cpp
  src/nlp/scaling.cpp
  src/nlp/trajectory_nlp.cpp
  src/planner/task_validation.cpp
  src/planner/plan_report.cpp
  src/planner/planner.cpp
)
target_include_directories(momentum_solver PUBLIC include)
target_link_libraries(momentum_solver PUBLIC momentum_proto Eigen3::Eigen PkgConfig::IPOPT Threads::Threads
  PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_solver)
