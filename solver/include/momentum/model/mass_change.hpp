#pragma once
// A model with changed mass properties (task.proto's MassChange: a payload in a hand, a COM moved):
// the planner's model for a task that names them, the simulated plant's model error, and what a
// re-planning loop estimates the robot carries. One definition of what a change means, so that the
// planner and the plant agree on it.
#include <string>

#include "momentum/model/model.hpp"

namespace momentum {

// The added mass's own inertia: a solid sphere of this radius (m).
inline constexpr double kAddedMassRadius = 0.05;
inline constexpr double kMaxAddedMass = 1000.0;  // kg
inline constexpr double kMaxComShift = 1.0;      // m

struct MassChange {
  std::string link;                 // a URDF link
  double added_mass = 0.0;          // kg
  Vector3 shift = Vector3::Zero();  // m, of the link's COM, in the link frame
  bool operator==(const MassChange&) const = default;
};

// "" if the change's numbers are valid, else what is wrong with them (the link is not checked).
std::string massChangeError(const MassChange& change);

// Applies the change to the body that carries the link: the link's own mass moves by the shift, the
// added mass sits at the link's moved COM, its inertia about the COM is kept plus the added mass's.
// Throws std::invalid_argument naming the link if the model has no such link (or it is the ball,
// whose mass the rolling model fixes) or the numbers are invalid.
void applyMassChange(Model& model, const MassChange& change);

}  // namespace momentum
