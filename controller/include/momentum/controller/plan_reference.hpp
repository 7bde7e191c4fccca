#pragma once
// A plan as a reference trajectory in time: q and q̇ by cubic Hermite interpolation between knots
// (so q̇ is the derivative of q), or with the Hermite–Simpson scheme's midpoint accelerations
// (Knot.qdd_mid) the quartic through them (algorithms/cubic_hermite.hpp): the plan's own curve
// either way. The planned actuator inputs linearly. Before the first knot the
// first is held; after the last, the last pose at rest. Sampling allocates nothing.
#include <vector>

#include "momentum/plan.pb.h"
#include "momentum/spatial/spatial.hpp"

namespace momentum::controller {

class PlanReference {
 public:
  PlanReference() = default;
  // Throws std::invalid_argument naming what is wrong (no knots, wrong sizes, times not increasing).
  PlanReference(const plan::Plan& plan, int nq, int nu);

  // Into preallocated vectors of size nq, nq, nu.
  void sample(double t, VectorX& q, VectorX& qd, VectorX& u) const;
  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  size_t knots() const { return times_.size(); }
  bool empty() const { return times_.empty(); }
  // Planned end-effector positions at the last knot ({I}, m), in the plan's end-effector order.
  const std::vector<Vector3>& finalEndEffectorPositions() const { return final_ee_; }
  const std::vector<std::string>& endEffectorNames() const { return ee_names_; }
  const VectorX& finalPose() const { return q_.back(); }

 private:
  std::vector<double> times_;
  std::vector<VectorX> q_, qd_, u_;
  std::vector<VectorX> qdd_mid_;  // per interval, from knot 1's on; empty for a cubic plan
  std::vector<Vector3> final_ee_;
  std::vector<std::string> ee_names_;
};

}  // namespace momentum::controller
