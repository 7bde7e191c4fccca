#pragma once
// Distances between the model's collision shapes (capsules, model.hpp) and their gradients over q,
// from the kinematics in Data. All points in the inertial frame {I}.
#include "momentum/model/data.hpp"

namespace momentum {

// The closest points of segments [p1, q1] and [p2, q2] (either may have zero length).
void closestPointsOfSegments(const Vector3& p1, const Vector3& q1, const Vector3& p2, const Vector3& q2, Vector3& c1,
                             Vector3& c2);

// Where a pair is closest: the two points and the unit normal from the second shape to the first.
struct CollisionWitness {
  Vector3 on_first = Vector3::Zero(), on_second = Vector3::Zero();
  Vector3 normal = Vector3::UnitX();
};

// The distance between the surfaces of a pair of shapes (negative when they overlap). Needs
// forwardKinematics.
double collisionDistance(const Model& model, const Data& data, const CollisionPair& pair,
                         CollisionWitness* witness = nullptr);

// Its derivative over q_coordinate: nᵀ (J(on_first) − J(on_second)), the witness points moving with
// their bodies (where the closest points are unique that is the distance's gradient, however they
// slide along the shapes). Zero unless the coordinate moves one of the two bodies (movesPair).
double collisionDistanceDerivative(const Model& model, const Data& data, const CollisionPair& pair,
                                   const CollisionWitness& witness, int coordinate);
bool movesPair(const Model& model, const CollisionPair& pair, int coordinate);

// The smallest distance over the model's checked pairs, and which pair (-1 when there are none).
struct ClosestPair {
  double distance = kInfinity;
  int pair = -1;
};
ClosestPair closestCollisionPair(const Model& model, const Data& data);

}  // namespace momentum
