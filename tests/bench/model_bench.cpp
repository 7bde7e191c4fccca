// One knot's model evaluation as the NLP needs it: COM, A(q) q̇, both end-effector poses and all
// their first derivatives; and the dynamics algorithms for reference.
#include <benchmark/benchmark.h>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/algorithms/weighted_inverse_dynamics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

class ModelFixture : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    std::mt19937 rng(1);
    state_ = test::randomState(model, rng);
  }
  const Model& model = test::ballbot();
  Data data{model};
  test::State state_;
};

BENCHMARK_F(ModelFixture, KnotEvaluation)(benchmark::State& st) {
  Matrix6X jacobian(6, model.nq());
  Matrix4X quat_jacobian(4, model.nq());
  for (auto _ : st) {
    computeCentroidalDerivatives(model, data, state_.q, state_.qd);
    for (const auto& ee : model.end_effectors) {
      frameJacobian(model, data, ee.frame, jacobian);
      frameQuaternionJacobian(model, data, ee.frame, quat_jacobian);
      benchmark::DoNotOptimize(jacobian.data());
      benchmark::DoNotOptimize(quat_jacobian.data());
    }
    benchmark::DoNotOptimize(data.momentum_dq.data());
  }
}

BENCHMARK_F(ModelFixture, CentroidalOnly)(benchmark::State& st) {
  for (auto _ : st) {
    computeCentroidal(model, data, state_.q, state_.qd);
    benchmark::DoNotOptimize(data.momentum.data());
  }
}

BENCHMARK_F(ModelFixture, Rnea)(benchmark::State& st) {
  for (auto _ : st) {
    rnea(model, data, state_.q, state_.qd, state_.qdd);
    benchmark::DoNotOptimize(data.tau.data());
  }
}

BENCHMARK_F(ModelFixture, Crba)(benchmark::State& st) {
  for (auto _ : st) {
    crba(model, data, state_.q);
    benchmark::DoNotOptimize(data.mass_matrix.data());
  }
}

// The analytic derivatives of rnea over q, q̇ and q̈ (the arm torque rows' Jacobian, once a knot).
BENCHMARK_F(ModelFixture, InverseDynamicsDerivatives)(benchmark::State& st) {
  InverseDynamicsDerivatives out(model);
  for (auto _ : st) {
    computeInverseDynamicsDerivatives(model, state_.q, state_.qd, state_.qdd, out);
    benchmark::DoNotOptimize(out.dq.data());
  }
}

// The gradient of one weighted sum wᵀ τ (per direction of the exact Hessian's sweep), and its
// (q̇, q̇) curvature (once a knot).
BENCHMARK_F(ModelFixture, WeightedInverseDynamicsGradient)(benchmark::State& st) {
  WeightedInverseDynamics out(model);
  const VectorX w = VectorX::LinSpaced(model.nq(), -1.0, 1.0);
  for (auto _ : st) {
    computeWeightedInverseDynamicsGradient(model, state_.q, state_.qd, state_.qdd, w, out);
    benchmark::DoNotOptimize(out.dq.data());
  }
}

BENCHMARK_F(ModelFixture, WeightedInverseDynamicsVelocityHessian)(benchmark::State& st) {
  WeightedInverseDynamics out(model);
  const VectorX w = VectorX::LinSpaced(model.nq(), -1.0, 1.0);
  computeWeightedInverseDynamicsGradient(model, state_.q, state_.qd, state_.qdd, w, out);
  MatrixX hessian(model.nq(), model.nq());
  for (auto _ : st) {
    computeWeightedInverseDynamicsVelocityHessian(model, out.scratch, out, hessian);
    benchmark::DoNotOptimize(hessian.data());
  }
}

}  // namespace
}  // namespace momentum

BENCHMARK_MAIN();
