// The hot paths allocate nothing: the model algorithms per knot and every Ipopt callback of the
// NLP on a new iterate. malloc is interposed in this test binary to count heap allocations
// (not built under the sanitizers, which interpose malloc themselves).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/controller_config.hpp"
#include "momentum/controller/mass_estimator.hpp"
#include "momentum/controller/tracking_controller.hpp"
#include "momentum/nlp/ipopt_adapter.hpp"
#include "momentum/planner/task_validation.hpp"
#include "support/random_state.hpp"

extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t n, size_t size);
extern "C" void* __libc_realloc(void* p, size_t size);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t n, size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}

namespace momentum {
namespace {

class AllocationCounter {
 public:
  AllocationCounter() {
    allocations = 0;
    counting = true;
  }
  ~AllocationCounter() { counting = false; }
  long count() const { return allocations.load(); }
};

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  AllocationCounter counter;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_GE(counter.count(), 1);
}

TEST(NoAllocation, ModelAlgorithms) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(3);
  const auto s = test::randomState(model, rng);
  Matrix6X jacobian(6, model.nq());
  Matrix4X quaternion_jacobian(4, model.nq());
  MatrixX actuation(model.nq(), model.nu());
  AllocationCounter counter;
  computeCentroidalDerivatives(model, data, s.q, s.qd);
  frameJacobian(model, data, model.end_effectors[0].frame, jacobian);
  frameQuaternionJacobian(model, data, model.end_effectors[1].frame, quaternion_jacobian);
  rnea(model, data, s.q, s.qd, s.qdd);
  crba(model, data, s.q);
  gravityVector(model, data, s.q);
  actuationMatrix(model, s.q, actuation);
  EXPECT_EQ(counter.count(), 0);
}

TEST(NoAllocation, IpoptCallbacksOnANewIterate) {
  const Model& model = test::ballbot();
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/reach_double.pbtxt", &task);
  const auto problem = std::get<PlanningProblem>(validateTask(model, task));
  Ipopt::SmartPtr<IpoptAdapter> nlp = new IpoptAdapter(model, problem.intervals, problem.formulation, 2);
  nlp->setProblem(problem);
  nlp->setColdStart();
  Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz_jac, nnz_h, style);
  std::vector<double> x(static_cast<size_t>(n)), g(static_cast<size_t>(m)), grad(static_cast<size_t>(n)),
      jac(static_cast<size_t>(nnz_jac)), hess(static_cast<size_t>(nnz_h)), lambda(static_cast<size_t>(m), 0.5);
  nlp->get_starting_point(n, true, x.data(), false, nullptr, nullptr, m, false, nullptr);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (double& v : x) v += jitter(rng);
  double f = 0.0;
  {
    AllocationCounter counter;
    nlp->eval_f(n, x.data(), true, f);
    nlp->eval_grad_f(n, x.data(), false, grad.data());
    nlp->eval_g(n, x.data(), false, m, g.data());
    nlp->eval_jac_g(n, x.data(), false, m, nnz_jac, nullptr, nullptr, jac.data());
    nlp->eval_h(n, x.data(), false, 1.0, m, lambda.data(), true, nnz_h, nullptr, nullptr, hess.data());
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_TRUE(std::isfinite(f));

  // A warm solve's first Hessian, of the problem its start solved (the predictor), allocates no more.
  NlpSolution previous;
  previous.x = x;
  previous.z_lower.assign(x.size(), 0.0);
  previous.z_upper.assign(x.size(), 0.0);
  previous.lambda = lambda;
  previous.valid = true;
  PlanningProblem moved = problem;
  moved.end_effectors[0].position.x() += 0.05;
  nlp->setProblem(moved);
  nlp->setWarmStart(previous, problem);
  AllocationCounter warm_counter;
  nlp->eval_h(n, x.data(), true, 1.0, m, lambda.data(), true, nnz_h, nullptr, nullptr, hess.data());
  nlp->eval_h(n, x.data(), false, 1.0, m, lambda.data(), true, nnz_h, nullptr, nullptr, hess.data());
  EXPECT_EQ(warm_counter.count(), 0);
}

TEST(NoAllocation, ControllerTick) {
  const Model& model = test::ballbot();
  const controller::ControllerConfig config =
      controller::readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  // A plan-shaped reference without solving: the neutral pose moving a little per knot.
  plan::Plan plan;
  for (int k = 0; k <= 10; ++k) {
    auto* knot = plan.add_knots();
    knot->set_t(0.1 * k);
    for (int i = 0; i < model.nq(); ++i) {
      knot->add_q(model.neutral_pose[i] + 0.01 * k * (i >= kBaseDofs));
      knot->add_qd(0.1 * (i >= kBaseDofs));
    }
    for (int i = 0; i < model.nu(); ++i) knot->add_actuator_inputs(1.0);
  }
  const controller::PlanReference reference(plan, model.nq(), model.nu());
  controller::TrackingController ctl(model, config);
  ctl.follow(&reference, 0.0);
  std::mt19937 rng(3);
  VectorX u(model.nu());
  const auto s = test::randomState(model, rng);
  ctl.compute(0.0, s.q, s.qd, u);  // first tick outside the count
  AllocationCounter counter;
  for (int k = 1; k < 700; ++k) ctl.compute(0.002 * k, s.q, s.qd, u);  // through the plan, its end and the hold
  EXPECT_EQ(counter.count(), 0);
}

// The re-planning loop's mass estimator observes every tick.
TEST(NoAllocation, MassEstimatorTick) {
  const Model& model = test::ballbot();
  controller::MassEstimatorOptions options;
  options.payload_links = {"toolL", "toolR"};
  options.body_link = "Link_Body";
  controller::MassEstimator estimator(model, options);
  std::mt19937 rng(5);
  const auto s = test::randomState(model, rng);
  const VectorX u = VectorX::Constant(model.nu(), 0.5);
  estimator.observe(s.q, s.qd, u, 0.002);  // the first tick outside the count
  AllocationCounter counter;
  for (int k = 1; k < 700; ++k) estimator.observe(s.q, s.qd, u, 0.002);  // past the settling and the filter
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(estimator.observed() + estimator.leftOut(), 600);
}

}  // namespace
}  // namespace momentum
