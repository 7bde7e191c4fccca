#include "momentum/nlp/trajectory_nlp.hpp"

#include <algorithm>
#include <cmath>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/kinematics.hpp"

namespace momentum {
namespace {

constexpr double kIpoptInfinity = 2e19;

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

TrajectoryNlp::TrajectoryNlp(const Model& model, int intervals, int threads)
    : model_(model),
      layout_(model.nq(), intervals + 1),
      evaluator_(model, intervals + 1, threads),
      cost_(model, layout_, PlanningProblem{}),
      predictor_cost_(model, layout_, PlanningProblem{}),
      constraints_(model, layout_),
      hessian_work_(2, HessianWorkspace(model)),
      typical_(model) {
  buildHessianPattern();
  start_x_.assign(static_cast<size_t>(layout_.size()), 0.0);
  scaling_x_.assign(static_cast<size_t>(layout_.size()), 0.0);
  scaling_gradient_.assign(static_cast<size_t>(layout_.size()), 0.0);
  start_z_lower_.assign(static_cast<size_t>(layout_.size()), 0.0);
  start_z_upper_.assign(static_cast<size_t>(layout_.size()), 0.0);
  start_lambda_.assign(static_cast<size_t>(constraints_.size()), 0.0);
}

TrajectoryNlp::HessianWorkspace::HessianWorkspace(const Model& model)
    : kinematics(model),
      q(VectorX::Zero(model.nq())),
      plus(static_cast<size_t>(2 * model.nq()), 0.0),
      at_x(static_cast<size_t>(2 * model.nq()), 0.0),
      hessian(MatrixX::Zero(2 * model.nq(), model.nq())) {}

void TrajectoryNlp::buildHessianPattern() {
  // The same pattern in every knot (the collocation rows are linear, so knots do not couple):
  // all pairs of q (end-effector terms), the diagonals of q̈ and ḣ, the COM-over-contact block and
  // the contact-moment and friction entries.
  const int n = layout_.perKnot();
  hessian_slot_.assign(static_cast<size_t>(n * n), -1);
  auto add = [&](int i, int j) {
    if (i < j) std::swap(i, j);
    int& slot = hessian_slot_[static_cast<size_t>(i * n + j)];
    if (slot < 0) {
      slot = hessian_per_knot_++;
      hessian_rows_.push_back(i);
      hessian_cols_.push_back(j);
    }
  };
  const int q = layout_.q(0), qdd = layout_.qdd(0), r = layout_.com(0), f = layout_.force(0),
            hd = layout_.momentumRate(0);
  for (int i = 0; i < layout_.nq(); ++i) {
    for (int j = 0; j <= i; ++j) add(q + i, q + j);
    for (int j = 0; j < layout_.nq(); ++j) add(layout_.qd(0) + i, q + j);  // d²(A(q) q̇)/dq̇ dq
    add(qdd + i, qdd + i);
  }
  for (int i = 0; i < 6; ++i) add(hd + i, hd + i);
  const int com_block[] = {r, r + 1, q + kBallX, q + kBallY};
  for (int a : com_block) {
    for (int b : com_block) add(a, b);
  }
  for (int j = 0; j < 3; ++j) {
    add(f + j, q + kBallX);
    add(f + j, q + kBallY);
    for (int i = 0; i < 3; ++i) add(f + j, r + i);
    add(f + j, f + j);
  }
}

void TrajectoryNlp::setProblem(const PlanningProblem& problem) {
  problem_ = problem;
  cost_.setProblem(problem);
  constraints_.setProblem(problem);
  for (auto& work : hessian_work_) work.residuals = cost_.residuals();
}

void TrajectoryNlp::setCpuBudget(double seconds) {
  cpu_start_ = std::clock();
  cpu_budget_ = seconds;
  out_of_time_ = false;
}

void TrajectoryNlp::heldStill(double* x) const {
  Data data(model_);
  computeCentroidal(model_, data, problem_.q0, problem_.qd0);
  const int nq = layout_.nq();
  for (int k = 0; k < layout_.knots(); ++k) {
    double* xk = x + layout_.knot(k);
    std::fill(xk, xk + layout_.perKnot(), 0.0);
    Eigen::Map<VectorX>(x + layout_.q(k), nq) = problem_.q0;
    Eigen::Map<Vector3>(x + layout_.com(k)) = data.com;
    x[layout_.force(k) + 2] = model_.total_mass * model_.gravity;
  }
  Eigen::Map<VectorX>(x + layout_.qd(0), nq) = problem_.qd0;
  Eigen::Map<VectorX>(x + layout_.qdd(0), nq) = problem_.qdd0;
  Eigen::Map<Vector3>(x + layout_.comVelocity(0)) = data.momentum.head<3>() / model_.total_mass;
  Eigen::Map<Vector6>(x + layout_.momentum(0)) = data.momentum;
}

void TrajectoryNlp::setColdStart() {
  heldStill(start_x_.data());
  start_has_multipliers_ = false;
  predictor_pending_ = false;
}

void TrajectoryNlp::setWarmStart(const NlpSolution& previous, const PlanningProblem& solved) {
  predictor_cost_.setProblem(solved);
  for (auto& work : hessian_work_) work.predictor_residuals = predictor_cost_.residuals();
  predictor_pending_ = true;
  start_x_ = previous.x;
  start_z_lower_ = previous.z_lower;
  start_z_upper_ = previous.z_upper;
  start_lambda_ = previous.lambda;
  start_has_multipliers_ = true;
}

bool TrajectoryNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                 IndexStyleEnum& index_style) {
  n = layout_.size();
  m = constraints_.size();
  nnz_jac_g = constraints_.nonZeros();
  nnz_h_lag = hessian_per_knot_ * layout_.knots();
  index_style = C_STYLE;
  return true;
}

bool TrajectoryNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                                    Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const int nq = layout_.nq();
  const Limits& lim = model_.limits;
  std::fill(x_l, x_l + layout_.size(), -kIpoptInfinity);
  std::fill(x_u, x_u + layout_.size(), kIpoptInfinity);
  for (int k = 0; k < layout_.knots(); ++k) {
    for (int j = 0; j < nq; ++j) {
      x_l[layout_.q(k) + j] = finiteOr(lim.q_lower[j], -kIpoptInfinity);
      x_u[layout_.q(k) + j] = finiteOr(lim.q_upper[j], kIpoptInfinity);
      x_l[layout_.qd(k) + j] = finiteOr(-lim.qd_max[j], -kIpoptInfinity);
      x_u[layout_.qd(k) + j] = finiteOr(lim.qd_max[j], kIpoptInfinity);
      x_l[layout_.qdd(k) + j] = finiteOr(-lim.qdd_max[j], -kIpoptInfinity);
      x_u[layout_.qdd(k) + j] = finiteOr(lim.qdd_max[j], kIpoptInfinity);
    }
    x_l[layout_.force(k) + 2] = 0.0;  // unilateral contact
  }
  // (21) initial state, including the COM velocity it implies.
  Data data(model_);
  computeCentroidal(model_, data, problem_.q0, problem_.qd0);
  for (int j = 0; j < nq; ++j) {
    x_l[layout_.q(0) + j] = x_u[layout_.q(0) + j] = problem_.q0[j];
    x_l[layout_.qd(0) + j] = x_u[layout_.qd(0) + j] = problem_.qd0[j];
    x_l[layout_.qdd(0) + j] = x_u[layout_.qdd(0) + j] = problem_.qdd0[j];
  }
  for (int j = 0; j < 3; ++j) {
    x_l[layout_.comVelocity(0) + j] = x_u[layout_.comVelocity(0) + j] = data.momentum[j] / model_.total_mass;
  }
  // (22) balanced at the end.
  const int last = layout_.knots() - 1;
  for (int j = 0; j < 6; ++j) {
    x_l[layout_.momentum(last) + j] = x_u[layout_.momentum(last) + j] = 0.0;
    x_l[layout_.momentumRate(last) + j] = x_u[layout_.momentumRate(last) + j] = 0.0;
  }
  constraints_.bounds(g_l, g_u);
  return true;
}

