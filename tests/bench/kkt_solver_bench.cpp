// Our KKT solver against MUMPS on the same matrices: every KKT matrix of the three experiments'
// cold solves and of their warm re-plans (goal moved 5 cm in x; base_goal: the ball goal),
// captured as our solver factorized them, factorized and solved by both, one after the other, on
// one thread each. Prints per experiment the medians of factorization and back-solve
// time, their ratios, the inertia agreement and the worst relative residual of each solver.
//
//   build/tests/kkt_solver_bench [--repeat R] [--only ours|mumps] [--threads 1|2] [--verbose]   (--only: to
//   profile one; --threads 2: ours factorizes on two threads; --verbose: each matrix whose inertia the two
//   count differently)
#include <dmumps_c.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/linear_solver/kkt_capture.hpp"
#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "momentum/linear_solver/ma27.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/nlp/knot_evaluator.hpp"
#include "momentum/planner/planner.hpp"

namespace {

using momentum::linear_solver::CapturedKkt;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// ‖K x − b‖ / (‖K‖₁ ‖x‖ + ‖b‖), K given by its triplets (either triangle, duplicates summed).
double residual(const CapturedKkt& k, const std::vector<double>& x, const std::vector<double>& b) {
  std::vector<double> r(b.size(), 0.0), colsum(b.size(), 0.0);
  for (std::size_t e = 0; e < k.values.size(); ++e) {
    const int i = k.irn[e] - 1, j = k.icn[e] - 1;
    r[i] += k.values[e] * x[j];
    colsum[j] += std::abs(k.values[e]);
    if (i != j) {
      r[j] += k.values[e] * x[i];
      colsum[i] += std::abs(k.values[e]);
    }
  }
  double rn = 0, xn = 0, bn = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    rn += (r[i] - b[i]) * (r[i] - b[i]);
    xn += x[i] * x[i];
    bn += b[i] * b[i];
  }
  return std::sqrt(rn) / (*std::max_element(colsum.begin(), colsum.end()) * std::sqrt(xn) + std::sqrt(bn));
}

struct Timings {
  std::vector<double> factor_ms, solve_ms;
  std::vector<int> negative;
  double worst_residual = 0;
  double mflop = 0;  // ours: one factorization in the order of the last analysis
};

Timings timeOurs(const std::vector<CapturedKkt>& matrices, const std::vector<double>& rhs, int repeat,
                 momentum::linear_solver::ForkJoin fork_join) {
  Timings t;
  const CapturedKkt& first = matrices.front();
  int n = first.n, nz = static_cast<int>(first.values.size()), nsteps = 0, maxfrt = 0, iflag = 0;
  int icntl[30], info[20];
  double cntl[5], ops = 0;
  ma27id_(icntl, cntl);
  std::vector<int> ikeep(3 * n), iw1(2 * n), scratch(1);
  int liw = 1;
  const momentum::linear_solver::KktLayoutHint hint(first.constraint_rows, fork_join);
  ma27ad_(&n, &nz, first.irn.data(), first.icn.data(), scratch.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag,
          icntl, cntl, info, &ops);
  t.mflop = ops / 1e6;
  std::vector<int> iw(info[5]);
  std::vector<double> a(std::max(info[4], nz)), w, x;
  liw = static_cast<int>(iw.size());
  int la = static_cast<int>(a.size());
  for (int r = 0; r < repeat; ++r) {
    for (const auto& k : matrices) {
      std::copy(k.values.begin(), k.values.end(), a.begin());
      auto t0 = Clock::now();
      ma27bd_(&n, &nz, k.irn.data(), k.icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps, &maxfrt,
              iw1.data(), icntl, cntl, info);
      t.factor_ms.push_back(msSince(t0));
      if (r == 0) t.negative.push_back(info[0] == 0 ? info[14] : -1);
      w.assign(maxfrt, 0.0);
      x = rhs;
      t0 = Clock::now();
      ma27cd_(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1.data(), &nsteps, icntl, cntl);
      t.solve_ms.push_back(msSince(t0));
      if (r == 0 && info[0] == 0) t.worst_residual = std::max(t.worst_residual, residual(k, x, rhs));
    }
  }
  return t;
}

