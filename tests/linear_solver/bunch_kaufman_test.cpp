// Our Bunch–Kaufman ("rook") factorization of a supernode's diagonal block against LAPACK's
// dsytrf_rk, whose format the rest of the solver reads: the same interchanges, D, E and L.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstddef>
#include <random>
#include <vector>

#include "linear_solver/bunch_kaufman.hpp"

extern "C" void dsytrf_rk_(const char* uplo, const int* n, double* a, const int* lda, double* e, int* ipiv,
                           double* work, const int* lwork, int* info, std::size_t uplo_len);

namespace {

// A symmetric matrix like the blocks of an interior-point KKT matrix: some rows with a zero or tiny
// diagonal (constraint rows), entries of mixed magnitude, some exact zeros, an occasional zero column.
Eigen::MatrixXd kktLikeBlock(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (u(rng) < -0.4) continue;  // a structural zero
      m(i, j) = m(j, i) = u(rng) * (u(rng) > 0.8 ? 100.0 : 1.0);
    }
    if (u(rng) > 0.5) m(j, j) = u(rng) > 0.0 ? 0.0 : 1e-9 * u(rng);
  }
  if (n > 3 && u(rng) > 0.7) {
    const int zero = static_cast<int>((u(rng) + 1.0) * 0.5 * (n - 1));
    m.row(zero).setZero();
    m.col(zero).setZero();
  }
  return m;
}

TEST(BunchKaufman, FactorizesAsLapacksDsytrfRkDoes) {
  std::mt19937 rng(3);
  int pairs = 0, interchanges = 0;
  for (int n = 1; n <= 40; ++n) {
    for (int trial = 0; trial < 8; ++trial) {
      const Eigen::MatrixXd m = kktLikeBlock(n, rng);
      const int lda = n + 3;  // a panel: rows below the block follow it
      std::vector<double> ours(static_cast<std::size_t>(lda) * n, 7.0), lapack;
      for (int j = 0; j < n; ++j) {
        for (int i = j; i < n; ++i) ours[static_cast<std::size_t>(i + lda * j)] = m(i, j);
      }
      lapack = ours;
      std::vector<int> ipiv_ours(n), ipiv_lapack(n);
      std::vector<double> e_ours(n), e_lapack(n), work(64 * n);
      momentum::linear_solver::bunchKaufman(ours.data(), n, lda, ipiv_ours.data(), e_ours.data());
      const int lwork = static_cast<int>(work.size());
      int info = 0;
      dsytrf_rk_("L", &n, lapack.data(), &lda, e_lapack.data(), ipiv_lapack.data(), work.data(), &lwork, &info, 1);
      ASSERT_GE(info, 0);
      EXPECT_EQ(ipiv_ours, ipiv_lapack) << "n " << n << " trial " << trial;
      for (int j = 0; j < n; ++j) {
        EXPECT_NEAR(e_ours[j], e_lapack[j], 1e-12 * (1.0 + std::abs(e_lapack[j])));
        if (ipiv_ours[j] < 0) ++pairs;
        if (std::abs(ipiv_ours[j]) - 1 != j) ++interchanges;
        for (int i = j; i < lda; ++i) {
          const double want = lapack[static_cast<std::size_t>(i + lda * j)];
          EXPECT_NEAR(ours[static_cast<std::size_t>(i + lda * j)], want, 1e-10 * (1.0 + std::abs(want)))
              << "n " << n << " trial " << trial << " at (" << i << ", " << j << ")";
        }
      }
    }
  }
  // The cases exercised 2 × 2 pivots and interchanges, not only the trivial path.
  EXPECT_GT(pairs, 100);
  EXPECT_GT(interchanges, 100);
}

}  // namespace
