#include "momentum/nlp/constraints/arm_torque.hpp"

namespace momentum {

ArmTorqueConstraint::ArmTorqueConstraint(const Model& model)
    : limit_(model.limits.effort_max.tail(model.nq() - kBaseDofs)) {}

void ArmTorqueConstraint::bounds(double* lower, double* upper) const {
  for (int i = 0; i < rows(); ++i) {
    lower[i] = -limit_[i];
    upper[i] = limit_[i];
  }
}

void ArmTorqueConstraint::rowScaling(const TypicalMagnitudes&, double* scaling) const {
  for (int i = 0; i < rows(); ++i) scaling[i] = 1.0 / limit_[i];
}

void ArmTorqueConstraint::calc(const TermContext& c, int k, double* g) const {
  const VectorX& tau = c.eval.knot(k).inverse_dynamics.tau;
  for (int i = 0; i < rows(); ++i) g[i] = tau[kBaseDofs + i];
}

void ArmTorqueConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const InverseDynamicsDerivatives& d = c.eval.knot(k).inverse_dynamics;
  const int nq = c.layout.nq(), q = c.layout.q(k), qd = c.layout.qd(k), qdd = c.layout.qdd(k);
  for (int i = 0; i < rows(); ++i) {
    const int row = kBaseDofs + i;
    for (int j = 0; j < nq; ++j) emit(i, q + j, d.dq(row, j));
    for (int j = 0; j < nq; ++j) emit(i, qd + j, d.dqd(row, j));
    for (int j = 0; j < nq; ++j) emit(i, qdd + j, d.dqdd(row, j));
  }
}

void ArmTorqueConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  const InverseDynamicsDerivatives& d = kk.inverse_dynamics;
  const int nq = static_cast<int>(d.tau.size());
  for (int i = 0; i < rows(); ++i) {
    const int row = kBaseDofs + i;
    const double l = lambda[i];
    for (int j = 0; j < nq; ++j) {
      grad[j] += l * d.dq(row, j);
      grad[nq + j] += l * d.dqd(row, j);
      grad[2 * nq + j] += l * d.dqdd(row, j);
    }
  }
}

void ArmTorqueConstraint::addInverseDynamicsMultipliers(const double* lambda, double* per_coordinate) const {
  for (int i = 0; i < rows(); ++i) per_coordinate[kBaseDofs + i] += lambda[i];
}

}  // namespace momentum
