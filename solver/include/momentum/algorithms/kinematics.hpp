#pragma once
// Forward kinematics and frame Jacobians. All results are in the inertial frame {I}.
#include "momentum/model/data.hpp"

namespace momentum {

// Body and frame poses and the joint motion vectors S_k for configuration q.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q);

// Body velocities V_k for q̇; needs forwardKinematics at the same q first.
void forwardVelocities(const Model& model, Data& data, const Eigen::Ref<const VectorX>& qd);

// Jacobian of a frame's [linear velocity of its origin; angular velocity], both in {I}:
// columns for joints that do not move the frame are zero. Needs forwardKinematics.
void frameJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> jacobian);

// Orientation of a frame as a unit quaternion with w >= 0 is not enforced: the sign follows Eigen's
// conversion from the rotation matrix, which is continuous away from 180° rotations.
Eigen::Quaterniond frameQuaternion(const Data& data, int frame);

// d quaternion / d q, rows (x, y, z, w), consistent with frameQuaternion.
void frameQuaternionJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix4X> jacobian);

}  // namespace momentum
