// Analytic first derivatives of the model against central finite differences.
#include <gtest/gtest.h>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/algorithms/weighted_inverse_dynamics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

constexpr int kStates = 100;
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

// Central difference of f(q) (returning a fixed-size vector) with respect to each coordinate.
template <class F>
MatrixX numericJacobian(const VectorX& q, F f) {
  const auto f0 = f(q);
  MatrixX j(f0.size(), q.size());
  for (int k = 0; k < q.size(); ++k) {
    VectorX qp = q, qm = q;
    qp[k] += kStep;
    qm[k] -= kStep;
    j.col(k) = (f(qp) - f(qm)) / (2.0 * kStep);
  }
  return j;
}

class Derivatives : public ::testing::Test {
 protected:
  const Model& model = test::ballbot();
  Data data{model};
  std::mt19937 rng{42};
};

TEST_F(Derivatives, InverseDynamicsWithRespectToConfigurationVelocityAndAcceleration) {
  InverseDynamicsDerivatives analytic(model);
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    computeInverseDynamicsDerivatives(model, s.q, s.qd, s.qdd, analytic);
    rnea(model, data, s.q, s.qd, s.qdd);
    ASSERT_LE(test::relativeError(analytic.tau, data.tau), 1e-14) << "state " << i;
    Data d(model);
    const auto tau = [&](const VectorX& q, const VectorX& qd, const VectorX& qdd) {
      rnea(model, d, q, qd, qdd);
      return VectorX(d.tau);
    };
    const MatrixX dq = numericJacobian(s.q, [&](const VectorX& q) { return tau(q, s.qd, s.qdd); });
    const MatrixX dqd = numericJacobian(s.qd, [&](const VectorX& qd) { return tau(s.q, qd, s.qdd); });
    const MatrixX dqdd = numericJacobian(s.qdd, [&](const VectorX& qdd) { return tau(s.q, s.qd, qdd); });
    ASSERT_LE(test::relativeError(analytic.dq, dq), kTolerance) << "state " << i;
    ASSERT_LE(test::relativeError(analytic.dqd, dqd), kTolerance) << "state " << i;
    ASSERT_LE(test::relativeError(analytic.dqdd, dqdd), kTolerance) << "state " << i;
  }
}

// The O(n) gradient of wᵀ τ against the full Jacobians (each checked against finite differences
// above) contracted with w, and its (q̇, q̇) curvature against central differences of the full
// model's q̇ Jacobian, contracted: Σ_i w_i ∂²τ_i/∂q̇².
TEST_F(Derivatives, WeightedInverseDynamicsGradientAndVelocityCurvature) {
  InverseDynamicsDerivatives full(model);
  WeightedInverseDynamics weighted(model);
  MatrixX hessian(model.nq(), model.nq());
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    VectorX w(model.nq());
    for (int c = 0; c < model.nq(); ++c) w[c] = normal(rng);
    computeInverseDynamicsDerivatives(model, s.q, s.qd, s.qdd, full);
    computeWeightedInverseDynamicsGradient(model, s.q, s.qd, s.qdd, w, weighted);
    ASSERT_LE(test::relativeError(weighted.tau, full.tau), 1e-14) << "state " << i;
    ASSERT_LE(test::relativeError(weighted.dq, VectorX(full.dq.transpose() * w)), 1e-10) << "state " << i;
    ASSERT_LE(test::relativeError(weighted.dqd, VectorX(full.dqd.transpose() * w)), 1e-10) << "state " << i;
    ASSERT_LE(test::relativeError(weighted.dqdd, VectorX(full.dqdd.transpose() * w)), 1e-10) << "state " << i;

    computeWeightedInverseDynamicsVelocityHessian(model, weighted.scratch, weighted, hessian);
    InverseDynamicsDerivatives other(model);
    const MatrixX numeric = numericJacobian(s.qd, [&](const VectorX& qd) {
      computeInverseDynamicsDerivatives(model, s.q, qd, s.qdd, other);
      return VectorX(other.dqd.transpose() * w);
    });
    ASSERT_LE(test::relativeError(hessian, numeric), kTolerance) << "state " << i;
    ASSERT_LE((hessian - hessian.transpose()).norm(), 1e-12 * hessian.norm()) << "state " << i;
  }
}

TEST_F(Derivatives, ComJacobian) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidal(model, data, s.q, s.qd);
    const Matrix3X analytic = data.com_jacobian;
    Data d(model);
    const MatrixX numeric = numericJacobian(s.q, [&](const VectorX& q) {
      computeCentroidal(model, d, q, s.qd);
      return Vector3(d.com);
    });
    ASSERT_LE(test::relativeError(analytic, numeric), kTolerance) << "state " << i;
  }
}

TEST_F(Derivatives, MomentumWithRespectToConfigurationAndVelocity) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidalDerivatives(model, data, s.q, s.qd);
    const Matrix6X dq = data.momentum_dq;
    const Matrix6X dqd = data.centroidal_matrix;
    Data d(model);
    const MatrixX numeric_q = numericJacobian(s.q, [&](const VectorX& q) {
      computeCentroidal(model, d, q, s.qd);
      return Vector6(d.momentum);
    });
    const MatrixX numeric_qd = numericJacobian(s.qd, [&](const VectorX& qd) {
      computeCentroidal(model, d, s.q, qd);
      return Vector6(d.momentum);
    });
    ASSERT_LE(test::relativeError(dq, numeric_q), kTolerance) << "state " << i;
    ASSERT_LE(test::relativeError(dqd, numeric_qd), kTolerance) << "state " << i;
  }
}

