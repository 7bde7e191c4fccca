#pragma once
// Eigen to the geometry messages of proto/momentum/geometry.proto (quaternions as x, y, z, w).
#include "momentum/geometry.pb.h"
#include "momentum/spatial/spatial.hpp"

namespace momentum {

inline void toProto(const Vector3& v, geometry::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

inline void toProto(const Eigen::Quaterniond& q, geometry::Quaternion* out) {
  out->set_x(q.x());
  out->set_y(q.y());
  out->set_z(q.z());
  out->set_w(q.w());
}

}  // namespace momentum
