#pragma once
// What a running solve reports to other threads: written by Ipopt's intermediate callback without
// locks or allocation, read by whoever publishes progress (the daemon, at ≤ 10 Hz).
#include <atomic>

namespace momentum {

struct SolveProgress {
  std::atomic<int> iteration{0};
  std::atomic<double> objective{0.0};
  std::atomic<double> infeasibility{0.0};  // max constraint violation of the current iterate

  void reset() {
    iteration.store(0, std::memory_order_relaxed);
    objective.store(0.0, std::memory_order_relaxed);
    infeasibility.store(0.0, std::memory_order_relaxed);
  }
};

}  // namespace momentum
