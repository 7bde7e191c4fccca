#include "momentum/nlp/knot_evaluator.hpp"

#include <chrono>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/kinematics.hpp"

namespace momentum {

namespace {

// Polls `ready` for up to kSpin; true when it held. The hand-over between the caller and the
// worker is a few microseconds this way, against 20-50 us through a condition variable's sleep.
constexpr auto kSpin = std::chrono::microseconds(100);
template <class Ready>
bool spinUntil(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  do {
    for (int i = 0; i < 64; ++i) {
      if (ready()) return true;
    }
  } while (std::chrono::steady_clock::now() < until);
  return ready();
}

}  // namespace

KnotKinematics::KnotKinematics(const Model& model)
    : data(model),
      end_effector_jacobian(model.end_effectors.size(), Matrix6X::Zero(6, model.nq())),
      end_effector_quaternion_jacobian(model.end_effectors.size(), Matrix4X::Zero(4, model.nq())),
      end_effector_quaternion(model.end_effectors.size(), Eigen::Quaterniond::Identity()),
      momentum_rate(model),
      inverse_dynamics(model) {}

MidpointKinematics::MidpointKinematics(const Model& model)
    : q(VectorX::Zero(model.nq())),
      qd(VectorX::Zero(model.nq())),
      qdd(VectorX::Zero(model.nq())),
      data(model),
      momentum_rate(model) {}

MidpointWeights::MidpointWeights(double dt)
    : t{{1.0, 39 * dt / 96, 11 * dt * dt / 192, 9 * dt / 96, -5 * dt * dt / 192},
        {0.0, 0.5, dt / 8, 0.5, -dt / 8},
        {0.0, -1.5 / dt, -0.25, 1.5 / dt, -0.25}} {}

void midpointOutput(const VariableLayout& layout, const double* x, int k, const MidpointWeights& w, int output,
                    VectorX& out) {
  const int nq = layout.nq();
  const int at[MidpointWeights::kInputs] = {layout.q(k - 1), layout.qd(k - 1), layout.qdd(k - 1), layout.qd(k),
                                            layout.qdd(k)};
  out.setZero();
  for (int i = 0; i < MidpointWeights::kInputs; ++i) {
    if (w.t[output][i] != 0.0) out += w.t[output][i] * Eigen::Map<const VectorX>(x + at[i], nq);
  }
}

void midpointState(const VariableLayout& layout, const double* x, int k, const MidpointWeights& w, VectorX& q,
                   VectorX& qd, VectorX& qdd) {
  midpointOutput(layout, x, k, w, MidpointWeights::kQ, q);
  midpointOutput(layout, x, k, w, MidpointWeights::kQd, qd);
  midpointOutput(layout, x, k, w, MidpointWeights::kQdd, qdd);
}

void evaluateKnotKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
                            KnotKinematics& out) {
  computeCentroidalDerivatives(model, out.data, q, qd);
  for (size_t e = 0; e < model.end_effectors.size(); ++e) {
    const int frame = model.end_effectors[e].frame;
    frameJacobian(model, out.data, frame, out.end_effector_jacobian[e]);
    frameQuaternionJacobian(model, out.data, frame, out.end_effector_quaternion_jacobian[e]);
    out.end_effector_quaternion[e] = frameQuaternion(out.data, frame);
  }
}

void evaluateKnotKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
                            const Eigen::Ref<const VectorX>& qdd, KnotKinematics& out) {
  evaluateKnotKinematics(model, q, qd, out);
  computeMomentumRate(model, out.data, q, qd, qdd, out.momentum_rate);
}

KnotEvaluator::KnotEvaluator(const Model& model, int knots, int threads, bool with_momentum_rate,
                             bool with_inverse_dynamics, bool with_midpoints)
    : model_(model),
      knots_(static_cast<size_t>(knots), KnotKinematics(model)),
      midpoints_(with_midpoints && knots > 1 ? static_cast<size_t>(knots - 1) : 0, MidpointKinematics(model)),
      with_momentum_rate_(with_momentum_rate),
      with_inverse_dynamics_(with_inverse_dynamics) {
  if (threads > 1 && knots > 1) {
    split_ = knots / 2;
    worker_ = std::thread([this] { workerLoop(); });
  }
}

KnotEvaluator::~KnotEvaluator() {
  if (worker_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true);
    }
    wake_.notify_one();
    worker_.join();
  }
}

