# Two libraries, one above the other:
# - momentum_model: the robot model (model/, loaded from URDF and its config), spatial algebra
#   (spatial/) and the rigid-body algorithms (algorithms/). What the 500 Hz controller links.
# - momentum_planner: the trajectory optimization (nlp/), its Ipopt adapter and the Planner
#   (planner/), on top of the model.
add_library(momentum_model
  src/common/text_proto.cpp src/common/install_paths.cpp src/common/cpu_time.cpp src/common/memory_policy.cpp
  src/model/model.cpp
  src/model/model_loader.cpp
  src/model/mass_properties.cpp
  src/model/mass_change.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/centroidal.cpp
  src/algorithms/dynamics.cpp
  src/algorithms/weighted_inverse_dynamics.cpp
  src/algorithms/collision.cpp
)
target_include_directories(momentum_model PUBLIC include)
target_link_libraries(momentum_model PUBLIC momentum_proto Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
momentum_target_defaults(momentum_model)
# The checkout's config directory, the last place a binary looks (install_paths.hpp).
set_source_files_properties(src/common/install_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS MOMENTUM_CONFIG_DIR="${MOMENTUM_CONFIG_DIR}")

# Our KKT solver (linear_solver/): a supernodal LDLᵀ behind HSL MA27's interface, built as
# libhsl.so, the library Debian's Ipopt loads when linear_solver is "ma27". Shared, so that Ipopt's
# dlopen finds this one (already loaded, by soname) and not some other.
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
add_library(momentum_kkt_solver SHARED
  src/linear_solver/analysis_cache.cpp
  src/linear_solver/kkt_ordering.cpp
  src/linear_solver/supernodal_symbolic.cpp
  src/linear_solver/supernodal_ldlt.cpp
  src/linear_solver/bunch_kaufman.cpp
  src/linear_solver/ma27_entry_points.cpp
)
set_target_properties(momentum_kkt_solver PROPERTIES OUTPUT_NAME hsl)
target_include_directories(momentum_kkt_solver PUBLIC include PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(momentum_kkt_solver PRIVATE ${CHOLMOD_LIBRARY} LAPACK::LAPACK BLAS::BLAS)
momentum_target_defaults(momentum_kkt_solver)
install(TARGETS momentum_kkt_solver LIBRARY DESTINATION lib)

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
  src/nlp/solution_shift.cpp
  src/planner/task_validation.cpp
  src/planner/plan_report.cpp
  src/planner/plan_warnings.cpp
  src/planner/planner.cpp
)
target_link_libraries(momentum_planner PUBLIC momentum_model momentum_kkt_solver PkgConfig::IPOPT Threads::Threads)
momentum_target_defaults(momentum_planner)

# The three binaries' command line (CLI11): help, version, validators, exit codes.
add_library(momentum_command_line STATIC src/common/command_line.cpp)
target_include_directories(momentum_command_line PUBLIC include PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(momentum_command_line PUBLIC CLI11::CLI11)
add_dependencies(momentum_command_line momentum_version_header)
momentum_target_defaults(momentum_command_line)