bool TrajectoryNlp::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                                           Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index,
                                           Ipopt::Number* g_scaling) {
  use_x_scaling = true;
  use_g_scaling = true;
  variableScaling(typical_, layout_, x_scaling);
  constraints_.rowScaling(typical_, g_scaling);
  // At the held-still start whether the solve is cold or warm: the objective's scale follows the
  // task, and a warm start's multipliers keep the scale they were computed in.
  heldStill(scaling_x_.data());
  evaluator_.evaluate(layout_, scaling_x_.data());
  cost_.gradient(scaling_x_.data(), evaluator_, scaling_gradient_.data());
  obj_scaling = objectiveScaling(scaling_gradient_.data(), x_scaling, n);
  return true;
}

bool TrajectoryNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                                       Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) std::copy_n(start_x_.begin(), n, x);
  if (init_z) {
    if (!start_has_multipliers_) return false;
    std::copy_n(start_z_lower_.begin(), n, z_L);
    std::copy_n(start_z_upper_.begin(), n, z_U);
  }
  if (init_lambda) {
    if (start_has_multipliers_) {
      std::copy_n(start_lambda_.begin(), m, lambda);
    } else {
      std::fill(lambda, lambda + m, 0.0);
    }
  }
  return true;
}

void TrajectoryNlp::update(const double* x, bool new_x) {
  if (new_x) evaluator_.evaluate(layout_, x);
}

