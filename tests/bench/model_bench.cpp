// One knot's model evaluation as the NLP needs it: COM, A(q) q̇, both end-effector poses and all
// their first derivatives; and the dynamics algorithms for reference.
#include <benchmark/benchmark.h>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

void BM_KnotEvaluation(benchmark::State& state) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(1);
  const auto s = test::randomState(model, rng);
  Matrix6X jacobian(6, model.nq());
  Matrix4X quat_jacobian(4, model.nq());
  for (auto _ : state) {
    computeCentroidalDerivatives(model, data, s.q, s.qd);
    for (const auto& ee : model.end_effectors) {
      frameJacobian(model, data, ee.frame, jacobian);
      frameQuaternionJacobian(model, data, ee.frame, quat_jacobian);
      benchmark::DoNotOptimize(jacobian.data());
      benchmark::DoNotOptimize(quat_jacobian.data());
    }
    benchmark::DoNotOptimize(data.momentum_dq.data());
  }
}
BENCHMARK(BM_KnotEvaluation);

void BM_CentroidalOnly(benchmark::State& state) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(1);
  const auto s = test::randomState(model, rng);
  for (auto _ : state) {
    computeCentroidal(model, data, s.q, s.qd);
    benchmark::DoNotOptimize(data.momentum.data());
  }
}
BENCHMARK(BM_CentroidalOnly);

void BM_Rnea(benchmark::State& state) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(1);
  const auto s = test::randomState(model, rng);
  for (auto _ : state) {
    rnea(model, data, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(data.tau.data());
  }
}
BENCHMARK(BM_Rnea);

void BM_Crba(benchmark::State& state) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(1);
  const auto s = test::randomState(model, rng);
  for (auto _ : state) {
    crba(model, data, s.q);
    benchmark::DoNotOptimize(data.mass_matrix.data());
  }
}
BENCHMARK(BM_Crba);

}  // namespace
}  // namespace momentum

BENCHMARK_MAIN();
