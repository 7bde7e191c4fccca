#include "momentum/nlp/costs/joint_jerk.hpp"

namespace momentum {

JointJerkCost::JointJerkCost(const VariableLayout& layout, double weight, double dt)
    : layout_(&layout), weight_(weight), dt_(dt) {}

double JointJerkCost::value(const double* x) const {
  if (!active()) return 0.0;
  double total = 0.0;
  for (int k = 1; k < layout_->knots(); ++k) {
    const double* now = x + layout_->qdd(k);
    const double* before = x + layout_->qdd(k - 1);
    for (int j = 0; j < layout_->nq(); ++j) total += (now[j] - before[j]) * (now[j] - before[j]);
  }
  return weight_ / dt_ * total;
}

void JointJerkCost::addGradient(const double* x, double* grad) const {
  if (!active()) return;
  const double scale = 2.0 * weight_ / dt_;
  for (int k = 1; k < layout_->knots(); ++k) {
    for (int j = 0; j < layout_->nq(); ++j) {
      const double step = x[layout_->qdd(k) + j] - x[layout_->qdd(k - 1) + j];
      grad[layout_->qdd(k) + j] += scale * step;
      grad[layout_->qdd(k - 1) + j] -= scale * step;
    }
  }
}

double JointJerkCost::diagonal(int k) const {
  const bool end = k == 0 || k == layout_->knots() - 1;  // in one interval, not two
  return (end ? 2.0 : 4.0) * weight_ / dt_;
}

}  // namespace momentum
