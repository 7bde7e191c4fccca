#pragma once
// Spatial (6D) algebra on plain Eigen types. Convention (as Pinocchio): motion vectors are
// [linear; angular], force vectors are [force; moment], all expressed in the inertial frame
// about its origin unless a function says otherwise.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace momentum {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix4X = Eigen::Matrix<double, 4, Eigen::Dynamic>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

inline Matrix3 skew(const Vector3& v) {
  Matrix3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// a x b for motion vectors a, b.
inline Vector6 crossMotion(const Vector6& a, const Vector6& b) {
  Vector6 out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

// [a ×] for a motion vector a: crossMotionMatrix(a) b = crossMotion(a, b).
inline Matrix6 crossMotionMatrix(const Vector6& a) {
  Matrix6 out = Matrix6::Zero();
  const Matrix3 angular = skew(a.tail<3>());
  out.topLeftCorner<3, 3>() = angular;
  out.topRightCorner<3, 3>() = skew(a.head<3>());
  out.bottomRightCorner<3, 3>() = angular;
  return out;
}

// a x* f for a motion vector a and a force vector f.
inline Vector6 crossForce(const Vector6& a, const Vector6& f) {
  Vector6 out;
  out.head<3>() = a.tail<3>().cross(f.head<3>());
  out.tail<3>() = a.tail<3>().cross(f.tail<3>()) + a.head<3>().cross(f.head<3>());
  return out;
}

// Spatial inertia about the inertial origin of a body with mass m, centre of mass c and
// rotational inertia ic about c, both in inertial-frame coordinates.
inline Matrix6 spatialInertia(double m, const Vector3& c, const Matrix3& ic) {
  const Matrix3 cx = skew(c);
  Matrix6 out;
  out.topLeftCorner<3, 3>() = m * Matrix3::Identity();
  out.topRightCorner<3, 3>() = -m * cx;
  out.bottomLeftCorner<3, 3>() = m * cx;
  out.bottomRightCorner<3, 3>() = ic - m * cx * cx;
  return out;
}

// Motion vector of a rotation about the unit axis a through the point o.
inline Vector6 revoluteMotion(const Vector3& a, const Vector3& o) {
  Vector6 out;
  out.head<3>() = o.cross(a);
  out.tail<3>() = a;
  return out;
}

// Velocity of the point p of a body moving with the motion vector v.
inline Vector3 pointVelocity(const Vector6& v, const Vector3& p) { return v.head<3>() + v.tail<3>().cross(p); }

}  // namespace momentum
