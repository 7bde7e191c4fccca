#pragma once
// Where each decision variable of the trajectory optimization lives in Ipopt's vector x.
// Knot k holds, in order: q, q̇, q̈ (nq each), COM r, ṙ, r̈, contact force F (3 each), the vertical
// contact torque τ_z (1), centroidal momentum h and its rate ḣ ([linear; angular], 6 each), and with
// midpoint accelerations (the Hermite–Simpson scheme) q̈ at the midpoint of the interval that ends
// at the knot (nq; unused at knot 0).
namespace momentum {

class VariableLayout {
 public:
  VariableLayout(int nq, int knots, bool midpoint_accelerations = false)
      : nq_(nq), knots_(knots), midpoint_accelerations_(midpoint_accelerations) {}

  int nq() const { return nq_; }
  int knots() const { return knots_; }
  int perKnot() const { return 3 * nq_ + 3 * 3 + 3 + 1 + 6 + 6 + (midpoint_accelerations_ ? nq_ : 0); }
  int size() const { return perKnot() * knots_; }

  int knot(int k) const { return k * perKnot(); }
  int q(int k) const { return knot(k); }
  int qd(int k) const { return knot(k) + nq_; }
  int qdd(int k) const { return knot(k) + 2 * nq_; }
  int com(int k) const { return knot(k) + 3 * nq_; }
  int comVelocity(int k) const { return com(k) + 3; }
  int comAcceleration(int k) const { return com(k) + 6; }
  int force(int k) const { return com(k) + 9; }
  int torqueZ(int k) const { return com(k) + 12; }
  int momentum(int k) const { return com(k) + 13; }
  int momentumRate(int k) const { return com(k) + 19; }
  bool hasMidpointAccelerations() const { return midpoint_accelerations_; }
  // q̈ at the midpoint of interval k (between knots k − 1 and k), held in knot k's block.
  int qddMid(int k) const { return com(k) + 25; }

 private:
  int nq_;
  int knots_;
  bool midpoint_accelerations_;
};

}  // namespace momentum
