#include "momentum/model/model.hpp"

#include "momentum/model/data.hpp"

namespace momentum {
namespace {
template <class Range>
int indexByName(const Range& range, const std::string& name) {
  for (size_t i = 0; i < range.size(); ++i) {
    if (range[i].name == name) return static_cast<int>(i);
  }
  return -1;
}
}  // namespace

int Model::jointIndex(const std::string& name) const { return indexByName(joints, name); }
int Model::frameIndex(const std::string& name) const { return indexByName(frames, name); }
int Model::endEffectorIndex(const std::string& name) const { return indexByName(end_effectors, name); }

std::vector<std::string> Model::jointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  return names;
}

Data::Data(const Model& model)
    : body_pose(model.bodies.size(), Eigen::Isometry3d::Identity()),
      frame_pose(model.frames.size(), Eigen::Isometry3d::Identity()),
      joint_motion(model.bodies.size(), Vector6::Zero()),
      body_velocity(model.bodies.size(), Vector6::Zero()),
      body_inertia(model.bodies.size(), Matrix6::Zero()),
      subtree_inertia(model.bodies.size(), Matrix6::Zero()),
      subtree_momentum(model.bodies.size(), Vector6::Zero()),
      com_jacobian(Matrix3X::Zero(3, model.nq())),
      centroidal_matrix(Matrix6X::Zero(6, model.nq())),
      momentum_dq(Matrix6X::Zero(6, model.nq())),
      body_acceleration(model.bodies.size(), Vector6::Zero()),
      body_force(model.bodies.size(), Vector6::Zero()),
      tau(VectorX::Zero(model.nq())),
      zero(VectorX::Zero(model.nq())),
      mass_matrix(MatrixX::Zero(model.nq(), model.nq())) {}

}  // namespace momentum
