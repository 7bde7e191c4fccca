#pragma once
// A rigid body's mass properties and their composition: how the loader merges links into bodies
// and how a mass change (mass_change.hpp) moves mass within one.
#include "momentum/model/model.hpp"

namespace momentum {

struct MassProperties {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();      // in the body frame
  Matrix3 inertia = Matrix3::Zero();  // about com, body-frame axes
};

// The body with p added (a negative mass removes a part added before: the composition is linear in
// the masses and first and second moments).
void addMass(Body& body, const MassProperties& p);

}  // namespace momentum
