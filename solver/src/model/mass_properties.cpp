#include "momentum/model/mass_properties.hpp"

namespace momentum {

void addMass(Body& body, const MassProperties& p) {
  const double m = body.mass + p.mass;
  if (m <= 0.0) return;
  const Vector3 c = (body.mass * body.com + p.mass * p.com) / m;
  auto shifted = [&](double mi, const Vector3& ci, const Matrix3& ii) {
    const Vector3 d = ci - c;
    return Matrix3(ii + mi * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
  };
  body.inertia = shifted(body.mass, body.com, body.inertia) + shifted(p.mass, p.com, p.inertia);
  body.com = c;
  body.mass = m;
}

}  // namespace momentum
