// Our KKT solver (libhsl.so, MA27's interface) against dense linear algebra: solutions, the
// inertia Ipopt relies on, rank deficiency, the array-size protocol, bad input, and solves on
// several threads at once.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <thread>
#include <vector>

#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "momentum/linear_solver/ma27.hpp"

namespace {

// An interior-point KKT matrix of a chain of stages: per stage `nx` primal variables coupled to
// the next stage's, and `nc` constraint rows on the stage and its successor, with −delta on the
// constraint diagonal. Triplets are 1-based, some in the upper triangle, with duplicates.
struct Kkt {
  int n = 0;
  int constraints = 0;
  std::vector<int> irn, icn;
  std::vector<double> values;
  Eigen::MatrixXd dense;

  void add(int i, int j, double v) {
    irn.push_back(i + 1);
    icn.push_back(j + 1);
    values.push_back(v);
    dense(i, j) += v;
    if (i != j) dense(j, i) += v;
  }
};

Kkt stageKkt(int stages, int nx, int nc, double hessian_shift, double delta, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Kkt k;
  const int primal = stages * nx, rows = (stages - 1) * nc;
  k.n = primal + rows;
  k.constraints = rows;
  k.dense = Eigen::MatrixXd::Zero(k.n, k.n);
  for (int s = 0; s < stages; ++s) {
    for (int i = 0; i < nx; ++i) {
      const int a = s * nx + i;
      k.add(a, a, hessian_shift + u(rng));
      k.add(a, a, 0.25);  // a duplicate, summed
      for (int j = i + 1; j < nx; ++j) {
        if (u(rng) > 0.3) continue;
        const int b = s * nx + j;
        if (u(rng) > 0)
          k.add(a, b, u(rng));
        else
          k.add(b, a, u(rng));
      }
    }
  }
  for (int s = 0; s + 1 < stages; ++s) {
    for (int r = 0; r < nc; ++r) {
      const int row = primal + s * nc + r;
      k.add(row, row, -delta);
      for (int i = 0; i < 2 * nx; ++i) {
        if (u(rng) > 0.0 && i != r) continue;
        k.add(row, s * nx + i, u(rng) + (i == r ? 2.0 : 0.0));
      }
    }
  }
  return k;
}

struct Ma27 {
  int icntl[30];
  double cntl[5];
  int info[20] = {};
  int n, nz, nsteps = 0, maxfrt = 0;
  std::vector<int> ikeep, iw;
  std::vector<double> a;

  explicit Ma27(const Kkt& k) : n(k.n), nz(static_cast<int>(k.irn.size())), ikeep(3 * k.n) {
    ma27id_(icntl, cntl);
    std::vector<int> iw1(2 * n), scratch(1);
    int liw = 1, iflag = 0;
    double ops = 0;
    ma27ad_(&n, &nz, k.irn.data(), k.icn.data(), scratch.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag, icntl,
            cntl, info, &ops);
  }
  // INFO(1) of the factorization, after sizing the arrays as the analysis asked.
  int factor(const Kkt& k) {
    iw.assign(info[5], 0);
    a.assign(std::max(info[4], nz), 0.0);
    return factorInPlace(k);
  }
  int factorInPlace(const Kkt& k) {
    std::copy(k.values.begin(), k.values.end(), a.begin());
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    std::vector<int> iw1(2 * n);
    ma27bd_(&n, &nz, k.irn.data(), k.icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps, &maxfrt,
            iw1.data(), icntl, cntl, info);
    return info[0];
  }
  Eigen::VectorXd solve(Eigen::VectorXd b) {
    std::vector<double> w(maxfrt);
    std::vector<int> iw1(nsteps);
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    ma27cd_(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, b.data(), iw1.data(), &nsteps, icntl, cntl);
    return b;
  }
};

int negativeEigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
  return static_cast<int>((ev.array() < 0).count());
}

double relativeResidual(const Kkt& k, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (k.dense * x - b).norm() / (k.dense.norm() * x.norm() + b.norm());
}

// Runs part 1 of a factorization on a thread of its own and part 0 on the caller, and counts the
// factorizations that asked for it.
struct TwoThreads {
  int runs = 0;
  momentum::linear_solver::ForkJoin forkJoin() {
    momentum::linear_solver::ForkJoin f;
    f.owner = this;
    f.run = [](void* owner, momentum::linear_solver::ForkJoin::Task task, void* context) {
      ++static_cast<TwoThreads*>(owner)->runs;
      std::thread second([&] { task(context, 1); });
      task(context, 0);
      second.join();
    };
    return f;
  }
};

