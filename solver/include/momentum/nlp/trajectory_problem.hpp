#pragma once
// The trajectory optimization as a problem any NLP solver can take (OCS2's problem definition apart
// from its solvers): variables (variable_layout.hpp), the cost terms' sum (cost_sum.hpp), the
// constraint terms with their rows (constraint_set.hpp) and the Lagrangian Hessian
// (lagrangian_hessian.hpp), with bounds, scaling and the cold start. The derivative structure is
// fixed per horizon, so one instance is re-solved for task after task. Not thread-safe: one solve
// at a time (the knot evaluation splits itself across threads).
#include "momentum/nlp/constraint_set.hpp"
#include "momentum/nlp/cost_sum.hpp"
#include "momentum/nlp/lagrangian_hessian.hpp"

namespace momentum {

class TrajectoryProblem {
 public:
  TrajectoryProblem(const Model& model, int intervals, const Formulation& formulation, int threads);

  // Goals, weights, dt and the initial state; the horizon and discretization must match.
  void setProblem(const PlanningProblem& problem);
  // The cost whose Hessian the predictor step uses: that of the problem a warm start solved.
  void setPredictor(const PlanningProblem& solved);

  const Model& model() const { return model_; }
  const VariableLayout& layout() const { return layout_; }
  const PlanningProblem& problem() const { return problem_; }
  const ConstraintSet& constraints() const { return constraints_; }
  const CostSum& cost() const { return cost_; }
  int variables() const { return layout_.size(); }
  // CPU seconds of the knot evaluator's worker thread (the solving thread's are its own).
  double evaluatorWorkerCpuSeconds() { return evaluator_.workerCpuSeconds(); }
  // The knot evaluator's worker, idle between evaluations, lent to other work of the solve (our KKT
  // solver's factorizations): task(context, 0) here, task(context, 1) on the worker, at once.
  bool hasWorkerThread() const { return evaluator_.hasWorker(); }
  void runOnBothThreads(void (*task)(void* context, int part), void* context) { evaluator_.runTwo(task, context); }
  int rows() const { return constraints_.size(); }
  int jacobianNonZeros() const { return constraints_.nonZeros(); }
  int hessianNonZeros() const { return hessian_.nonZeros(); }

  // Variable bounds (limits, (21) the initial state, (22) balanced at the end: h = ḣ = 0 in the
  // paper's scheme, q̇ = q̈ = 0, which gives it for the robot, in the cubic one) and row bounds;
  // ±2e19 is unbounded.
  void bounds(double* x_lower, double* x_upper, double* g_lower, double* g_upper) const;
  // Variable and row scaling, and the objective's scale at the held-still start (the same for
  // cold and warm solves of a task).
  double scaling(double* x_scaling, double* g_scaling);
  // The initial state held still over the horizon, the contact carrying the weight.
  void heldStill(double* x) const;

  // The knots' kinematics at a new iterate; every evaluation below reads them.
  void evaluate(const double* x);
  double cost(const double* x);
  void costGradient(const double* x, double* grad);
  void constraintValues(const double* x, double* g) const;
  void jacobianStructure(int* rows, int* cols) const;
  void jacobianValues(const double* x, double* values);
  void hessianStructure(int* rows, int* cols) const { hessian_.structure(rows, cols); }
  // False if a term wrote outside the Hessian's sparsity.
  bool hessianValues(const double* x, double sigma, const double* lambda, bool predictor, double* values);

 private:
  const Model& model_;
  VariableLayout layout_;
  PlanningProblem problem_;
  KnotEvaluator evaluator_;
  ConstraintSet constraints_;
  LagrangianHessian hessian_;
  CostSum cost_, predictor_;
  CostSum::Data cost_data_;
  TypicalMagnitudes typical_;
  std::vector<double> zero_, scaling_x_, scaling_gradient_;
};

}  // namespace momentum
