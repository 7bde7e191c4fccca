// `momentum bench [--runs N] [--threads 1|2] [--hessian ...] [--ignore-limits] [--discretization ...] [--linear-solver
// ...]`: for each paper experiment at N = 40, dt = 0.1, the cold solve, a warm re-solve after moving the goal 5 cm
// (base_goal: the ball goal), and a warm re-plan along the plan (from its state 0.1 s in, same goals: what a robot
// re-planning online does), as medians over runs.
// `--sweep`: instead, per experiment, eight successive goal moves of 4–10 cm (runs times), each re-planned warm
// from the last: iterations and milliseconds of each.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "experiments.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"

namespace momentum::cli {
namespace {

double median(const std::vector<double>& v) { return quantile(v, 0.5); }

// The task re-planned warm from the plan's state at knot k, same goals.
task::Task fromKnot(const task::Task& task, const plan::Plan& plan, int k) {
  task::Task next = task;
  next.mutable_solver()->set_warm_start(true);
  auto* initial = next.mutable_initial_state();
  const auto& knot = plan.knots(k);
  *initial->mutable_q() = knot.q();
  *initial->mutable_qd() = knot.qd();
  *initial->mutable_qdd() = knot.qdd();
  return next;
}

// Eight goal moves of 4–10 cm in different directions.
constexpr double kSweepMoves[8][3] = {{0.05, 0, 0}, {0, 0.05, 0},  {-0.05, 0, 0.03}, {0, -0.08, 0},
                                      {0.1, 0, 0},  {0, 0, -0.05}, {-0.04, 0.04, 0}, {0.03, -0.03, 0.04}};

void sweep(const Model& model, int runs, int threads) {
  std::cout << "experiment    cold: iterations ms | warm re-plans: iterations/ms ('!' not OK) | warm total\n";
  for (const auto& name : experimentNames()) {
    task::Task task = loadExperiment(name);
    Planner planner(model, threads);
    const plan::Plan cold = planner.plan(task);
    std::cout << std::left << std::setw(14) << name << std::right << cold.statistics().iterations() << " "
              << std::setprecision(0) << cold.statistics().wall_time() * 1e3 << " |";
    double iterations = 0.0, ms = 0.0;
    for (int m = 0; m < 8 * runs; ++m) {
      shiftGoals(task, kSweepMoves[m % 8][0], kSweepMoves[m % 8][1], kSweepMoves[m % 8][2]);
      task.mutable_solver()->set_warm_start(true);
      const auto& s = planner.plan(task).statistics();
      iterations += s.iterations();
      ms += s.wall_time() * 1e3;
      std::cout << " " << s.iterations() << (s.status() == plan::OK ? "" : "!") << "/" << s.wall_time() * 1e3;
    }
    std::cout << " | " << iterations << " iterations " << ms << " ms\n";
  }
  std::cout << std::setprecision(1);
}

struct Sample {
  // rest: Ipopt's own time, per solve (the median of the differences; a difference of the medians
  // of three runs came out negative).
  std::vector<double> wall, eval, hessian, linear, rest, iterations;
  void add(const plan::Plan& p) {
    const auto& s = p.statistics();
    wall.push_back(s.wall_time() * 1e3);
    eval.push_back(s.function_evaluation_time() * 1e3);
    hessian.push_back(s.hessian_evaluation_time() * 1e3);
    linear.push_back(s.linear_solver_time() * 1e3);
    rest.push_back((s.wall_time() - s.function_evaluation_time() - s.linear_solver_time()) * 1e3);
    iterations.push_back(s.iterations());
  }
};

struct BenchOptions {
  int runs = 5;
  int threads = 2;
  std::string hessian;
  bool sweep_goals = false;
  bool ignore_limits = false;                // the tasks with actuator_limits: IGNORE_LIMITS, to compare
  std::string discretization;                // overrides the tasks' (cubic, hermite-simpson, backward-euler)
  std::string linear_solver = "supernodal";  // or mumps, or both (interleaved run by run)
};

task::SolverOptions::LinearSolver linearSolverNamed(const std::string& name) {
  return name == "mumps" ? task::SolverOptions::MUMPS : task::SolverOptions::SUPERNODAL;
}

int bench(const BenchOptions& o) {
  const int runs = o.runs, threads = o.threads;
  const Model model = loadModel(defaultModelConfigPath());
  std::cout << std::fixed << std::setprecision(1);
  if (o.sweep_goals) {
    sweep(model, runs, threads);
    return 0;
  }
  // eval: our callbacks, hess of them the Lagrangian Hessian; kkt: Ipopt's KKT solves (the linear
  // solver); ipopt: the rest of Ipopt.
  std::cout << "experiment      mode   solver      median_ms  iterations  eval_ms  hess_ms  kkt_ms  ipopt_ms  (" << runs
            << " runs, medians)\n";
  const std::vector<std::string> solvers =
      o.linear_solver == "both" ? std::vector<std::string>{"supernodal", "mumps"} : std::vector{o.linear_solver};
  for (const auto& name : experimentNames()) {
    task::Task base = loadExperiment(name);
    if (o.hessian == "limited-memory") base.mutable_solver()->set_hessian(task::SolverOptions::LIMITED_MEMORY);
    if (o.hessian == "gauss-newton") base.mutable_solver()->set_hessian(task::SolverOptions::GAUSS_NEWTON);
    if (o.ignore_limits) base.set_actuator_limits(task::Task::IGNORE_LIMITS);
    if (o.discretization == "cubic") base.mutable_solver()->set_discretization(task::SolverOptions::CUBIC);
    if (o.discretization == "hermite-simpson") {
      base.mutable_solver()->set_discretization(task::SolverOptions::HERMITE_SIMPSON);
    }
    if (o.discretization == "backward-euler") {
      base.mutable_solver()->set_discretization(task::SolverOptions::BACKWARD_EULER);
    }
    std::vector<Sample> colds(solvers.size()), warms(solvers.size()), alongs(solvers.size());
    for (int r = 0; r < runs; ++r)
      for (std::size_t k = 0; k < solvers.size(); ++k) {
        Sample &cold = colds[k], &warm = warms[k], &along = alongs[k];
        task::Task task = base;
        task.mutable_solver()->set_linear_solver(linearSolverNamed(solvers[k]));
        Planner planner(model, threads);
        const plan::Plan first = planner.plan(task);
        cold.add(first);
        task::Task moved = task;
        shiftGoals(moved, 0.05, 0.0, 0.0);
        moved.mutable_solver()->set_warm_start(true);
        warm.add(planner.plan(moved));

        // A planner of its own: after `moved`, this one's warm start would be the moved plan.
        Planner replanner(model, threads);
        const plan::Plan previous = replanner.plan(task);
        along.add(replanner.plan(fromKnot(task, previous, 1)));
      }
    for (std::size_t k = 0; k < solvers.size(); ++k) {
      for (auto [label, s] :
           {std::pair{"cold", &colds[k]}, std::pair{"warm", &warms[k]}, std::pair{"along", &alongs[k]}}) {
        const double wall = median(s->wall), ev = median(s->eval), kkt = median(s->linear);
        std::cout << std::left << std::setw(16) << name << std::setw(7) << label << std::setw(11) << solvers[k]
                  << std::right << std::setw(10) << wall << std::setw(12) << median(s->iterations) << std::setw(9) << ev
                  << std::setw(9) << median(s->hessian) << std::setw(8) << kkt << std::setw(10) << median(s->rest)
                  << "\n";
      }
    }
  }
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "cold, warm (goal moved 5 cm) and along-the-plan re-plan medians of the three experiments");
  cmd->add_option("--runs", o->runs, "runs per experiment")->check(wholeNumber(1, 1000))->capture_default_str();
  cmd->add_option("--threads", o->threads, "planner threads")->check(wholeNumber(1, 2))->capture_default_str();
  cmd->add_option("--hessian", o->hessian, "overrides the tasks' Hessian")
      ->check(CLI::IsMember({"exact", "gauss-newton", "limited-memory"}));
  cmd->add_flag("--ignore-limits", o->ignore_limits, "plan without the actuator limits, to compare");
  cmd->add_option("--discretization", o->discretization, "overrides the tasks' discretization")
      ->check(CLI::IsMember({"cubic", "hermite-simpson", "backward-euler"}));
  cmd->add_option("--linear-solver", o->linear_solver, "the KKT solver; both: side by side, run by run")
      ->check(CLI::IsMember({"supernodal", "mumps", "both"}))
      ->capture_default_str();
  cmd->add_flag("--sweep", o->sweep_goals, "instead: eight successive goal moves of 4-10 cm, each re-planned warm");
  setExamples(*cmd, {"momentum bench --runs 3", "momentum bench --runs 3 --ignore-limits",
                     "momentum bench --runs 3 --linear-solver both"});
  cmd->callback([o, &exit_code] { exit_code = bench(*o); });
}

}  // namespace momentum::cli