bool TrajectoryNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  obj_value = cost_.value(x, evaluator_);
  return std::isfinite(obj_value);
}

bool TrajectoryNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  cost_.gradient(x, evaluator_, grad_f);
  return true;
}

bool TrajectoryNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Number* g) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  constraints_.values(x, evaluator_, g);
  return true;
}

bool TrajectoryNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Index,
                               Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  Stopwatch watch(evaluation_seconds_);
  if (values == nullptr) {
    constraints_.jacobianStructure(iRow, jCol);
    return true;
  }
  update(x, new_x);
  constraints_.jacobianValues(x, evaluator_, values);
  return true;
}

bool TrajectoryNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index,
                           const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                           Ipopt::Number* values) {
  Stopwatch watch(evaluation_seconds_);
  if (values == nullptr) {
    for (int k = 0; k < layout_.knots(); ++k) {
      const int base = layout_.knot(k);
      for (int s = 0; s < hessian_per_knot_; ++s) {
        iRow[k * hessian_per_knot_ + s] = base + hessian_rows_[static_cast<size_t>(s)];
        jCol[k * hessian_per_knot_ + s] = base + hessian_cols_[static_cast<size_t>(s)];
      }
    }
    return true;
  }
  update(x, new_x);
  h_cost_ = predictor_pending_ ? &predictor_cost_ : &cost_;
  predictor_pending_ = false;
  h_x_ = x;
  h_lambda_ = lambda;
  h_obj_factor_ = obj_factor;
  h_values_ = values;
  evaluator_.parallelFor([](void* self, int begin, int end,
                            int thread) { static_cast<TrajectoryNlp*>(self)->hessianBlocks(begin, end, thread); },
                         this);
  return true;
}

void TrajectoryNlp::hessianBlocks(int begin, int end, int thread) {
  const bool exact = problem_.hessian == HessianMode::kExact;
  for (int k = begin; k < end; ++k) {
    double* block = h_values_ + k * hessian_per_knot_;
    std::fill(block, block + hessian_per_knot_, 0.0);
    const int base = layout_.knot(k);
    HessianWorkspace& work = hessian_work_[static_cast<size_t>(thread)];
    h_cost_->addGaussNewton(h_x_, evaluator_, k, h_obj_factor_, !exact, hessianResiduals(work),
                            [&](int i, int j, double v) { block[hessianSlot(i, j)] += v; });
    if (h_lambda_ == nullptr) continue;
    if (exact) addKinematicHessian(k, work, block);
    constraints_.addHessian(h_x_, h_lambda_, k, [&](int i, int j, double v) {
      block[hessianSlot(std::max(i, j) - base, std::min(i, j) - base)] += v;
    });
  }
}

