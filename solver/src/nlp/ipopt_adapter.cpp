#include "momentum/nlp/ipopt_adapter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace momentum {
namespace {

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

IpoptAdapter::IpoptAdapter(const Model& model, int intervals, const Formulation& formulation, int threads)
    : problem_(model, intervals, formulation, threads) {
  const auto n = static_cast<size_t>(problem_.variables());
  start_x_.assign(n, 0.0);
  start_z_lower_.assign(n, 0.0);
  start_z_upper_.assign(n, 0.0);
  start_lambda_.assign(static_cast<size_t>(problem_.rows()), 0.0);
}

void IpoptAdapter::setCpuBudget(double seconds) {
  cpu_start_ = jobCpuSeconds();
  cpu_budget_ = seconds;
  out_of_time_ = false;
}

void IpoptAdapter::setColdStart() {
  problem_.heldStill(start_x_.data());
  start_has_multipliers_ = false;
  predictor_pending_ = false;
}

void IpoptAdapter::setWarmStart(const NlpSolution& previous, const PlanningProblem& solved) {
  problem_.setPredictor(solved);
  predictor_pending_ = true;
  start_x_ = previous.x;
  start_z_lower_ = previous.z_lower;
  start_z_upper_ = previous.z_upper;
  start_lambda_ = previous.lambda;
  start_has_multipliers_ = true;
}

bool IpoptAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = problem_.variables();
  m = problem_.rows();
  nnz_jac_g = problem_.jacobianNonZeros();
  nnz_h_lag = problem_.hessianNonZeros();
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                                   Ipopt::Number* g_l, Ipopt::Number* g_u) {
  problem_.bounds(x_l, x_u, g_l, g_u);
  return true;
}

bool IpoptAdapter::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index,
                                          Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index,
                                          Ipopt::Number* g_scaling) {
  use_x_scaling = true;
  use_g_scaling = true;
  obj_scaling = problem_.scaling(x_scaling, g_scaling);
  return true;
}

bool IpoptAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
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

void IpoptAdapter::update(const double* x, bool new_x) {
  if (new_x) problem_.evaluate(x);
}

bool IpoptAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  obj_value = problem_.cost(x);
  return std::isfinite(obj_value);
}

bool IpoptAdapter::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  problem_.costGradient(x, grad_f);
  return true;
}

bool IpoptAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Number* g) {
  Stopwatch watch(evaluation_seconds_);
  update(x, new_x);
  problem_.constraintValues(x, g);
  return true;
}

bool IpoptAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Index,
                              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  Stopwatch watch(evaluation_seconds_);
  if (values == nullptr) {
    problem_.jacobianStructure(iRow, jCol);
    return true;
  }
  update(x, new_x);
  problem_.jacobianValues(x, values);
  return true;
}

bool IpoptAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index,
                          const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                          Ipopt::Number* values) {
  Stopwatch watch(evaluation_seconds_);
  Stopwatch hessian_watch(hessian_seconds_);
  if (values == nullptr) {
    problem_.hessianStructure(iRow, jCol);
    return true;
  }
  update(x, new_x);
  const bool predictor = predictor_pending_;
  predictor_pending_ = false;
  return problem_.hessianValues(x, obj_factor, lambda, predictor, values);
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value,
                                         Ipopt::Number inf_pr, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                         Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (progress_ != nullptr) {
    progress_->objective.store(obj_value, std::memory_order_relaxed);
    progress_->infeasibility.store(inf_pr, std::memory_order_relaxed);
    progress_->iteration.store(iter, std::memory_order_release);
  }
  // A cancel first: a requester that cancelled is answered CANCELLED even when the budget ran out
  // meanwhile (a 1,000-knot job under ASan used its 8 s in setting up, and answered TIMEOUT).
  if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) return false;
  if (jobCpuSeconds() - cpu_start_ > cpu_budget_) {
    out_of_time_ = true;
    return false;
  }
  return true;
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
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
  problem_.bounds(x_l.data(), x_u.data(), g_l.data(), g_u.data());
  violation_ = 0.0;
  worst_row_ = -1;
  for (int i = 0; i < m; ++i) {
    const double v = std::max(g_l[static_cast<size_t>(i)] - g[i], g[i] - g_u[static_cast<size_t>(i)]);
    if (v > violation_) {
      violation_ = v;
      worst_row_ = i;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double v = std::max(x_l[static_cast<size_t>(i)] - x[i], x[i] - x_u[static_cast<size_t>(i)]);
    if (v > violation_) {
      violation_ = v;
      worst_row_ = -1;
    }
  }
}

std::string IpoptAdapter::worstViolation() const {
  if (!(violation_ > 0.0)) return "";
  std::string where = "a variable bound";
  problem_.constraints().forEachBlock([&](const ConstraintTerm& term, int k, int first) {
    if (worst_row_ < first || worst_row_ >= first + term.rows()) return;
    where = std::string(term.name()) + " row " + std::to_string(worst_row_ - first) +
            (term.perInterval() ? " on interval " : " at knot ") + std::to_string(k);
  });
  return where;
}

}  // namespace momentum
