#pragma once
// Plans whole-body trajectories for one model. A Planner keeps its Ipopt applications, the NLP
// (with its derivative structure) for the last horizon and the last primal-dual solution, so a
// new task with the same horizon starts warm. One Planner per thread.
#include <IpIpoptApplication.hpp>

#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "momentum/model/model.hpp"
#include "momentum/nlp/ipopt_adapter.hpp"
#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"

namespace momentum {

class Planner {
 public:
  // threads: knot evaluation threads (1 or 2 pay on this class of machine).
  explicit Planner(const Model& model, int threads = 2);

  // Never throws for a bad task or a solver failure: the plan's statistics carry the status.
  // cancel: checked once per iteration; progress: written once per iteration.
  plan::Plan plan(const task::Task& task, const std::atomic<bool>* cancel = nullptr, SolveProgress* progress = nullptr);
  plan::Plan plan(const PlanningProblem& problem, const std::atomic<bool>* cancel = nullptr,
                  SolveProgress* progress = nullptr);

  // Frees what the last solve holds (its NLP, Ipopt's iterates and factors, the warm starts):
  // after a job far larger than the usual, so that a long-lived process does not keep its memory.
  // The next solve starts cold.
  void releaseSolverMemory();

  // The model without any task's mass changes.
  const Model& model() const { return base_model_; }

 private:
  // The last solution per goal family (task name), newest last; a few families stay warm at once.
  // A different family's solution is a worse start than a cold one.
  struct WarmStart {
    std::string family;
    double dt = 0.0;
    PlanningProblem problem;  // the problem `solution` solved
    NlpSolution solution;
  };
  // One Ipopt application with its options; Ipopt builds its algorithm (the μ strategy among it)
  // at an application's first solve, so cold solves and re-plans each keep their own.
  struct Solver {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    bool solved_nlp = false;  // has solved the current nlp_ once
  };

  void makeSolvers();  // cold_ and replan_, new
  // The last solution of the problem's goal family (its task name), or nullptr.
  const WarmStart* warmStartFor(const PlanningProblem& problem) const;
  // One Ipopt solve of nlp_ as set up; fills the statistics Ipopt knows and returns its status.
  Ipopt::ApplicationReturnStatus solve(Solver& solver, const PlanningProblem& problem, bool start_budget,
                                       std::string& error);

  const Model& base_model_;
  // What the NLP is built on: the base model with the current problem's mass changes (rebuilt, with
  // the NLP, when they change; the warm starts stay, their variables are the same).
  Model model_;
  std::vector<MassChange> mass_changes_;
  int threads_;
  Solver cold_;    // adaptive μ from 0.1
  Solver replan_;  // monotone μ at 1e-8, from a previous solution
  Ipopt::SmartPtr<IpoptAdapter> nlp_;
  std::vector<WarmStart> warm_;
  static constexpr size_t kWarmFamilies = 4;
};

}  // namespace momentum
