#include "momentum/planner/planner.hpp"
#include "momentum/planner/plan_warnings.hpp"

#include <IpIpoptData.hpp>
#include <IpTimingStatistics.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "momentum/common/cpu_time.hpp"
#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "momentum/nlp/solution_shift.hpp"
#include "momentum/planner/plan_report.hpp"
#include "momentum/planner/task_validation.hpp"

namespace momentum {
namespace {

plan::Status statusOf(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return plan::OK;
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::Maximum_Iterations_Exceeded:
      return plan::TIMEOUT;
    case Ipopt::User_Requested_Stop:
      return plan::CANCELLED;
    case Ipopt::Infeasible_Problem_Detected:
      return plan::INFEASIBLE;
    default:
      return plan::INTERNAL_ERROR;
  }
}

const char* ipoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown";
}

// Debian's MUMPS (libmumps-seq 5.5) keeps module-level state: two Ipopt solves running at once in
// one process crash inside dmumps_load_mem_update. So MUMPS solves take turns, process-wide. Ours
// keeps all its state in Ipopt's arrays and needs no lock.
std::mutex& mumpsMutex() {
  static std::mutex mutex;
  return mutex;
}

// Ipopt loads libhsl.so (ours, linked into this binary) on the first solve that selects MA27 and
// keeps it in process-wide pointers; loading it here, once, keeps two first solves from racing.
extern "C" int LSL_loadHSL(const char* libname, char* msgbuf, int msglen);
void loadKktSolver() {
  static std::once_flag once;
  std::call_once(once, [] {
    char message[256] = {0};
    if (LSL_loadHSL(nullptr, message, sizeof message - 1) != 0) {
      throw std::runtime_error(std::string("Ipopt could not load our KKT solver (libhsl.so): ") + message);
    }
  });
}

// The barrier parameter re-plans start and stay at (Planner::makeSolvers).
constexpr double kReplanMu = 1e-8;

Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto options = app->Options();
  const char* print = std::getenv("MOMENTUM_IPOPT_PRINT_LEVEL");  // for diagnosing solves
  options->SetIntegerValue("print_level", print ? std::atoi(print) : 0);
  options->SetStringValue("sb", "yes");               // no banner
  options->SetStringValue("linear_solver", "mumps");  // per solve: Planner::solve
  // Ipopt sizes MA27's arrays at 5× what the analysis asks for; ours asks for exactly what it uses.
  options->SetNumericValue("ma27_liw_init_factor", 1.0);
  options->SetNumericValue("ma27_la_init_factor", 1.0);
  // Our own variable and row scaling (nlp/scaling.hpp): 18–30 iterations cold instead of 41–46.
  options->SetStringValue("nlp_scaling_method", "user-scaling");
  // QAMD ordering: about 35 % less time per iteration than MUMPS's automatic choice on these KKT systems.
  options->SetIntegerValue("mumps_pivot_order", 6);
  // The first Hessian regularization these solves need is 1 (warm) to 100 (cold); Ipopt's search
  // from 1e-4 up by 100× spent two extra factorizations per solve getting there.
  options->SetNumericValue("first_hessian_perturbation", 1.0);
  // One back-solve per step unless its residual says otherwise (Ipopt's default refines once
  // always): 25 % fewer back-solves, the same iterations.
  options->SetIntegerValue("min_refinement_steps", 0);
  options->SetNumericValue("residual_ratio_max", 1e-8);
  options->SetNumericValue("constr_viol_tol", 1e-9);
  // The plan is the iterate whose constraints Ipopt checked. By default Ipopt then moves variables
  // that sit within its 1e-8 bound relaxation back onto their bounds, after the last evaluation:
  // with a joint at its limit (reach_behind) that left h and A(q) q̇ 2.4e-8 apart at two knots.
  options->SetStringValue("honor_original_bounds", "no");
  options->SetNumericValue("acceptable_tol", 1e-4);
  options->SetNumericValue("acceptable_constr_viol_tol", 1e-6);
  options->SetNumericValue("max_cpu_time", 1e9);  // the budget is the NLP's own (setCpuBudget)
  return app;
}

}  // namespace

