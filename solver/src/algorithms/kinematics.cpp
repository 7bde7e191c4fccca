#include "momentum/algorithms/kinematics.hpp"

#include "momentum/common/check_argument.hpp"

namespace momentum {

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  MOMENTUM_CHECK_ARGUMENT_SIZE(data.body_pose.size(), model.bodies.size(), "data (made for another model)");
  for (int k = 0; k < model.nq(); ++k) {
    const Joint& j = model.joints[static_cast<size_t>(k)];
    const Eigen::Isometry3d parent =
        j.parent < 0 ? Eigen::Isometry3d::Identity() : data.body_pose[static_cast<size_t>(j.parent)];
    Eigen::Isometry3d& pose = data.body_pose[static_cast<size_t>(k)];
    pose = parent * j.placement;
    const Vector3 axis = pose.linear() * j.axis;
    Vector6& s = data.joint_motion[static_cast<size_t>(k)];
    if (j.type == JointType::kRevolute) {
      pose.linear() = pose.linear() * Eigen::AngleAxisd(q[k], j.axis).toRotationMatrix();
      s = revoluteMotion(axis, pose.translation());
    } else {
      pose.translation() += q[k] * axis;
      s << axis, Vector3::Zero();
    }
  }
  for (size_t f = 0; f < model.frames.size(); ++f) {
    data.frame_pose[f] = data.body_pose[static_cast<size_t>(model.frames[f].body)] * model.frames[f].placement;
  }
}

void forwardVelocities(const Model& model, Data& data, const Eigen::Ref<const VectorX>& qd) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(qd.size(), model.nq(), "qd");
  for (int k = 0; k < model.nq(); ++k) {
    const int parent = model.joints[static_cast<size_t>(k)].parent;
    const Vector6 base = parent < 0 ? Vector6::Zero() : data.body_velocity[static_cast<size_t>(parent)];
    data.body_velocity[static_cast<size_t>(k)] = base + data.joint_motion[static_cast<size_t>(k)] * qd[k];
  }
}

void frameJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> jacobian) {
  MOMENTUM_CHECK_ARGUMENT_INDEX(frame, model.frames.size(), "frame");
  MOMENTUM_CHECK_ARGUMENT_SIZE(jacobian.cols(), model.nq(), "jacobian's columns");
  const int body = model.frames[static_cast<size_t>(frame)].body;
  const Vector3 p = data.frame_pose[static_cast<size_t>(frame)].translation();
  for (int k = 0; k < model.nq(); ++k) {
    if (model.isAncestorOrSelf(k, body)) {
      const Vector6& s = data.joint_motion[static_cast<size_t>(k)];
      jacobian.col(k).head<3>() = pointVelocity(s, p);
      jacobian.col(k).tail<3>() = s.tail<3>();
    } else {
      jacobian.col(k).setZero();
    }
  }
}

Eigen::Quaterniond frameQuaternion(const Data& data, int frame) {
  return Eigen::Quaterniond(data.frame_pose[static_cast<size_t>(frame)].linear());
}

void frameQuaternionJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix4X> jacobian) {
  MOMENTUM_CHECK_ARGUMENT_INDEX(frame, model.frames.size(), "frame");
  MOMENTUM_CHECK_ARGUMENT_SIZE(jacobian.cols(), model.nq(), "jacobian's columns");
  // A rotation of the frame at angular velocity ω (in {I}) moves its quaternion at ½ (ω, 0) ⊗ Q.
  const Eigen::Quaterniond qt = frameQuaternion(data, frame);
  const int body = model.frames[static_cast<size_t>(frame)].body;
  for (int k = 0; k < model.nq(); ++k) {
    if (!model.isAncestorOrSelf(k, body)) {
      jacobian.col(k).setZero();
      continue;
    }
    const Vector3 w = data.joint_motion[static_cast<size_t>(k)].tail<3>();
    const Eigen::Quaterniond dq = Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()) * qt;
    jacobian.col(k) << 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z(), 0.5 * dq.w();
  }
}

}  // namespace momentum
