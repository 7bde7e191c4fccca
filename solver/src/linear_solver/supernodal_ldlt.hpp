#pragma once
// The numeric half of our supernodal LDLᵀ: a symmetric scaling, bounded Bunch–Kaufman pivoting
// inside each supernode's dense diagonal block (LAPACK's dsytrf_rk; by hand for one or two
// columns), static pivots where a zero pivot cannot be delayed, fan-out updates to the ancestors
// (BLAS-3, inline for narrow supernodes), and the triangular solves. All memory is the caller's:
// the panels, the pivots and the scratch space are offsets in two arrays (doubleLayout; the pivots
// are n ints).
#include <cstdint>

#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

// Where each part of the factorization lives in the caller's double array. The input values come
// first (Ipopt writes them there before every factorization); everything else follows.
struct DoubleLayout {
  std::int64_t panels, offdiag, colmax, scaling, wide, update, lapack, solve, total;
};
DoubleLayout doubleLayout(int n, int nz, std::int64_t panel_total, int max_nb, int max_nc, int max_update);

struct FactorResult {
  int negative_eigenvalues = 0;
  int rank = 0;           // n when nonsingular
  int static_pivots = 0;  // zero pivots replaced by small ones (see factorize)
};

// Factorizes the matrix whose values are a[0 .. nz), at the 1-based triplets (irn, icn) the
// symbolic structure was built from, into `a` and `ipiv` (n ints). A zero pivot coupled to rows
// below its supernode becomes a static pivot; one that is not, or a non-finite one, counts as rank
// deficiency.
FactorResult factorize(const SymbolicView& s, const int* irn, const int* icn, double* a, int* ipiv);

// Solves with the factorization in place of `rhs` (n values, original order); `gather` holds at
// least max_nb values.
void solve(const SymbolicView& s, double* a, const int* ipiv, double* rhs, double* gather);

}  // namespace momentum::linear_solver
