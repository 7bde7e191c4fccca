#pragma once
// Ipopt's view of a TrajectoryProblem (Crocoddyl's Ipopt interface adapts a shooting problem the
// same way): it knows no cost or constraint term, only the problem's vectors and sparse matrices.
// It also holds what belongs to one solve run: the starting point (cold, or a previous solution
// with its multipliers), the predictor Hessian's turn, the CPU budget, cancel and progress, the
// evaluation time, and the solution Ipopt hands back.
#include <IpTNLP.hpp>

#include <atomic>
#include <ctime>
#include <string>
#include <vector>

#include "momentum/common/cpu_time.hpp"
#include "momentum/nlp/solve_progress.hpp"
#include "momentum/nlp/trajectory_problem.hpp"

namespace momentum {

struct NlpSolution {
  std::vector<double> x, z_lower, z_upper, lambda;
  double objective = 0.0;
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
  bool valid = false;
};

class IpoptAdapter : public Ipopt::TNLP {
 public:
  IpoptAdapter(const Model& model, int intervals, const Formulation& formulation, int threads);

  TrajectoryProblem& problem() { return problem_; }
  const TrajectoryProblem& problem() const { return problem_; }
  const VariableLayout& layout() const { return problem_.layout(); }
  // Sets goals, weights, dt and the initial state; the horizon must match.
  void setProblem(const PlanningProblem& problem) { problem_.setProblem(problem); }
  // The starting point of the next solve: cold (the initial state held still), or a previous
  // solution of `solved` with its multipliers, knot for knot. Not shifted in time when the initial
  // state has moved along that solution: on the paper's experiments re-planned 0.1–3 s along,
  // unshifted starts took fewer iterations in 14 of 21 cases and base_goal shifted 2–3.3× as many
  // (the horizon keeps its length, so the new plan arrives at its end, as the old one did). Then
  // the starting point is a KKT point of `solved`, and the predictor Hessian applies to any change:
  // a warm solve's first Hessian is the one of the problem its starting point solved. There it is
  // positive definite on the constraints' null space (a strict local minimum), while the new goals'
  // own makes the KKT matrix's inertia wrong even for a 1 cm goal move; with it, the first step is
  // the first-order (tangent) predictor of the solution's change, taken without regularization.
  // Call after setProblem.
  void setColdStart();
  void setWarmStart(const NlpSolution& previous, const PlanningProblem& solved);
  void setCancelFlag(const std::atomic<bool>* cancel) { cancel_ = cancel; }
  // Where each iteration is reported (nullptr: nowhere).
  void setProgress(SolveProgress* progress) { progress_ = progress; }
  // The solve stops (TIMEOUT) once it has used `seconds` of process CPU time from now. Ipopt 3.11's
  // own max_cpu_time counts from the first solve of an application, so re-solves would expire.
  void setCpuBudget(double seconds);
  bool ranOutOfTime() const { return out_of_time_; }

  const NlpSolution& solution() const { return solution_; }
  double evaluationSeconds() const { return evaluation_seconds_; }
  double hessianSeconds() const { return hessian_seconds_; }  // of evaluationSeconds, in eval_h
  int iterations() const { return iterations_; }
  // CPU seconds this NLP's solves have used: the calling thread's and the knot evaluator worker's,
  // not the process's (a daemon's workers solve at once).
  double jobCpuSeconds() { return threadCpuSeconds() + problem_.evaluatorWorkerCpuSeconds(); }
  // Rows of g: the multiplier rows that end Ipopt's KKT matrix (the hint our KKT solver orders by).
  int constraintRows() const { return problem_.rows(); }
  double constraintViolation() const { return violation_; }
  // Where the last solution's largest violation is: "<constraint> row r at knot k" (or "on interval
  // k"), or "a variable bound"; "" when nothing is violated.
  std::string worstViolation() const;
  void resetCounters() {
    evaluation_seconds_ = 0.0;
    hessian_seconds_ = 0.0;
    iterations_ = 0;
  }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n, Ipopt::Number* x_scaling,
                              bool& use_g_scaling, Ipopt::Index m, Ipopt::Number* g_scaling) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  void update(const double* x, bool new_x);

  TrajectoryProblem problem_;
  bool predictor_pending_ = false;
  std::vector<double> start_x_, start_z_lower_, start_z_upper_, start_lambda_;
  bool start_has_multipliers_ = false;
  NlpSolution solution_;
  const std::atomic<bool>* cancel_ = nullptr;
  SolveProgress* progress_ = nullptr;
  double cpu_start_ = 0.0;  // jobCpuSeconds() at setCpuBudget
  double cpu_budget_ = 0.0;
  bool out_of_time_ = false;
  double evaluation_seconds_ = 0.0;
  double hessian_seconds_ = 0.0;
  int iterations_ = 0;
  double violation_ = 0.0;
  int worst_row_ = -1;  // of g, at the largest violation (-1: a variable bound, or none)
};

}  // namespace momentum
