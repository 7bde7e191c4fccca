#include "momentum/nlp/costs/joint_jerk.hpp"

#include "momentum/nlp/knot_evaluator.hpp"

namespace momentum {

JointJerkCost::JointJerkCost(const VariableLayout& layout, double weight, double dt)
    : layout_(&layout), weight_(weight), dt_(dt) {
  // G over u = (start, midpoint, end): rows sum to zero (a constant q̈ has no jerk). ∫₀¹ L_i' L_j'
  // with L' = (4τ − 3, 4 − 8τ, 4τ − 1) for the quadratic; for q̈ linear the middle is unused.
  static constexpr double kQuadratic[3][3] = {
      {7.0 / 3, -8.0 / 3, 1.0 / 3}, {-8.0 / 3, 16.0 / 3, -8.0 / 3}, {1.0 / 3, -8.0 / 3, 7.0 / 3}};
  static constexpr double kLinear[3][3] = {{1.0, 0.0, -1.0}, {0.0, 0.0, 0.0}, {-1.0, 0.0, 1.0}};
  const bool quartic = layout.quarticIntervals();
  const auto& g = quartic ? kQuadratic : kLinear;
  // u = M y: q̈[k−1], q̈_m (quartic only; the midpoint's q̈ weights), q̈[k].
  double m[3][kInputs] = {{0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  if (quartic) {
    const MidpointWeights w(dt);
    const double* a = w.t[MidpointWeights::kQdd];
    m[1][kQd0] = a[MidpointWeights::kQd0];
    m[1][kQdd0] = a[MidpointWeights::kQdd0];
    m[1][kQd1] = a[MidpointWeights::kQd1];
    m[1][kQdd1] = a[MidpointWeights::kQdd1];
  }
  for (int a = 0; a < kInputs; ++a) {
    for (int b = 0; b < kInputs; ++b) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) gram_[a][b] += m[i][a] * g[i][j] * m[j][b];
      }
    }
  }
}

double JointJerkCost::value(const double* x) const {
  if (!active()) return 0.0;
  double total = 0.0;
  for (int k = 1; k < layout_->knots(); ++k) {
    const double* y[kInputs] = {x + layout_->qd(k - 1), x + layout_->qdd(k - 1), x + layout_->qd(k),
                                x + layout_->qdd(k)};
    for (int j = 0; j < layout_->nq(); ++j) {
      for (int a = 0; a < kInputs; ++a) {
        for (int b = 0; b < kInputs; ++b) total += gram_[a][b] * y[a][j] * y[b][j];
      }
    }
  }
  return weight_ / dt_ * total;
}

void JointJerkCost::addGradient(const double* x, double* grad) const {
  if (!active()) return;
  const double scale = 2.0 * weight_ / dt_;
  for (int k = 1; k < layout_->knots(); ++k) {
    const int at[kInputs] = {layout_->qd(k - 1), layout_->qdd(k - 1), layout_->qd(k), layout_->qdd(k)};
    for (int j = 0; j < layout_->nq(); ++j) {
      for (int a = 0; a < kInputs; ++a) {
        double g = 0.0;
        for (int b = 0; b < kInputs; ++b) g += gram_[a][b] * x[at[b] + j];
        grad[at[a] + j] += scale * g;
      }
    }
  }
}

}  // namespace momentum
