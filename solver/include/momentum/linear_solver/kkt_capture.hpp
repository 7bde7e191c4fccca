#pragma once
// For benchmarks: a copy of every KKT matrix our solver factorizes on the calling thread, so that
// other solvers can be timed on exactly the same matrices (tests/bench/kkt_solver_bench.cpp).
#include <vector>

namespace momentum::linear_solver {

struct CapturedKkt {
  int n = 0;
  int constraint_rows = 0;    // the layout hint it was analysed with
  std::vector<int> irn, icn;  // 1-based
  std::vector<double> values;
};

// While a sink is set, every factorization on this thread appends its matrix to it; nullptr stops.
void captureKktMatrices(std::vector<CapturedKkt>* sink);

}  // namespace momentum::linear_solver
