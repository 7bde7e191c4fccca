#include "momentum/algorithms/collision.hpp"

#include <algorithm>

namespace momentum {
namespace {

constexpr double kDegenerate = 1e-12;  // squared length (m²) below which a segment is a point

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

void closestPointsOfSegments(const Vector3& p1, const Vector3& q1, const Vector3& p2, const Vector3& q2, Vector3& c1,
                             Vector3& c2) {
  // Minimise |p1 + s d1 − (p2 + t d2)|² over s, t in [0, 1]: the unconstrained s for the line pair,
  // clamped, then the t it gives, clamped, and s again for a clamped t.
  const Vector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kDegenerate && e <= kDegenerate) {
    // two points
  } else if (a <= kDegenerate) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kDegenerate) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > kDegenerate * a * e ? clamp01((b * f - c * e) / denominator) : 0.0;  // parallel: any s
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
}

double collisionDistance(const Model& model, const Data& data, const CollisionPair& pair, CollisionWitness* witness) {
  const CollisionShape& x = model.collision_shapes[static_cast<size_t>(pair.first)];
  const CollisionShape& y = model.collision_shapes[static_cast<size_t>(pair.second)];
  const Eigen::Isometry3d& px = data.body_pose[static_cast<size_t>(x.body)];
  const Eigen::Isometry3d& py = data.body_pose[static_cast<size_t>(y.body)];
  Vector3 c1, c2;
  closestPointsOfSegments(px * x.a, px * x.b, py * y.a, py * y.b, c1, c2);
  const Vector3 between = c1 - c2;
  const double centre_distance = between.norm();
  if (witness != nullptr) {
    witness->on_first = c1;
    witness->on_second = c2;
    // Axes that cross have no normal; any unit vector keeps the gradient finite.
    witness->normal = centre_distance > 1e-12 ? Vector3(between / centre_distance) : Vector3::UnitX();
  }
  return centre_distance - x.radius - y.radius;
}

double collisionDistanceDerivative(const Model& model, const Data& data, const CollisionPair& pair,
                                   const CollisionWitness& witness, int coordinate) {
  const int first = model.collision_shapes[static_cast<size_t>(pair.first)].body;
  const int second = model.collision_shapes[static_cast<size_t>(pair.second)].body;
  const Vector6& s = data.joint_motion[static_cast<size_t>(coordinate)];
  Vector3 v = Vector3::Zero();
  if (model.isAncestorOrSelf(coordinate, first)) v += pointVelocity(s, witness.on_first);
  if (model.isAncestorOrSelf(coordinate, second)) v -= pointVelocity(s, witness.on_second);
  return witness.normal.dot(v);
}

bool movesPair(const Model& model, const CollisionPair& pair, int coordinate) {
  return model.isAncestorOrSelf(coordinate, model.collision_shapes[static_cast<size_t>(pair.first)].body) ||
         model.isAncestorOrSelf(coordinate, model.collision_shapes[static_cast<size_t>(pair.second)].body);
}

ClosestPair closestCollisionPair(const Model& model, const Data& data) {
  ClosestPair closest;
  for (size_t i = 0; i < model.collision_pairs.size(); ++i) {
    const double d = collisionDistance(model, data, model.collision_pairs[i]);
    if (d < closest.distance) closest = {d, static_cast<int>(i)};
  }
  return closest;
}

}  // namespace momentum
