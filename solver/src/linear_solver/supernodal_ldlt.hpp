#pragma once
// The numeric half of our supernodal LDLᵀ: a symmetric scaling, bounded Bunch–Kaufman pivoting
// inside each supernode's dense diagonal block (LAPACK's dsytrf_rk; by hand for one or two
// columns), static pivots where a zero pivot cannot be delayed, fan-out updates to the ancestors
// (BLAS-3, inline for narrow supernodes), and the triangular solves. All memory is the caller's:
// the panels, the pivots and the scratch space are offsets in two arrays (doubleLayout; the pivots
// are n ints).
#include <cstdint>

#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

// The sizes the double array's layout follows from.
struct FactorSizes {
  int n, nz, max_nb, max_nc, max_update;
  std::int64_t panel_total;
  bool parts;                // the structure has two parts to factorize at once
  std::int64_t rest_panels;  // the panels of the supernodes after the parts
};
FactorSizes sizesOf(const Symbolic& s);
FactorSizes sizesOf(const SymbolicView& s);

// Where each part of the factorization lives in the caller's double array. The input values come
// first (Ipopt writes them there before every factorization); everything else follows. With two
// parts, the second thread has scratch space of its own (wide1, update1, lapack1) and sends its
// updates of the supernodes after the parts to a copy of their panels (rest_copy).
struct DoubleLayout {
  std::int64_t panels, offdiag, colmax, scaling, wide, update, lapack, solve;
  std::int64_t wide1, update1, lapack1, colmax1, rest_copy;  // the second thread's
  std::int64_t total;
};
DoubleLayout doubleLayout(const FactorSizes& sizes);

struct FactorResult {
  int negative_eigenvalues = 0;
  int rank = 0;           // n when nonsingular
  int static_pivots = 0;  // zero pivots replaced by small ones (see factorize)
};

// Factorizes the matrix whose values are a[0 .. nz), at the triplets the symbolic structure was
// built from, into `a` and `ipiv` (n ints). A zero pivot coupled to rows
// below its supernode becomes a static pivot; one that is not, or a non-finite one, counts as rank
// deficiency. With a fork_join that runs, the structure's two parts are factorized at once (the
// result differs from one thread's by the order in which updates are summed).
FactorResult factorize(const SymbolicView& s, double* a, int* ipiv, ForkJoin fork_join = {});

// Solves with the factorization in place of `rhs` (n values, original order); `gather` holds at
// least max_nb values. With a fork_join that runs, the two parts are solved at once.
void solve(const SymbolicView& s, double* a, const int* ipiv, double* rhs, double* gather, ForkJoin fork_join = {});

}  // namespace momentum::linear_solver
