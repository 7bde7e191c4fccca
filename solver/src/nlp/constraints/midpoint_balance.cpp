#include "momentum/nlp/constraints/midpoint_balance.hpp"

namespace momentum {
namespace {

// r − c: the COM from the contact point under the ball centre.
Vector3 leverArm(const MidpointKinematics& m) { return m.data.com - Vector3(m.q[kBallX], m.q[kBallY], 0.0); }

// ∂(r − c)/∂q_j: the COM's Jacobian column less the contact point's (it moves with the ball).
Vector3 leverArmColumn(const MidpointKinematics& m, int j) {
  Vector3 dr = m.data.com_jacobian.col(j);
  if (j == kBallX) dr[0] -= 1.0;
  if (j == kBallY) dr[1] -= 1.0;
  return dr;
}

// The residual's change along one column of a momentum-rate Jacobian: ∂ḣ_G + (r − c) × ∂ḣ_lin.
Vector3 alongRate(const Vector3& lever, const Matrix6X& d_rate, int j) {
  return d_rate.col(j).tail<3>() + lever.cross(Vector3(d_rate.col(j).head<3>()));
}

}  // namespace

void MidpointBalanceConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  // N m: the centroidal rows' angular scale (the weight at lever arms of about 1 m).
  scaling[0] = scaling[1] = 1.0 / typical.force;
}

void MidpointBalanceConstraint::calc(const TermContext& c, int k, double* g) const {
  const MidpointKinematics& m = c.eval.midpoint(k);
  const Vector6& h_dot = m.momentum_rate.value;
  const Vector3 r = h_dot.tail<3>() + leverArm(m).cross(Vector3(h_dot.head<3>()) - weight_);
  g[0] = r[0];
  g[1] = r[1];
}

void MidpointBalanceConstraint::midpointGradient(const MidpointKinematics& m, const double* lambda,
                                                 double* grad) const {
  const Vector3 lever = leverArm(m);
  const Vector3 f = Vector3(m.momentum_rate.value.head<3>()) - weight_;
  const Vector3 l(lambda[0], lambda[1], 0.0);
  const int nq = static_cast<int>(m.q.size());
  for (int j = 0; j < nq; ++j) {
    const Vector3 dr = leverArmColumn(m, j);
    grad[j] += l.dot(alongRate(lever, m.momentum_rate.dq, j) - f.cross(dr));
    grad[nq + j] += l.dot(alongRate(lever, m.momentum_rate.dqd, j));
    grad[2 * nq + j] += l.dot(alongRate(lever, m.data.centroidal_matrix, j));
  }
}

void MidpointBalanceConstraint::midpointVelocityHessian(const MidpointKinematics& m, const double* lambda,
                                                        const Eigen::Ref<const MatrixX>& h_aq, MatrixX& h_vv) const {
  // λᵀ R = cᵀ ḣ + (terms in q) with c = [ℓ × (r − c_contact); ℓ], ℓ = (λ_x, λ_y, 0); ḣ = A q̈ + Ȧ q̇
  // and Ȧ q̇ = Σ_j ∂A/∂q_j q̇_j q̇, so cᵀ Ȧ q̇ = q̇ᵀ B q̇ with B_ij = cᵀ ∂A_i/∂q_j (c held), and the
  // (q̈, q) block is B plus c's own change: h_aq(i, j) = B_ij + (ℓ × ∂(r − c)/∂q_j) · A_linear,i.
  const Vector3 l(lambda[0], lambda[1], 0.0);
  const int nq = static_cast<int>(m.q.size());
  for (int j = 0; j < nq; ++j) {
    const Vector3 dr = leverArmColumn(m, j);
    const Vector3 dc = l.cross(dr);
    for (int i = 0; i < nq; ++i) {
      const double b = h_aq(i, j) - dc.dot(Vector3(m.data.centroidal_matrix.col(i).head<3>()));
      h_vv(i, j) += b;
      h_vv(j, i) += b;
    }
  }
}

void MidpointBalanceConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const MidpointKinematics& m = c.eval.midpoint(k);
  const MidpointWeights w(c.eval.intervalLength());
  const Vector3 lever = leverArm(m);
  const Vector3 f = Vector3(m.momentum_rate.value.head<3>()) - weight_;
  const int nq = c.layout.nq();
  const int at[MidpointWeights::kInputs] = {c.layout.q(k - 1), c.layout.qd(k - 1), c.layout.qdd(k - 1), c.layout.qd(k),
                                            c.layout.qdd(k)};
  for (int j = 0; j < nq; ++j) {
    // Over the midpoint's (q, q̇, q̈), then over the knots' variables through the midpoint's weights.
    const Vector3 dr = leverArmColumn(m, j);
    const Vector3 g[MidpointWeights::kOutputs] = {alongRate(lever, m.momentum_rate.dq, j) - f.cross(dr),
                                                  alongRate(lever, m.momentum_rate.dqd, j),
                                                  alongRate(lever, m.data.centroidal_matrix, j)};
    for (int input = 0; input < MidpointWeights::kInputs; ++input) {
      const Vector3 d = w.t[0][input] * g[0] + w.t[1][input] * g[1] + w.t[2][input] * g[2];
      for (int i = 0; i < 2; ++i) emit(i, at[input] + j, d[i]);
    }
  }
}

}  // namespace momentum
