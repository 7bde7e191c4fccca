#pragma once
// The elimination order of an interior-point KKT matrix, chosen once per sparsity pattern.
#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

// Orders the pattern (1-based triplets) for a supernodal LDLᵀ. `multiplier_count` says that the last
// rows are constraint rows, whose diagonal is zero or nearly so (Ipopt's augmented system is
// [x, s | y_c, y_d]); 0 when unknown.
//
// Why the pairing: a constraint row eliminated on its own is a zero pivot. Each constraint row is
// matched with one primal variable it couples (greedily, fewest couplings first, so slacks pair
// with their own rows), and the pair is ordered as one node, so that it always falls inside one
// supernode whose Bunch–Kaufman factorization can take the 2 × 2 pivot [h a; a 0], nonsingular
// whenever a ≠ 0. The order itself is CHOLMOD's (AMD, and METIS nested dissection where that
// fills less) on the graph of the pairs, and so are the supernodes (relaxed amalgamation): an
// interior-point KKT matrix of a trajectory optimization, ordered this way, is eliminated knot by
// knot with only the states between knots in the separators.
Ordering orderKkt(int n, int nz, const int* irn, const int* icn, int multiplier_count);

}  // namespace momentum::linear_solver
