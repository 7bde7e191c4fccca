#pragma once
// The LDLᵀ of one supernode's dense diagonal block: bounded Bunch–Kaufman ("rook") pivoting, in
// LAPACK's dsytrf_rk format for the lower triangle, without LAPACK's calls. Most of our supernodes
// are 2 to 30 columns wide; on those, dsytrf_rk's unblocked code spends its time in one level-1 or
// level-2 BLAS call per column (idamax, dswap, dsyr, dscal), whose overhead outweighs the work.
namespace momentum::linear_solver {

// Factorizes the symmetric n × n block whose lower triangle is a (column-major, leading dimension
// lda) as P L D Lᵀ Pᵀ, in place, as dsytrf_rk('L') does: L below the diagonal (unit diagonal not
// stored, zero under each 2 × 2 block of D), D's diagonal on the diagonal, the subdiagonal of D's
// 2 × 2 blocks in e (e[k] for the block at k, k + 1; 0 elsewhere), and in ipiv (1-based) the
// interchanges: ipiv[k] > 0, a 1 × 1 block after rows and columns k and ipiv[k] − 1 were
// interchanged; ipiv[k], ipiv[k + 1] < 0, a 2 × 2 block after k with −ipiv[k] − 1 and k + 1 with
// −ipiv[k + 1] − 1. The interchanges are applied to the columns already factorized too. A zero
// column gives a zero 1 × 1 block.
void bunchKaufman(double* a, int n, int lda, int* ipiv, double* e);

}  // namespace momentum::linear_solver