// MUMPS as Ipopt 3.11 drives it (IpMumpsSolverInterface.cpp), with our planner's options.
Timings timeMumps(const std::vector<CapturedKkt>& matrices, const std::vector<double>& rhs, int repeat) {
  Timings t;
  DMUMPS_STRUC_C m;
  std::memset(&m, 0, sizeof m);
  m.job = -1;
  m.par = 1;
  m.sym = 2;
  m.comm_fortran = -987654;
  dmumps_c(&m);
  m.icntl[0] = m.icntl[1] = m.icntl[2] = m.icntl[3] = 0;
  const CapturedKkt& first = matrices.front();
  std::vector<int> irn = first.irn, jcn = first.icn;
  std::vector<double> a = first.values, x;
  m.n = first.n;
  m.nz = static_cast<int>(a.size());
  m.irn = irn.data();
  m.jcn = jcn.data();
  m.a = a.data();
  m.job = 1;
  m.icntl[5] = 7;   // mumps_permuting_scaling, Ipopt's default (cold solves)
  m.icntl[6] = 6;   // mumps_pivot_order: QAMD, as our planner sets it
  m.icntl[7] = 77;  // mumps_scaling
  m.icntl[9] = 0;
  m.icntl[12] = 1;
  m.icntl[13] = 1000;
  m.cntl[0] = 1e-6;  // mumps_pivtol
  dmumps_c(&m);
  for (int r = 0; r < repeat; ++r) {
    for (const auto& k : matrices) {
      std::copy(k.values.begin(), k.values.end(), a.begin());
      m.job = 2;
      auto t0 = Clock::now();
      dmumps_c(&m);
      while (m.info[0] == -8 || m.info[0] == -9) {
        m.icntl[13] *= 2;
        dmumps_c(&m);
      }
      t.factor_ms.push_back(msSince(t0));
      if (r == 0) t.negative.push_back(m.info[0] >= 0 ? m.infog[11] : -1);
      x = rhs;
      m.rhs = x.data();
      m.job = 3;
      t0 = Clock::now();
      dmumps_c(&m);
      t.solve_ms.push_back(msSince(t0));
      if (r == 0 && m.info[0] >= 0) t.worst_residual = std::max(t.worst_residual, residual(k, x, rhs));
    }
  }
  m.job = -2;
  dmumps_c(&m);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3, threads = 1;
  std::string only;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--only") only = argv[i + 1];
    if (std::string(argv[i]) == "--threads") threads = std::clamp(std::atoi(argv[i + 1]), 1, 3);
  }
  const bool verbose = std::string(argv[argc - 1]) == "--verbose";
  const momentum::Model model = momentum::loadModel(momentum::configDir() + "/ballbot/model.pbtxt");
  // Our solver's second thread, as the planner lends it: the knot evaluator's worker.
  momentum::KnotEvaluator helper(model, 2, threads == 3 ? 1 : threads, false, false);
  momentum::linear_solver::ForkJoin fork_join;
  if (helper.hasWorker() || threads == 3) {
    fork_join.owner = &helper;
    fork_join.run = [](void* owner, momentum::linear_solver::ForkJoin::Task task, void* context) {
      static_cast<momentum::KnotEvaluator*>(owner)->runTwo(task, context);
    };
  }
  std::printf("%-19s %8s %9s %9s %7s %9s %9s %7s %9s %12s %12s\n", "experiment", "matrices", "ours_ms", "mumps_ms",
              "ratio", "ours_bs", "mumps_bs", "ratio", "inertia=", "ours_resid", "mumps_resid");
  std::vector<double> all_ratios;
  for (const char* name : {"reach_single", "reach_double", "base_goal"}) {
    momentum::task::Task task;
    momentum::readMessage(momentum::configDir() + "/tasks/" + name + ".pbtxt", &task);
    task.mutable_solver()->set_time_budget(600.0);
    task.mutable_solver()->set_linear_solver(momentum::task::SolverOptions::SUPERNODAL);  // to capture
    std::vector<CapturedKkt> cold, warm;
    {
      momentum::Planner planner(model, 1);
      momentum::linear_solver::captureKktMatrices(&cold);
      planner.plan(task);
      momentum::linear_solver::captureKktMatrices(nullptr);
      if (task.end_effectors_size() == 0) task.mutable_base()->set_x(task.base().x() + 0.05);
      for (auto& e : *task.mutable_end_effectors()) e.mutable_position()->set_x(e.position().x() + 0.05);
      task.mutable_solver()->set_warm_start(true);
      momentum::linear_solver::captureKktMatrices(&warm);
      planner.plan(task);
      momentum::linear_solver::captureKktMatrices(nullptr);
    }
    for (const auto& [mode, matrices] : {std::pair<const char*, const std::vector<CapturedKkt>&>{"cold", cold},
                                         std::pair<const char*, const std::vector<CapturedKkt>&>{"warm", warm}}) {
      const std::string label = std::string(name) + " " + mode;
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::vector<double> rhs(matrices.front().n);
      for (auto& v : rhs) v = u(rng);
      const Timings ours = only == "mumps" ? Timings{} : timeOurs(matrices, rhs, repeat, fork_join);
      const Timings mumps = only == "ours" ? Timings{} : timeMumps(matrices, rhs, repeat);
      int agree = 0;
      for (std::size_t i = 0; i < std::min(ours.negative.size(), mumps.negative.size()); ++i)
        if (ours.negative[i] == mumps.negative[i]) {
          ++agree;
        } else if (verbose) {
          std::printf("  %s matrix %zu: %d negative eigenvalues by ours, %d by MUMPS\n", label.c_str(), i,
                      ours.negative[i], mumps.negative[i]);
        }
      const double f_ratio = median(mumps.factor_ms) / median(ours.factor_ms);
      if (std::string(mode) == "cold") all_ratios.push_back(f_ratio);
      if (verbose) std::printf("  %s: %.1f Mflop a factorization in our order\n", label.c_str(), ours.mflop);
      std::printf("%-19s %8zu %9.2f %9.2f %6.2fx %9.3f %9.3f %6.2fx %5d/%-3zu %12.1e %12.1e\n", label.c_str(),
                  matrices.size(), median(ours.factor_ms), median(mumps.factor_ms), f_ratio, median(ours.solve_ms),
                  median(mumps.solve_ms), median(mumps.solve_ms) / median(ours.solve_ms), agree, ours.negative.size(),
                  ours.worst_residual, mumps.worst_residual);
    }
  }
  std::printf("factorization speed-up, median over the experiments' cold solves: %.2fx\n", median(all_ratios));
  return 0;
}
