#include "momentum/nlp/costs/joint_jerk.hpp"

namespace momentum {

JointJerkCost::JointJerkCost(const VariableLayout& layout, double weight, double dt)
    : layout_(&layout), weight_(weight), dt_(dt) {}

double JointJerkCost::gram(int i, int j) const {
  // ∫₀¹ L_i' L_j' dτ with L' = (4τ − 3, 4 − 8τ, 4τ − 1): rows sum to zero (a constant q̈ has no jerk).
  static constexpr double kQuadratic[3][3] = {
      {7.0 / 3, -8.0 / 3, 1.0 / 3}, {-8.0 / 3, 16.0 / 3, -8.0 / 3}, {1.0 / 3, -8.0 / 3, 7.0 / 3}};
  static constexpr double kLinear[3][3] = {{1.0, 0.0, -1.0}, {0.0, 0.0, 0.0}, {-1.0, 0.0, 1.0}};
  return layout_->hasMidpointAccelerations() ? kQuadratic[i][j] : kLinear[i][j];
}

double JointJerkCost::value(const double* x) const {
  if (!active()) return 0.0;
  const bool mid = layout_->hasMidpointAccelerations();
  double total = 0.0;
  for (int k = 1; k < layout_->knots(); ++k) {
    const double* u[3] = {x + layout_->qdd(k - 1), mid ? x + layout_->qddMid(k) : nullptr, x + layout_->qdd(k)};
    for (int j = 0; j < layout_->nq(); ++j) {
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          if (u[a] && u[b]) total += gram(a, b) * u[a][j] * u[b][j];
        }
      }
    }
  }
  return weight_ / dt_ * total;
}

void JointJerkCost::addGradient(const double* x, double* grad) const {
  if (!active()) return;
  const bool mid = layout_->hasMidpointAccelerations();
  const double scale = 2.0 * weight_ / dt_;
  for (int k = 1; k < layout_->knots(); ++k) {
    const int at[3] = {layout_->qdd(k - 1), mid ? layout_->qddMid(k) : -1, layout_->qdd(k)};
    for (int j = 0; j < layout_->nq(); ++j) {
      for (int a = 0; a < 3; ++a) {
        if (at[a] < 0) continue;
        double g = 0.0;
        for (int b = 0; b < 3; ++b) {
          if (at[b] >= 0) g += gram(a, b) * x[at[b] + j];
        }
        grad[at[a] + j] += scale * g;
      }
    }
  }
}

double JointJerkCost::diagonal(int k) const {
  // q̈[k] ends interval k and starts interval k + 1 (one of them at the horizon's ends).
  double d = 0.0;
  if (k > 0) d += gram(2, 2);
  if (k + 1 < layout_->knots()) d += gram(0, 0);
  return 2.0 * weight_ / dt_ * d;
}

}  // namespace momentum
