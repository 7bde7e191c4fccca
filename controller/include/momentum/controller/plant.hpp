#pragma once
// What the controller drives: a simulated robot (sim/dart_plant) or, in its place, a hardware
// driver. State in the planner's 19 coordinates; inputs are the 17 actuator inputs
// u = [f_x, f_y, τ_yaw, τ_arms(14)] (the ball drive as the force at the contact, N; torques, N m).
#include "momentum/spatial/spatial.hpp"

namespace momentum::controller {

class Plant {
 public:
  virtual ~Plant() = default;
  // Puts the robot at (q, q̇) and its clock at 0.
  virtual void reset(const VectorX& q, const VectorX& qd) = 0;
  // Holds u for `duration` seconds of plant time.
  virtual void apply(const VectorX& u, double duration) = 0;
  // The measured state (with the plant's sensor noise, if any).
  virtual const VectorX& q() const = 0;
  virtual const VectorX& qd() const = 0;
  virtual double time() const = 0;
  // Position of a named link's origin in {I}, as the plant itself computes it (m).
  virtual Vector3 linkPosition(const std::string& link) const = 0;
};

}  // namespace momentum::controller