TEST(KktSolver, SolvesAndCountsNegativeEigenvaluesLikeDenseAlgebra) {
  struct Case {
    int stages, nx, nc;
    double shift, delta;
  };
  for (const Case c :
       {Case{12, 6, 4, 3.0, 1e-8}, Case{20, 9, 5, -0.5, 0.0}, Case{8, 14, 10, 0.0, 1e-6}, Case{30, 4, 3, 1.0, 0.0}}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const Kkt k = stageKkt(c.stages, c.nx, c.nc, c.shift, c.delta, seed);
      const momentum::linear_solver::KktLayoutHint hint(k.constraints);
      Ma27 solver(k);
      ASSERT_EQ(solver.info[0], 0);
      ASSERT_EQ(solver.factor(k), 0) << "rank " << solver.info[1] << " of " << k.n;
      EXPECT_EQ(solver.info[14], negativeEigenvalues(k.dense)) << "stages " << c.stages << " seed " << seed;
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, -1.0, 2.0);
      const Eigen::VectorXd x = solver.solve(b);
      EXPECT_LT(relativeResidual(k, x, b), 1e-10) << "stages " << c.stages << " seed " << seed;
      // A second factorization of new values reuses the structure kept in IW.
      Kkt k2 = k;
      for (std::size_t e = 0; e < k2.values.size(); ++e) k2.values[e] *= 1.0 + 0.01 * static_cast<double>(e % 7);
      k2.dense.setZero();
      for (std::size_t e = 0; e < k2.values.size(); ++e) {
        const int i = k2.irn[e] - 1, j = k2.icn[e] - 1;
        k2.dense(i, j) += k2.values[e];
        if (i != j) k2.dense(j, i) += k2.values[e];
      }
      ASSERT_EQ(solver.factorInPlace(k2), 0);
      EXPECT_EQ(solver.info[14], negativeEigenvalues(k2.dense));
      EXPECT_LT(relativeResidual(k2, solver.solve(b), b), 1e-10) << "stages " << c.stages << " seed " << seed;
    }
  }
}

TEST(KktSolver, WithoutTheLayoutHintSolvesQuasiDefiniteMatrices) {
  // Unknown layout, no pairing: fine as long as every pivot is safely away from zero, which a
  // positive definite Hessian block and a regularized constraint block guarantee.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Kkt k = stageKkt(20, 6, 4, 4.0, 1e-3, seed);
    Ma27 solver(k);
    ASSERT_EQ(solver.factor(k), 0);
    EXPECT_EQ(solver.info[14], k.constraints);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, -1.0, 2.0);
    EXPECT_LT(relativeResidual(k, solver.solve(b), b), 1e-10);
  }
}

TEST(KktSolverErrors, ReportsRankDeficiency) {
  // Two identical constraint rows and no regularization: rank n − 1.
  Kkt k;
  k.n = 5;
  k.dense = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 3; ++i) k.add(i, i, 1.0 + i);
  for (int row : {3, 4}) {
    k.add(row, 0, 1.0);
    k.add(row, 1, 2.0);
  }
  const momentum::linear_solver::KktLayoutHint hint(2);
  Ma27 solver(k);
  EXPECT_EQ(solver.factor(k), 3);
  EXPECT_EQ(solver.info[1], 4);
}

TEST(KktSolverErrors, AsksForLargerArraysWithTheSizeItNeeds) {
  const Kkt k = stageKkt(10, 5, 3, 2.0, 1e-8, 7);
  Ma27 solver(k);
  const int ints = solver.info[5], doubles = solver.info[4];
  solver.iw.assign(ints / 2, 0);
  solver.a.assign(doubles, 0.0);
  EXPECT_EQ(solver.factorInPlace(k), -3);
  EXPECT_EQ(solver.info[1], ints);
  solver.iw.assign(ints, 0);
  solver.a.assign(doubles - 1, 0.0);
  EXPECT_EQ(solver.factorInPlace(k), -4);
  EXPECT_EQ(solver.info[1], doubles);
  solver.a.assign(doubles, 0.0);
  EXPECT_EQ(solver.factorInPlace(k), 0);
}