Planner::Planner(const Model& model, int threads) : base_model_(model), model_(model), threads_(threads) {
  makeSolvers();
}

void Planner::makeSolvers() {
  cold_ = {};
  cold_.app = makeApplication();
  cold_.app->Options()->SetStringValue("mu_strategy", "adaptive");
  cold_.app->Options()->SetNumericValue("mu_init", 0.1);
  cold_.app->Initialize();

  // Re-plans start at a previous solution, close to the new one: μ stays at 1e-8 (cold solves end
  // at 1e-9 to 1e-11; of 1e-7 to 1e-11, 1e-8 took the fewest iterations over bench --sweep). The
  // adaptive μ oracle costs two more back-solves per iteration; over the sweep it takes 39 / 54 / 25
  // iterations against monotone's 39 / 57 / 31, but each monotone iteration is cheaper.
  replan_ = {};
  replan_.app = makeApplication();
  auto options = replan_.app->Options();
  options->SetStringValue("mu_strategy", "monotone");
  options->SetNumericValue("mu_init", kReplanMu);
  options->SetStringValue("warm_start_init_point", "yes");
  options->SetNumericValue("warm_start_bound_push", 1e-6);
  options->SetNumericValue("warm_start_bound_frac", 1e-6);
  options->SetNumericValue("warm_start_slack_bound_push", 1e-6);
  options->SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  options->SetNumericValue("warm_start_mult_bound_push", 1e-6);
  // MUMPS's numerical matching (MC64) costs 15–20 ms of symbolic analysis, redone by Ipopt 3.11 on
  // every solve; the structural one costs 5 ms and makes each factorization about 2 ms slower, so it
  // pays for the 3–7 factorizations of a re-plan.
  options->SetIntegerValue("mumps_permuting_scaling", 1);
  replan_.app->Initialize();
}

void Planner::releaseSolverMemory() {
  // The applications hold the last solve's iterates and KKT factors; the NLP its derivative
  // buffers: all sized by the last horizon.
  nlp_ = nullptr;
  warm_.clear();
  makeSolvers();
}

const Planner::WarmStart* Planner::warmStartFor(const PlanningProblem& problem) const {
  for (const auto& w : warm_) {
    // Any step: the same knots over another horizon (a shrinking one) start from it resampled.
    if (w.family == problem.name && w.solution.valid) return &w;
  }
  return nullptr;
}

plan::Plan Planner::plan(const task::Task& task, const std::atomic<bool>* cancel, SolveProgress* progress) {
  auto validated = validateTask(base_model_, task);
  if (auto* reason = std::get_if<std::string>(&validated)) {
    plan::Plan out;
    out.set_task_name(task.name());
    out.mutable_statistics()->set_status(plan::INVALID_REQUEST);
    out.mutable_statistics()->set_message(*reason);
    return out;
  }
  plan::Plan out = plan(std::get<PlanningProblem>(validated), cancel, progress);
  *out.mutable_task() = task;
  out.set_start_time(task.start_time());
  return out;
}

