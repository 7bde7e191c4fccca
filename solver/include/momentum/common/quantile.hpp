#pragma once
// The q-quantile (0..1) of a sample, nearest rank: the medians and tails that benchmarks and
// experiment summaries print.
#include <algorithm>
#include <vector>

namespace momentum {

// 0 for an empty sample.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(rank, v.size() - 1)];
}

}  // namespace momentum