TEST_F(Derivatives, CentroidalBiasIsTheMomentumRateAtZeroAcceleration) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidalDerivatives(model, data, s.q, s.qd);
    const Vector6 bias = data.centroidal_bias;
    Data d(model);
    // Along q(t) = q + t q̇ with q̇ constant, dh/dt = Ȧ q̇.
    computeCentroidal(model, d, s.q + kStep * s.qd, s.qd);
    const Vector6 hp = d.momentum;
    computeCentroidal(model, d, s.q - kStep * s.qd, s.qd);
    const Vector6 numeric = (hp - d.momentum) / (2.0 * kStep);
    ASSERT_LE(test::relativeError(bias, numeric), kTolerance) << "state " << i;
  }
}

// ḣ = A q̈ + Ȧ q̇ against the time derivative of the momentum along q(t) = q + t q̇ + ½ t² q̈, and
// its Jacobians against central differences of it.
TEST_F(Derivatives, MomentumRateAndItsJacobians) {
  MomentumRate rate(model), other(model);
  Data d(model);
  const auto rate_at = [&](const VectorX& q, const VectorX& qd, const VectorX& qdd) {
    computeCentroidalDerivatives(model, d, q, qd);
    computeMomentumRate(model, d, q, qd, qdd, other);
    return Vector6(other.value);
  };
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidalDerivatives(model, data, s.q, s.qd);
    computeMomentumRate(model, data, s.q, s.qd, s.qdd, rate);
    const auto momentum_at = [&](double t) {
      computeCentroidal(model, d, s.q + t * s.qd + 0.5 * t * t * s.qdd, s.qd + t * s.qdd);
      return Vector6(d.momentum);
    };
    const Vector6 numeric = (momentum_at(kStep) - momentum_at(-kStep)) / (2.0 * kStep);
    ASSERT_LE(test::relativeError(rate.value, numeric), kTolerance) << "state " << i;
    const MatrixX dq = numericJacobian(s.q, [&](const VectorX& q) { return rate_at(q, s.qd, s.qdd); });
    const MatrixX dqd = numericJacobian(s.qd, [&](const VectorX& qd) { return rate_at(s.q, qd, s.qdd); });
    ASSERT_LE(test::relativeError(rate.dq, dq), kTolerance) << "state " << i;
    ASSERT_LE(test::relativeError(rate.dqd, dqd), kTolerance) << "state " << i;
  }
}

TEST_F(Derivatives, FrameJacobians) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model, rng);
    forwardKinematics(model, data, s.q);
    for (const auto& ee : model.end_effectors) {
      Matrix6X analytic(6, model.nq());
      frameJacobian(model, data, ee.frame, analytic);
      Matrix4X analytic_quat(4, model.nq());
      frameQuaternionJacobian(model, data, ee.frame, analytic_quat);
      const Eigen::Quaterniond q0 = frameQuaternion(data, ee.frame);
      Data d(model);
      const MatrixX numeric_position = numericJacobian(s.q, [&](const VectorX& q) {
        forwardKinematics(model, d, q);
        return Vector3(d.frame_pose[static_cast<size_t>(ee.frame)].translation());
      });
      const MatrixX numeric_quat = numericJacobian(s.q, [&](const VectorX& q) {
        forwardKinematics(model, d, q);
        Eigen::Quaterniond qt = frameQuaternion(d, ee.frame);
        if (qt.dot(q0) < 0.0) qt.coeffs() *= -1.0;  // same hemisphere as the analytic one
        return Eigen::Vector4d(qt.coeffs());
      });
      // Angular velocity from the rotation's change: ω dt = log(R(q + dq) R(q)^T).
      MatrixX numeric_angular(3, model.nq());
      for (int k = 0; k < model.nq(); ++k) {
        VectorX qp = s.q, qm = s.q;
        qp[k] += kStep;
        qm[k] -= kStep;
        forwardKinematics(model, d, qp);
        const Matrix3 rp = d.frame_pose[static_cast<size_t>(ee.frame)].linear();
        forwardKinematics(model, d, qm);
        const Eigen::AngleAxisd delta(rp * d.frame_pose[static_cast<size_t>(ee.frame)].linear().transpose());
        numeric_angular.col(k) = delta.axis() * delta.angle() / (2.0 * kStep);
      }
      ASSERT_LE(test::relativeError(analytic.topRows<3>(), numeric_position), kTolerance) << ee.name << " " << i;
      ASSERT_LE(test::relativeError(analytic.bottomRows<3>(), numeric_angular), kTolerance) << ee.name << " " << i;
      ASSERT_LE(test::relativeError(analytic_quat, numeric_quat), kTolerance) << ee.name << " " << i;
    }
  }
}

}  // namespace
}  // namespace momentum
