# The robot model, its rigid-body algorithms, the trajectory optimization and its Ipopt solver.
add_library(momentum_solver
  src/common/text_proto.cpp
  src/model/model.cpp
  src/model/model_loader.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/centroidal.cpp
  src/algorithms/dynamics.cpp
)
target_include_directories(momentum_solver PUBLIC include)
target_link_libraries(momentum_solver PUBLIC momentum_proto Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_solver)