void TrajectoryNlp::kinematicGradient(int k, const KnotKinematics& kk, HessianWorkspace& work, double* grad) {
  // ∇ over (q, q̇) of −λ_kᵀ A_k(q) q̇ − λ_rᵀ com(q) + σ · end-effector cost (rows (11) angular, (17)).
  const int nq = layout_.nq();
  const double* lk = h_lambda_ + constraints_.knotRow(k) + 12;
  const double* lr = h_lambda_ + constraints_.knotRow(k) + 15;
  for (int j = 0; j < nq; ++j) {
    double gq = 0.0, gqd = 0.0;
    for (int i = 0; i < 3; ++i) {
      gq -= lk[i] * kk.data.momentum_dq(3 + i, j) + lr[i] * kk.data.com_jacobian(i, j);
      gqd -= lk[i] * kk.data.centroidal_matrix(3 + i, j);
    }
    grad[j] = gq;
    grad[nq + j] = gqd;
  }
  h_cost_->addKinematicGradient(kk, k, h_obj_factor_, grad, hessianResiduals(work));
}

void TrajectoryNlp::addKinematicHessian(int k, HessianWorkspace& work, double* block) {
  // Forward differences along each q_j of the analytic gradient, from the knot's kinematics at x
  // (already evaluated): half the kinematics evaluations of central differences, the same
  // iteration counts on the paper's experiments. The gradient is linear in q̇, so the q̇-q̇ block is
  // zero and one sweep over q gives the q-q and q̇-q blocks.
  const int nq = layout_.nq();
  constexpr double kStep = 1e-7;  // about √ε for joint angles of order one
  const Eigen::Map<const VectorX> qd(h_x_ + layout_.qd(k), nq);
  work.q = Eigen::Map<const VectorX>(h_x_ + layout_.q(k), nq);
  kinematicGradient(k, evaluator_.knot(k), work, work.at_x.data());
  for (int j = 0; j < nq; ++j) {
    const double q0 = work.q[j];
    work.q[j] = q0 + kStep;
    evaluateKnotKinematics(model_, work.q, qd, work.kinematics);
    kinematicGradient(k, work.kinematics, work, work.plus.data());
    work.q[j] = q0;
    for (int i = 0; i < 2 * nq; ++i) {
      work.hessian(i, j) = (work.plus[static_cast<size_t>(i)] - work.at_x[static_cast<size_t>(i)]) / kStep;
    }
  }
  const int q_local = layout_.q(0), qd_local = layout_.qd(0);
  for (int i = 0; i < nq; ++i) {
    for (int j = 0; j <= i; ++j) {
      block[hessianSlot(q_local + i, q_local + j)] += 0.5 * (work.hessian(i, j) + work.hessian(j, i));
    }
    for (int j = 0; j < nq; ++j) block[hessianSlot(qd_local + i, q_local + j)] += work.hessian(nq + i, j);
  }
}

bool TrajectoryNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value,
                                          Ipopt::Number inf_pr, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                          Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                          const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (progress_ != nullptr) {
    progress_->objective.store(obj_value, std::memory_order_relaxed);
    progress_->infeasibility.store(inf_pr, std::memory_order_relaxed);
    progress_->iteration.store(iter, std::memory_order_release);
  }
  if (static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC > cpu_budget_) {
    out_of_time_ = true;
    return false;
  }
  return cancel_ == nullptr || !cancel_->load(std::memory_order_relaxed);
}

void TrajectoryNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                      const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                      const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                                      const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solution_.x.assign(x, x + n);
  solution_.z_lower.assign(z_L, z_L + n);
  solution_.z_upper.assign(z_U, z_U + n);
  solution_.lambda.assign(lambda, lambda + m);
  solution_.objective = obj_value;
  solution_.status = status;
  solution_.valid = true;
  std::vector<double> g_l(static_cast<size_t>(m)), g_u(static_cast<size_t>(m)), x_l(static_cast<size_t>(n)),
      x_u(static_cast<size_t>(n));
  get_bounds_info(n, x_l.data(), x_u.data(), m, g_l.data(), g_u.data());
  violation_ = 0.0;
  for (int i = 0; i < m; ++i) {
    violation_ = std::max({violation_, g_l[static_cast<size_t>(i)] - g[i], g[i] - g_u[static_cast<size_t>(i)]});
  }
  for (int i = 0; i < n; ++i) {
    violation_ = std::max({violation_, x_l[static_cast<size_t>(i)] - x[i], x[i] - x_u[static_cast<size_t>(i)]});
  }
}

}  // namespace momentum
