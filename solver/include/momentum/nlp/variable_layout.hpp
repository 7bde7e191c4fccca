#pragma once
// Where each decision variable of the trajectory optimization lives in Ipopt's vector x.
// Knot k holds, in order: q, q̇, q̈ (nq each), COM r, ṙ, r̈, contact force F (3 each), the vertical
// contact torque τ_z (1), centroidal momentum h and its rate ḣ ([linear; angular], 6 each).
namespace momentum {

class VariableLayout {
 public:
  VariableLayout(int nq, int knots) : nq_(nq), knots_(knots) {}

  int nq() const { return nq_; }
  int knots() const { return knots_; }
  int perKnot() const { return 3 * nq_ + 3 * 3 + 3 + 1 + 6 + 6; }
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

 private:
  int nq_;
  int knots_;
};

}  // namespace momentum