Ipopt::ApplicationReturnStatus Planner::solve(Solver& solver, const PlanningProblem& problem, bool start_budget,
                                              std::string& error) {
  nlp_->resetCounters();
  auto options = solver.app->Options();
  options->SetStringValue("hessian_approximation",
                          problem.hessian == HessianMode::kLimitedMemory ? "limited-memory" : "exact");
  // Ipopt never lets μ fall below min(tol, compl_inf_tol) / (barrier_tol_factor + 1), tol / 11
  // here: at the task's 1e-6 a re-plan's μ of 1e-8 sat below that floor, and once its barrier
  // problem had converged Ipopt raised μ to 9.1e-8, which moved the iterate off again (base_goal's
  // warm re-plan: converged to 1.7e-8 at iteration 7, done at 11). Re-plans therefore meet ten
  // times μ (1e-7), where μ lies above the floor: 11 -> 9 iterations, over bench --sweep 202 -> 191.
  const double tol = &solver == &replan_ ? std::min(problem.tolerance, 10.0 * kReplanMu) : problem.tolerance;
  options->SetNumericValue("tol", tol);
  const bool mumps = problem.linear_solver == LinearSolver::kMumps;
  options->SetStringValue("linear_solver", mumps ? "mumps" : "ma27");
  options->SetIntegerValue("max_iter", problem.max_iterations);
  // The cubic scheme's rest at the end (q̇ = q̈ = 0 at the last knot) leaves the last knots' rows
  // nearly dependent: without a constant regularization of the constraint block base_goal stalled
  // at 1e-2 infeasibility (200+ iterations, converging or not with the pivot tolerance and the
  // momentum rate's difference step); with it 44-51 iterations. The paper's scheme does not need it.
  options->SetStringValue("perturb_always_cd",
                          fullModelMomentumAtKnots(problem.formulation.discretization) ? "yes" : "no");
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  try {
    // Re-optimizing the same TNLP keeps Ipopt's problem structure (Ipopt 3.11 still redoes MUMPS's
    // symbolic analysis on every solve).
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(GetRawPtr(nlp_));
    std::unique_lock<std::mutex> mumps_turn(mumpsMutex(), std::defer_lock);
    if (mumps) {
      mumps_turn.lock();
    } else {
      loadKktSolver();
    }
    // From here: waiting for MUMPS's turn costs no budget. A cold solve after a failed re-plan
    // gets what is left of the re-plan's.
    if (start_budget) nlp_->setCpuBudget(problem.time_budget);
    // Our KKT solver factorizes the two halves of the horizon at once on the knot evaluator's
    // worker, which is idle while Ipopt factorizes.
    linear_solver::ForkJoin fork_join;
    if (nlp_->problem().hasWorkerThread()) {
      fork_join.owner = &nlp_->problem();
      fork_join.run = [](void* owner, linear_solver::ForkJoin::Task task, void* context) {
        static_cast<TrajectoryProblem*>(owner)->runOnBothThreads(task, context);
      };
    }
    const linear_solver::KktLayoutHint layout(nlp_->constraintRows(), fork_join);
    status = solver.solved_nlp ? solver.app->ReOptimizeTNLP(tnlp) : solver.app->OptimizeTNLP(tnlp);
    solver.solved_nlp = true;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown exception in the solver";
  }
  return status;
}

