#pragma once
// The elimination order of an interior-point KKT matrix, chosen once per sparsity pattern.
#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

// Orders the pattern (1-based triplets) for a supernodal LDLᵀ. `multiplier_count` says that the last
// rows are constraint rows, whose diagonal is −δc or 0 (Ipopt's augmented system is
// [x, s | y_c, y_d]); 0 when unknown.
//
// The order and the supernodes are CHOLMOD's: AMD (METIS's nested dissection filled 50 % more on
// our matrices) and its relaxed amalgamation. A constraint row that AMD puts before every primal
// variable it couples, with none of them in its supernode, would be a lone pivot of −δc or 0 that
// Bunch–Kaufman inside the supernode cannot pair; such a row is grouped with the first of those
// variables and the graph of groups ordered again (a few rounds), so that the pair shares a
// supernode and the 2 × 2 pivot [h a; a −δc] is there to take. Grouping every row (a matching)
// cost 75 % more flops; grouping only these, 10 %.
Ordering orderKkt(int n, int nz, const int* irn, const int* icn, int multiplier_count);

}  // namespace momentum::linear_solver
