#pragma once
// The analyses (ordering + symbolic structure) of the last few KKT patterns, process-wide.
//
// Ipopt 3.11 analyses the KKT pattern again at the start of every solve, and the pattern of a
// re-plan is the one its predecessor had: ordering it again cost 20–45 ms a solve, more than a
// re-plan's factorizations. The cache answers from memory instead.
#include <memory>
#include <vector>

#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

struct Analysis {
  int stamp = 0;  // unique to this analysis: IKEEP and IW carry it
  int hint = 0;
  std::vector<int> irn, icn;
  Ordering ordering;
  Symbolic symbolic;
  std::size_t bytes = 0;  // what it holds, for the cache's memory bound
};

// The cache keeps at most a few analyses, and beyond the most recently used one no more than a
// bound of memory: one 1,000-interval job's analysis (about 100 MB) must not stay in a daemon for
// the rest of its life.
// The analysis of this pattern (1-based triplets) with this layout hint, computed on a miss.
// Throws what orderKkt and analyseSymbolic throw.
std::shared_ptr<const Analysis> analysisFor(int n, int nz, const int* irn, const int* icn, int hint);

// The cached analysis with this stamp, or null once it has been evicted.
std::shared_ptr<const Analysis> analysisWithStamp(int stamp);

}  // namespace momentum::linear_solver
