#include "bunch_kaufman.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace momentum::linear_solver {

namespace {

constexpr double kAlpha = 0.6403882032022076;  // (1 + √17) / 8, Bunch and Kaufman's

// The block as A(i, j), 0-based, lower triangle.
struct Lower {
  double* a;
  int lda;
  double& operator()(int i, int j) const { return a[i + static_cast<std::ptrdiff_t>(lda) * j]; }
};

// Interchanges rows and columns r < s of the trailing lower triangle from column `from` on, and the
// rows r and s of the columns [0, from) already factorized (LAPACK's _rk convention).
void interchange(const Lower& A, int n, int from, int r, int s) {
  if (r == s) return;
  for (int i = s + 1; i < n; ++i) std::swap(A(i, r), A(i, s));
  for (int j = r + 1; j < s; ++j) std::swap(A(j, r), A(s, j));
  std::swap(A(r, r), A(s, s));
  for (int j = 0; j < from; ++j) std::swap(A(r, j), A(s, j));
}

// The largest magnitude among A(first .. last − 1, column) and its row.
double columnMax(const Lower& A, int column, int first, int last, int& at) {
  double best = -1.0;
  for (int i = first; i < last; ++i) {
    const double v = std::abs(A(i, column));
    if (v > best) {
      best = v;
      at = i;
    }
  }
  return best;
}

}  // namespace

void bunchKaufman(double* a, int n, int lda, int* ipiv, double* e) {
  const Lower A{a, lda};
  for (int k = 0; k < n;) {
    int kstep = 1, kp = k, p = k;
    e[k] = 0.0;
    const double absakk = std::abs(A(k, k));
    int imax = k;
    double colmax = k + 1 < n ? columnMax(A, k, k + 1, n, imax) : 0.0;
    if (!(absakk > 0.0 || colmax > 0.0)) {
      ipiv[k] = k + 1;  // a zero column: a zero pivot, nothing to eliminate
      ++k;
      continue;
    }
    if (absakk < kAlpha * colmax) {
      // Rook search: move along rows and columns until a diagonal entry, or a pair, dominates.
      for (;;) {
        int jmax = k;
        double rowmax = 0.0;
        for (int j = k; j < imax; ++j) {
          const double v = std::abs(A(imax, j));
          if (v > rowmax || j == k) {
            rowmax = v;
            jmax = j;
          }
        }
        int below = imax;
        const double down = imax + 1 < n ? columnMax(A, imax, imax + 1, n, below) : 0.0;
        if (down > rowmax) {
          rowmax = down;
          jmax = below;
        }
        if (!(std::abs(A(imax, imax)) < kAlpha * rowmax)) {
          kp = imax;
          break;
        }
        if (p == jmax || rowmax <= colmax) {
          kp = imax;
          kstep = 2;
          break;
        }
        p = imax;
        colmax = rowmax;
        imax = jmax;
      }
    }
    const int kk = k + kstep - 1;
    if (kstep == 2 && p != k) interchange(A, n, k, k, p);
    if (kp != kk) {
      interchange(A, n, k, kk, kp);
      if (kstep == 2) std::swap(A(k + 1, k), A(kp, k));  // column k is not in the trailing block
    }

    if (kstep == 1) {
      const double d = A(k, k);
      const double inv = 1.0 / d;
      for (int j = k + 1; j < n; ++j) {
        const double ljk = A(j, k) * inv;
        for (int i = j; i < n; ++i) A(i, j) -= A(i, k) * ljk;
      }
      // As dsytf2_rk: by the reciprocal unless it would overflow.
      const bool tiny = std::abs(d) < std::numeric_limits<double>::min();
      for (int i = k + 1; i < n; ++i) A(i, k) = tiny ? A(i, k) / d : A(i, k) * inv;
      ipiv[k] = kp + 1;
    } else {
      const double d21 = A(k + 1, k);
      const double d11 = A(k + 1, k + 1) / d21;
      const double d22 = A(k, k) / d21;
      const double t = 1.0 / (d11 * d22 - 1.0);
      for (int j = k + 2; j < n; ++j) {
        const double wkm1 = t * (d11 * A(j, k) - A(j, k + 1));
        const double wk = t * (d22 * A(j, k + 1) - A(j, k));
        for (int i = j; i < n; ++i) A(i, j) -= (A(i, k) / d21) * wkm1 + (A(i, k + 1) / d21) * wk;
        A(j, k) = wkm1 / d21;
        A(j, k + 1) = wk / d21;
      }
      e[k] = d21;
      e[k + 1] = 0.0;
      A(k + 1, k) = 0.0;
      ipiv[k] = -(p + 1);
      ipiv[k + 1] = -(kp + 1);
    }
    k += kstep;
  }
}

}  // namespace momentum::linear_solver
