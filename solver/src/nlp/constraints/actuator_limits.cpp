#include "momentum/nlp/constraints/actuator_limits.hpp"

#include "momentum/algorithms/dynamics.hpp"

namespace momentum {
namespace {

constexpr int kYawInput = 2;

}  // namespace

ActuatorLimitConstraint::ActuatorLimitConstraint(const Model& model) : model_(model), limit_(model.nu()) {
  for (int i = 0; i < model.nu(); ++i) {
    limit_[i] = model.planning_effort_share * model.limits.effort_max[Model::coordinateOf(i)];
  }
}

void ActuatorLimitConstraint::bounds(double* lower, double* upper) const {
  for (int i = 0; i < rows(); ++i) {
    lower[i] = -limit_[i];
    upper[i] = limit_[i];
  }
}

void ActuatorLimitConstraint::rowScaling(const TypicalMagnitudes&, double* scaling) const {
  for (int i = 0; i < rows(); ++i) scaling[i] = 1.0 / limit_[i];
}

void ActuatorLimitConstraint::calc(const TermContext& c, int k, double* g) const {
  const Eigen::Map<const VectorX> q(c.x + c.layout.q(k), c.layout.nq());
  actuatorInputs(model_, q, c.eval.knot(k).inverse_dynamics.tau, Eigen::Map<VectorX>(g, rows()));
}

template <class Add>
void ActuatorLimitConstraint::forEachWeight(const Eigen::Ref<const VectorX>& q, const double* lambda, Add add) const {
  for (int i = 0; i < rows(); ++i) add(Model::coordinateOf(i), lambda[i]);
  const DriveYawReaction s = driveYawReaction(model_, q);
  add(kBallX, -lambda[kYawInput] * s.x);
  add(kBallY, -lambda[kYawInput] * s.y);
}

void ActuatorLimitConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const InverseDynamicsDerivatives& d = c.eval.knot(k).inverse_dynamics;
  const int nq = c.layout.nq(), q = c.layout.q(k), qd = c.layout.qd(k), qdd = c.layout.qdd(k);
  const Eigen::Map<const VectorX> at(c.x + q, nq);
  const DriveYawReaction s = driveYawReaction(model_, at);
  for (int i = 0; i < rows(); ++i) {
    const int row = Model::coordinateOf(i);
    // u_yaw = τ_yaw − S(yaw, f_x) τ_x − S(yaw, f_y) τ_y; every other input is its coordinate's τ.
    auto of = [&](const MatrixX& m, int j) {
      return i == kYawInput ? m(row, j) - s.x * m(kBallX, j) - s.y * m(kBallY, j) : m(row, j);
    };
    for (int j = 0; j < nq; ++j) {
      double v = of(d.dq, j);
      if (i == kYawInput && j == kLeanX) v -= s.x_dlean_x * d.tau[kBallX];
      if (i == kYawInput && j == kLeanY) v -= s.x_dlean_y * d.tau[kBallX] + s.y_dlean_y * d.tau[kBallY];
      emit(i, q + j, v);
    }
    for (int j = 0; j < nq; ++j) emit(i, qd + j, of(d.dqd, j));
    for (int j = 0; j < nq; ++j) emit(i, qdd + j, of(d.dqdd, j));
  }
}

void ActuatorLimitConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  const InverseDynamicsDerivatives& d = kk.inverse_dynamics;
  const int nq = model_.nq();
  forEachWeight(d.q, lambda, [&](int row, double w) {
    for (int j = 0; j < nq; ++j) {
      grad[j] += w * d.dq(row, j);
      grad[nq + j] += w * d.dqd(row, j);
      grad[2 * nq + j] += w * d.dqdd(row, j);
    }
  });
  addInverseDynamicsWeightGradient(d.q, d.tau, lambda, grad);
}

void ActuatorLimitConstraint::addInverseDynamicsWeights(const Eigen::Ref<const VectorX>& q, const double* lambda,
                                                        double* per_coordinate) const {
  forEachWeight(q, lambda, [&](int row, double w) { per_coordinate[row] += w; });
}

void ActuatorLimitConstraint::addInverseDynamicsWeightGradient(const Eigen::Ref<const VectorX>& q,
                                                               const Eigen::Ref<const VectorX>& tau,
                                                               const double* lambda, double* grad) const {
  // The yaw row's weights on the ball rows turn with the lean.
  const DriveYawReaction s = driveYawReaction(model_, q);
  grad[kLeanX] -= lambda[kYawInput] * s.x_dlean_x * tau[kBallX];
  grad[kLeanY] -= lambda[kYawInput] * (s.x_dlean_y * tau[kBallX] + s.y_dlean_y * tau[kBallY]);
}

}  // namespace momentum
