#pragma once
// The model quantities of every knot for one iterate x, computed once per new x and shared by
// the cost, constraint and derivative callbacks. Knots are independent, so they are split across
// a persistent worker thread when there is more than one core.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/common/cpu_time.hpp"
#include "momentum/model/data.hpp"
#include "momentum/nlp/variable_layout.hpp"

namespace momentum {

struct KnotKinematics {
  explicit KnotKinematics(const Model& model);
  Data data;  // COM, Jcom, momentum, A(q), d(A q̇)/dq
  std::vector<Matrix6X> end_effector_jacobian;
  std::vector<Matrix4X> end_effector_quaternion_jacobian;
  std::vector<Eigen::Quaterniond> end_effector_quaternion;
  MomentumRate momentum_rate;                   // at (q, q̇, q̈), when the evaluation includes q̈
  InverseDynamicsDerivatives inverse_dynamics;  // at (q, q̇, q̈), when the evaluator computes it
};

// The centroidal quantities at an interval's midpoint on the plan's curve (the Hermite–Simpson
// scheme's quartic), for the rows collocated there (MidpointBalanceConstraint).
struct MidpointKinematics {
  explicit MidpointKinematics(const Model& model);
  VectorX q, qd, qdd;  // on the curve at t_{k−1} + dt / 2
  Data data;           // COM, Jcom, A(q) at q (computeCentroidal; the rate needs no d(A q̇)/dq)
  MomentumRate momentum_rate;
};

// The state at an interval's midpoint in the Hermite–Simpson scheme, a linear map of the interval's
// knot variables X = (q0, q̇0, q̈0, q̇1, q̈1). q̈ is quadratic through q̈0, the midpoint's q̈_m and q̈1
// (algorithms/cubic_hermite.hpp), and Simpson's rule for q̇, q̇1 = q̇0 + dt/6 (q̈0 + 4 q̈_m + q̈1),
// gives q̈_m = 3 (q̇1 − q̇0) / (2 dt) − (q̈0 + q̈1) / 4: no variable of its own (a variable with that
// row would add 19 columns and 19 rows a knot to the KKT system for nothing). Then
//   q_m = q0 + dt (39 q̇0 + 9 q̇1) / 96 + dt² (11 q̈0 − 5 q̈1) / 192,
//   q̇_m = (q̇0 + q̇1) / 2 + dt (q̈0 − q̈1) / 8,
// and the step left for q, q1 = q0 + dt (q̇0 + q̇1) / 2 + dt² (q̈0 − q̈1) / 12 (constraint_set.cpp).
struct MidpointWeights {
  enum Input { kQ0, kQd0, kQdd0, kQd1, kQdd1, kInputs };
  enum Output { kQ, kQd, kQdd, kOutputs };
  explicit MidpointWeights(double dt);
  // ∂(q_m, q̇_m, q̈_m)/∂X, each a multiple of the identity.
  double t[kOutputs][kInputs];
};

// One of interval k's midpoint quantities (knots k − 1 and k) from x: output is a MidpointWeights::Output.
void midpointOutput(const VariableLayout& layout, const double* x, int k, const MidpointWeights& w, int output,
                    VectorX& out);
// Interval k's midpoint state (q, q̇, q̈) from x.
void midpointState(const VariableLayout& layout, const double* x, int k, const MidpointWeights& w, VectorX& q,
                   VectorX& qd, VectorX& qdd);

// Centroidal quantities with their derivatives and every end effector's pose and Jacobians at (q, q̇).
void evaluateKnotKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
                            KnotKinematics& out);
// The same and the momentum rate at (q, q̇, q̈).
void evaluateKnotKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
                            const Eigen::Ref<const VectorX>& qdd, KnotKinematics& out);

class KnotEvaluator {
 public:
  // with_momentum_rate: each knot's kinematics include the momentum rate at its (q, q̇, q̈);
  // with_inverse_dynamics: and the inverse dynamics with its derivatives; with_midpoints: each
  // interval's midpoint kinematics as well (setIntervalLength gives their dt).
  KnotEvaluator(const Model& model, int knots, int threads, bool with_momentum_rate, bool with_inverse_dynamics,
                bool with_midpoints = false);
  ~KnotEvaluator();
  KnotEvaluator(const KnotEvaluator&) = delete;
  KnotEvaluator& operator=(const KnotEvaluator&) = delete;

  void evaluate(const VariableLayout& layout, const double* x);
  // The inverse dynamics' derivatives at x, the x of the last evaluate (once per x): 2 nq + 2 rnea and
  // crba evaluations a knot, so they are computed for the Jacobian only, not at every trial point
  // (evaluate computes the torques themselves).
  void evaluateDerivatives(const VariableLayout& layout, const double* x);
  const KnotKinematics& knot(int k) const { return knots_[static_cast<size_t>(k)]; }
  // Interval k = 1..N's midpoint, between knots k − 1 and k (with_midpoints only).
  const MidpointKinematics& midpoint(int k) const { return midpoints_[static_cast<size_t>(k - 1)]; }
  void setIntervalLength(double dt) { dt_ = dt; }
  double intervalLength() const { return dt_; }

  // Runs task(context, begin, end, thread) over the knots, split between the worker (thread 1)
  // and the caller (thread 0); without a worker the caller runs all of them as thread 0.
  using RangeTask = void (*)(void* context, int begin, int end, int thread);
  void parallelFor(RangeTask task, void* context);

  // Runs task(context, 0) on the caller and task(context, 1) on the worker at once; both on the
  // caller, one after the other, without a worker.
  void runTwo(void (*task)(void* context, int part), void* context);
  bool hasWorker() const { return worker_.joinable(); }

  // CPU seconds the worker thread has used (0 without one): with the caller's, a solve's own.
  double workerCpuSeconds() { return threadCpuSeconds(worker_); }

 private:
  void evaluateRange(int begin, int end);
  void evaluateDerivativesRange(int begin, int end);
  void workerLoop();

  const Model& model_;
  std::vector<KnotKinematics> knots_;
  std::vector<MidpointKinematics> midpoints_;
  double dt_ = 0.1;
  bool with_momentum_rate_, with_inverse_dynamics_;
  bool derivatives_current_ = false;
  const VariableLayout* layout_ = nullptr;
  const double* x_ = nullptr;

  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<int> generation_{0};
  std::atomic<bool> worker_busy_{false};
  std::atomic<bool> stop_{false};
  int split_ = 0;
  RangeTask task_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace momentum