void KnotEvaluator::evaluateRange(int begin, int end) {
  const VariableLayout& layout = *layout_;
  const int nq = layout.nq();
  for (int k = begin; k < end; ++k) {
    KnotKinematics& kk = knots_[static_cast<size_t>(k)];
    const Eigen::Map<const VectorX> q(x_ + layout.q(k), nq);
    const Eigen::Map<const VectorX> qd(x_ + layout.qd(k), nq);
    const Eigen::Map<const VectorX> qdd(x_ + layout.qdd(k), nq);
    if (with_momentum_rate_) {
      evaluateKnotKinematics(model_, q, qd, qdd, kk);
    } else {
      evaluateKnotKinematics(model_, q, qd, kk);
    }
    if (with_inverse_dynamics_) {
      rnea(model_, kk.inverse_dynamics.scratch, q, qd, qdd);
      kk.inverse_dynamics.q = q;
      kk.inverse_dynamics.tau = kk.inverse_dynamics.scratch.tau;
    }
    if (k > 0 && !midpoints_.empty()) {
      // Knot k's range also evaluates interval k's midpoint, so the two threads share them as the knots.
      MidpointKinematics& m = midpoints_[static_cast<size_t>(k - 1)];
      midpointState(layout, x_, k, MidpointWeights(dt_), m.q, m.qd, m.qdd);
      computeCentroidal(model_, m.data, m.q, m.qd);
      computeMomentumRate(model_, m.data, m.q, m.qd, m.qdd, m.momentum_rate);
    }
  }
}

void KnotEvaluator::evaluateDerivativesRange(int begin, int end) {
  const VariableLayout& layout = *layout_;
  const int nq = layout.nq();
  for (int k = begin; k < end; ++k) {
    computeInverseDynamicsDerivatives(
        model_, Eigen::Map<const VectorX>(x_ + layout.q(k), nq), Eigen::Map<const VectorX>(x_ + layout.qd(k), nq),
        Eigen::Map<const VectorX>(x_ + layout.qdd(k), nq), knots_[static_cast<size_t>(k)].inverse_dynamics);
  }
}

void KnotEvaluator::evaluateDerivatives(const VariableLayout& layout, const double* x) {
  if (!with_inverse_dynamics_ || (derivatives_current_ && x == x_)) return;
  layout_ = &layout;
  x_ = x;
  parallelFor([](void* self, int begin, int end,
                 int) { static_cast<KnotEvaluator*>(self)->evaluateDerivativesRange(begin, end); },
              this);
  derivatives_current_ = true;
}

void KnotEvaluator::evaluate(const VariableLayout& layout, const double* x) {
  layout_ = &layout;
  x_ = x;
  derivatives_current_ = false;
  parallelFor([](void* self, int begin, int end, int) { static_cast<KnotEvaluator*>(self)->evaluateRange(begin, end); },
              this);
}

void KnotEvaluator::parallelFor(RangeTask task, void* context) {
  const int n = static_cast<int>(knots_.size());
  if (!worker_.joinable()) {
    task(context, 0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    worker_busy_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_one();
  task(context, split_, n, 0);
  if (spinUntil([this] { return !worker_busy_.load(std::memory_order_acquire); })) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return !worker_busy_.load(); });
}

void KnotEvaluator::runTwo(void (*task)(void* context, int part), void* context) {
  if (!worker_.joinable()) {
    task(context, 0);
    task(context, 1);
    return;
  }
  struct Two {
    void (*task)(void*, int);
    void* context;
  } two{task, context};
  parallelFor([](void* c, int, int, int thread) { static_cast<Two*>(c)->task(static_cast<Two*>(c)->context, thread); },
              &two);
}

void KnotEvaluator::workerLoop() {
  int seen = 0;
  for (;;) {
    // A solve hands the worker work every few hundred microseconds (evaluations, each
    // factorization twice): waiting awake a little first spares it the wake-up from sleep, which
    // cost 20-50 us a hand-over on this machine.
    if (!spinUntil([&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
    }
    if (stop_.load()) return;
    seen = generation_.load(std::memory_order_acquire);
    task_(context_, 0, split_, 1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      worker_busy_.store(false, std::memory_order_release);
    }
    done_.notify_one();
  }
}

}  // namespace momentum