TEST(KktSolverErrors, AStructureLeftInIwByAnEarlierAnalysisIsNotTrusted) {
  // Ipopt analyses again at the start of each solve and allocates a new, uninitialised IW. Memory
  // an earlier solve of the same pattern freed can still hold its structure, header intact, body
  // partly overwritten since by other allocations: that IW must be written again, not viewed.
  const Kkt k = stageKkt(8, 6, 3, 4.0, 1e-8, 11);
  const momentum::linear_solver::KktLayoutHint hint(k.constraints);
  Ma27 first(k);
  ASSERT_EQ(first.factor(k), 0);
  std::vector<int> stale = first.iw;                                               // what the freed memory held
  for (size_t i = stale.size() / 3; i < stale.size(); ++i) stale[i] = 0x3fffffff;  // overwritten since
  Ma27 second(k);  // the next solve's analysis: the same pattern, so the same cached analysis
  ASSERT_EQ(second.info[0], 0);
  second.a.assign(std::max(second.info[4], second.nz), 0.0);
  second.iw = stale;  // its new IW is the old memory
  ASSERT_EQ(second.factorInPlace(k), 0);
  EXPECT_EQ(second.info[14], negativeEigenvalues(k.dense));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, -1.0, 1.0);
  EXPECT_LT(relativeResidual(k, second.solve(b), b), 1e-10);
}

TEST(KktSolverErrors, RejectsAnIndexOutOfRange) {
  Kkt k = stageKkt(4, 3, 2, 2.0, 1e-8, 3);
  k.irn.push_back(k.n + 1);
  k.icn.push_back(1);
  k.values.push_back(1.0);
  Ma27 solver(k);
  EXPECT_EQ(solver.info[0], 1);
}

TEST(KktSolverErrors, ANonFiniteValueIsRankDeficiencyNotACrash) {
  Kkt k = stageKkt(6, 4, 2, 2.0, 1e-8, 5);
  k.values[3] = std::numeric_limits<double>::quiet_NaN();
  Ma27 solver(k);
  EXPECT_EQ(solver.factor(k), 3);
}

TEST(KktSolverThreads, FactorizesAndSolvesOnSeveralThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<double> worst(4, 0.0);
  std::vector<int> wrong_inertia(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([t, &worst, &wrong_inertia] {
      const Kkt k = stageKkt(15 + t, 6, 4, 1.0, 1e-8, 11 + t);
      const int expected = negativeEigenvalues(k.dense);
      const momentum::linear_solver::KktLayoutHint hint(k.constraints);
      for (int round = 0; round < 20; ++round) {
        Ma27 solver(k);
        if (solver.factor(k) != 0 || solver.info[14] != expected) ++wrong_inertia[t];
        const Eigen::VectorXd b = Eigen::VectorXd::Constant(k.n, 1.0 + round);
        worst[t] = std::max(worst[t], relativeResidual(k, solver.solve(b), b));
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(wrong_inertia[t], 0);
    EXPECT_LT(worst[t], 1e-10);
  }
}

TEST(KktSolverThreads, FactorizesTheTwoHalvesOfTheHorizonOnTwoThreadsAsOneThreadDoes) {
  // The order splits a long chain of stages into two halves that are independent subtrees of the
  // elimination tree; with a second thread they are factorized at once.
  for (const double delta : {1e-8, 0.0}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Kkt k = stageKkt(40, 6, 4, 1.0, delta, 20 + seed);
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, 2.0, -1.0);
      Eigen::VectorXd x1, x2;
      int negative1 = -1;
      {
        const momentum::linear_solver::KktLayoutHint hint(k.constraints);
        Ma27 one(k);
        ASSERT_EQ(one.factor(k), 0);
        negative1 = one.info[14];
        x1 = one.solve(b);
      }
      TwoThreads two_threads;
      const momentum::linear_solver::KktLayoutHint hint(k.constraints, two_threads.forkJoin());
      Ma27 two(k);
      ASSERT_EQ(two.factor(k), 0);
      EXPECT_GT(two_threads.runs, 0) << "the factorization did not use the second thread";
      EXPECT_EQ(two.info[14], negative1);
      EXPECT_EQ(two.info[14], negativeEigenvalues(k.dense));
      x2 = two.solve(b);
      EXPECT_LT((x2 - x1).norm(), 1e-9 * x1.norm()) << "delta " << delta << " seed " << seed;
      EXPECT_LT(relativeResidual(k, x2, b), 1e-10);
      // Again on the structure kept in IW, with new values.
      Kkt k2 = k;
      for (double& v : k2.values) v *= 1.5;
      k2.dense *= 1.5;
      const int runs = two_threads.runs;
      ASSERT_EQ(two.factorInPlace(k2), 0);
      EXPECT_GT(two_threads.runs, runs);
      EXPECT_EQ(two.info[14], negative1);
      EXPECT_LT(relativeResidual(k2, two.solve(b), b), 1e-10);
    }
  }
}

}  // namespace
