#pragma once
// DART's ballbot, built once for the simulated plant and for the cross-check of our algorithms:
// DART loads the same URDF; its tree is world → TranslationalJoint2D (the ball centre's x, y at
// height r_b, a carrier body for the ball) → EulerJoint XYZ (lean and yaw) → the body and arms as
// in the URDF, so DART's coordinates are the planner's 19 (in another order: `index`).
#include <dart/dynamics/Skeleton.hpp>
#include <string>
#include <vector>

#include "momentum/model/mass_change.hpp"
#include "momentum/model/model.hpp"

namespace momentum::controller {

// How the rolling ball's spin enters DART's tree, which has no rolling joint.
enum class BallSpin {
  // As extra carrier mass I_b / r_b²: for a uniform ball rolling without slip, its kinetic energy
  // is exactly that of this mass translating with it (and it feels no gravity work). The plant's.
  kAsCarrierMass,
  // Left out: the carrier has the ball's mass and inertia only, so that DART's mass, COM and
  // momentum are the robot's; whoever compares adds the spin terms (the cross-check).
  kLeftOut,
};

struct BallbotSkeleton {
  dart::dynamics::SkeletonPtr skeleton;
  dart::dynamics::BodyNode* body = nullptr;  // the body whose pose the Euler angles describe
  std::vector<int> index;                    // our coordinate k is DART's dof index[k]
};

// Throws std::runtime_error naming what DART could not load or find.
BallbotSkeleton makeBallbotSkeleton(const Model& model, const std::string& urdf_path, BallSpin spin);

// The change on DART's link, as applyMassChange makes it on our model (mass_change.hpp): the plant's
// model error. Throws std::invalid_argument naming the link if the skeleton has no such link or the
// change's numbers are invalid.
void applyMassChange(dart::dynamics::Skeleton& skeleton, const MassChange& change);

}  // namespace momentum::controller
