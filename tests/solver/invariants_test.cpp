// Physical invariants of the model's algorithms.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

class Invariants : public ::testing::Test {
 protected:
  const Model& model = test::ballbot();
  Data data{model};
  std::mt19937 rng{7};
};

TEST_F(Invariants, TotalMassIsTheUrdfSum) {
  // 64.86 body + 2.72 ball + 0.3 sensors + 2 x (13.487 arm + 3.9 hand).
  EXPECT_NEAR(model.total_mass, 102.654, 1e-9);
  computeCentroidal(model, data, VectorX::Zero(model.nq()), VectorX::Zero(model.nq()));
  EXPECT_NEAR(data.mass, model.total_mass, 1e-12);
}

TEST_F(Invariants, PureTranslationCarriesLinearMomentumAndOnlyTheBallSpin) {
  for (int i = 0; i < 100; ++i) {
    auto s = test::randomState(model, rng);
    VectorX qd = VectorX::Zero(model.nq());
    qd[kBallX] = s.qd[0];
    qd[kBallY] = s.qd[1];
    computeCentroidal(model, data, s.q, qd);
    const Vector3 v(qd[kBallX], qd[kBallY], 0.0);
    EXPECT_LE((data.momentum.head<3>() - model.total_mass * v).norm(), 1e-9);
    const Vector3 spin = model.ball_inertia * ballAngularVelocity(model, qd[kBallX], qd[kBallY]);
    EXPECT_LE((data.momentum.tail<3>() - spin).norm(), 1e-9);
  }
}

TEST_F(Invariants, MomentumIsTheSumOfTheBodiesMomenta) {
  // Each body's COM velocity and angular velocity from finite differences of its pose alone.
  const double dt = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidal(model, data, s.q, s.qd);
    Data plus(model), minus(model);
    forwardKinematics(model, plus, s.q + dt * s.qd);
    forwardKinematics(model, minus, s.q - dt * s.qd);
    Vector3 linear = Vector3::Zero(), angular = Vector3::Zero();
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const Body& body = model.bodies[b];
      if (body.mass == 0.0) continue;
      const Vector3 c = data.body_pose[b] * body.com;
      const Vector3 v = (plus.body_pose[b] * body.com - minus.body_pose[b] * body.com) / (2 * dt);
      const Eigen::AngleAxisd turn(plus.body_pose[b].linear() * minus.body_pose[b].linear().transpose());
      const Vector3 w = turn.axis() * turn.angle() / (2 * dt);
      const Matrix3 rot = data.body_pose[b].linear();
      linear += body.mass * v;
      angular += rot * body.inertia * rot.transpose() * w + body.mass * (c - data.com).cross(v);
    }
    angular += model.ball_inertia * ballAngularVelocity(model, s.qd[kBallX], s.qd[kBallY]);
    EXPECT_LE((data.momentum.head<3>() - linear).norm(), 1e-6 * std::max(1.0, linear.norm())) << i;
    EXPECT_LE((data.momentum.tail<3>() - angular).norm(), 1e-6 * std::max(1.0, angular.norm())) << i;
  }
}

TEST_F(Invariants, InverseDynamicsSplitsIntoMassMatrixAndBias) {
  for (int i = 0; i < 100; ++i) {
    const auto s = test::randomState(model, rng);
    rnea(model, data, s.q, s.qd, s.qdd);
    const VectorX full = data.tau;
    rnea(model, data, s.q, s.qd, VectorX::Zero(model.nq()));
    const VectorX bias = data.tau;
    crba(model, data, s.q);
    EXPECT_LE(test::relativeError(VectorX(data.mass_matrix * s.qdd), VectorX(full - bias)), 1e-10) << i;
    EXPECT_LE((data.mass_matrix - data.mass_matrix.transpose()).norm(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(data.mass_matrix).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_F(Invariants, GravityIsTheGradientOfPotentialEnergy) {
  for (int i = 0; i < 100; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidal(model, data, s.q, s.qd);
    const VectorX expected = model.total_mass * model.gravity * data.com_jacobian.row(2).transpose();
    gravityVector(model, data, s.q);
    EXPECT_LE(test::relativeError(data.tau, expected), 1e-10) << i;
  }
}

TEST_F(Invariants, KineticEnergyMatchesTheMassMatrix) {
  // ½ q̇ᵀ M q̇ equals the sum of body kinetic energies plus the ball's spin.
  for (int i = 0; i < 50; ++i) {
    const auto s = test::randomState(model, rng);
    computeCentroidal(model, data, s.q, s.qd);
    double energy = 0.0;
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      energy += 0.5 * data.body_velocity[b].dot(data.body_inertia[b] * data.body_velocity[b]);
    }
    energy += 0.5 * model.ball_inertia * ballAngularVelocity(model, s.qd[0], s.qd[1]).squaredNorm();
    crba(model, data, s.q);
    EXPECT_NEAR(0.5 * s.qd.dot(data.mass_matrix * s.qd), energy, 1e-9 * std::max(1.0, energy));
  }
}

TEST_F(Invariants, ActuationDoesTheWorkOfTheMotors) {
  // Power of u through S(q) equals the drive's τ_b·(ω_ball − ω_body) + yaw and arm motor power.
  MatrixX s_matrix(model.nq(), model.nu());
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const auto s = test::randomState(model, rng);
    VectorX u(model.nu());
    for (int k = 0; k < model.nu(); ++k) u[k] = 10.0 * unit(rng);
    actuationMatrix(model, s.q, s_matrix);
    computeCentroidal(model, data, s.q, s.qd);
    const Vector3 w_body = data.body_velocity[static_cast<size_t>(model.body_index)].tail<3>();
    const Vector3 w_ball = ballAngularVelocity(model, s.qd[0], s.qd[1]);
    const Vector3 tau_ball(-model.ball_radius * u[1], model.ball_radius * u[0], 0.0);
    double power = tau_ball.dot(w_ball - w_body) + u[2] * s.qd[kYaw];
    for (int k = kBaseDofs; k < model.nq(); ++k) power += u[k - 2] * s.qd[k];
    EXPECT_NEAR(s.qd.dot(s_matrix * u), power, 1e-9 * std::max(1.0, std::abs(power))) << i;
  }
}

}  // namespace
}  // namespace momentum
