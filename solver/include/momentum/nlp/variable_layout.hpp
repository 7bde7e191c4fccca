#pragma once
// Where each decision variable of the trajectory optimization lives in Ipopt's vector x.
// Knot k holds, in order: q, q̇, q̈ (nq each), COM r, ṙ, r̈, contact force F (3 each), the vertical
// contact torque τ_z (1), centroidal momentum h and its rate ḣ ([linear; angular], 6 each).
// With quartic intervals (the Hermite–Simpson scheme) q over each interval is the quartic whose
// q̈ is quadratic through both knots' q̈ and a midpoint q̈ that is no variable of its own: it follows
// from the knots' (q̇, q̈) (MidpointWeights, knot_evaluator.hpp), so the layout is the same.
namespace momentum {

class VariableLayout {
 public:
  VariableLayout(int nq, int knots, bool quartic_intervals = false)
      : nq_(nq), knots_(knots), quartic_intervals_(quartic_intervals) {}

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
  bool quarticIntervals() const { return quartic_intervals_; }

 private:
  int nq_;
  int knots_;
  bool quartic_intervals_;
};

}  // namespace momentum