plan::Plan Planner::plan(const PlanningProblem& problem, const std::atomic<bool>* cancel, SolveProgress* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The job's own CPU time: this thread's, and the knot evaluator worker's while it solves.
  const double thread_cpu_start = threadCpuSeconds();
  // Another horizon or formulation: other variables, so no warm start either. Other mass changes:
  // the same variables on another model.
  const bool same_variables = !Ipopt::IsNull(nlp_) && nlp_->layout().knots() == problem.knots() &&
                              nlp_->problem().constraints().formulation() == problem.formulation;
  const bool new_model = problem.mass_changes != mass_changes_;
  if (new_model) {
    nlp_ = nullptr;  // it refers to model_
    model_ = base_model_;
    for (const auto& change : problem.mass_changes) applyMassChange(model_, change);
    mass_changes_ = problem.mass_changes;
  }
  if (!same_variables || new_model) {
    nlp_ = new IpoptAdapter(model_, problem.intervals, problem.formulation, threads_);
    if (!same_variables) warm_.clear();
    cold_.solved_nlp = replan_.solved_nlp = false;
  }
  const double worker_cpu_start = nlp_->problem().evaluatorWorkerCpuSeconds();
  const WarmStart* previous = problem.warm_start ? warmStartFor(problem) : nullptr;
  bool warm = previous != nullptr;
  nlp_->setProblem(problem);
  if (warm && (problem.warm_start_shift > 0.0 || previous->dt != problem.dt)) {
    // Knot k of this problem is at time shift + k dt of the previous one's.
    NlpSolution advanced = previous->solution;
    resampleSolution(nlp_->layout(), nlp_->problem().constraints().rows(), problem.warm_start_shift / previous->dt,
                     problem.dt / previous->dt, advanced);
    nlp_->setWarmStart(advanced, previous->problem);
  } else if (warm) {
    nlp_->setWarmStart(previous->solution, previous->problem);
  } else {
    nlp_->setColdStart();
  }
  nlp_->setCancelFlag(cancel);
  nlp_->setProgress(progress);

  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string error;
  Solver* solver = warm ? &replan_ : &cold_;
  std::string fallback;
  {
    status = solve(*solver, problem, /*start_budget=*/true, error);
    // Not for a cancel, a used-up budget or iteration cap: those would end a cold solve too.
    const bool failed =
        !error.empty() || statusOf(status) == plan::INFEASIBLE || statusOf(status) == plan::INTERNAL_ERROR;
    if (warm && failed) {
      // A re-plan that fails from the previous solution gets a cold solve in what is left of its budget.
      fallback = "re-plan from the previous solution ended " +
                 (error.empty() ? std::string(ipoptStatusName(status)) : error) + "; solved cold: ";
      error.clear();
      warm = false;
      solver = &cold_;
      nlp_->setColdStart();
      status = solve(*solver, problem, /*start_budget=*/false, error);
    }
  }

  plan::Plan out;
  auto* stats = out.mutable_statistics();
  const NlpSolution& solution = nlp_->solution();
  if (solution.valid && error.empty()) {
    fillPlan(model_, problem, nlp_->layout(), solution.x.data(), &out);
    // Newest last; the least recently solved family goes first when there are too many.
    for (auto it = warm_.begin(); it != warm_.end(); ++it) {
      if (it->family == problem.name) {
        warm_.erase(it);
        break;
      }
    }
    warm_.push_back({problem.name, problem.dt, problem, solution});
    if (warm_.size() > kWarmFamilies) warm_.erase(warm_.begin());
  } else {
    out.set_task_name(problem.name);
  }
  plan::Status final_status = error.empty() ? statusOf(status) : plan::INTERNAL_ERROR;
  if (status == Ipopt::User_Requested_Stop && nlp_->ranOutOfTime()) final_status = plan::TIMEOUT;
  stats->set_status(final_status);
  stats->set_ipopt_status(ipoptStatusName(status));
  std::string detail;
  if (final_status == plan::INFEASIBLE && solution.valid) {
    // What could not be met, for the one who reads the status: the row of the largest violation.
    std::ostringstream worst;
    worst << "; largest violation " << std::setprecision(3) << nlp_->constraintViolation() << " in "
          << nlp_->worstViolation();
    detail += worst.str();
  }
  stats->set_message(fallback +
                     (!error.empty() ? error
                      : final_status == plan::TIMEOUT && nlp_->ranOutOfTime()
                          ? "CPU-time budget of " + std::to_string(problem.time_budget) + " s used up"
                          : ipoptStatusName(status)) +
                     detail);
  stats->set_iterations(nlp_->iterations());
  stats->set_wall_time(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  stats->set_cpu_time(threadCpuSeconds() - thread_cpu_start + nlp_->problem().evaluatorWorkerCpuSeconds() -
                      worker_cpu_start);
  stats->set_objective(solution.objective);
  stats->set_constraint_violation(nlp_->constraintViolation());
  stats->set_function_evaluation_time(nlp_->evaluationSeconds());
  stats->set_hessian_evaluation_time(nlp_->hessianSeconds());
  stats->set_solver_time(std::max(0.0, stats->wall_time() - nlp_->evaluationSeconds()));
  if (solver->solved_nlp && Ipopt::IsValid(solver->app->IpoptDataObject())) {
    stats->set_linear_solver_time(
        solver->app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalWallclockTime());
  }
  stats->set_warm_started(warm);
  stats->set_hessian(problem.hessian == HessianMode::kLimitedMemory ? "limited-memory"
                     : problem.hessian == HessianMode::kGaussNewton ? "gauss-newton"
                                                                    : "exact");
  for (auto& w : planWarnings(problem, out)) out.add_warnings(std::move(w));
  return out;
}

}  // namespace momentum
