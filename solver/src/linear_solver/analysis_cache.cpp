#include "analysis_cache.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>

#include "kkt_ordering.hpp"

namespace momentum::linear_solver {

namespace {

// Patterns a process plans with at once: a few horizons, with and without limits.
constexpr std::size_t kCapacity = 8;

struct Cache {
  std::mutex mutex;
  std::vector<std::shared_ptr<const Analysis>> entries;  // most recently used last
  int next_stamp = 1;
};

Cache& cache() {
  static Cache c;
  return c;
}

bool samePattern(const Analysis& a, int n, int nz, const int* irn, const int* icn, int hint) {
  return a.symbolic.n == n && a.symbolic.nz == nz && a.hint == hint && std::equal(a.irn.begin(), a.irn.end(), irn) &&
         std::equal(a.icn.begin(), a.icn.end(), icn);
}

}  // namespace

std::shared_ptr<const Analysis> analysisFor(int n, int nz, const int* irn, const int* icn, int hint) {
  Cache& c = cache();
  {
    const std::lock_guard<std::mutex> lock(c.mutex);
    for (auto it = c.entries.begin(); it != c.entries.end(); ++it) {
      if (samePattern(**it, n, nz, irn, icn, hint)) {
        auto hit = *it;
        c.entries.erase(it);
        c.entries.push_back(hit);
        return hit;
      }
    }
  }
  // Computed outside the lock: another thread's analysis of another pattern need not wait.
  auto a = std::make_shared<Analysis>();
  a->hint = hint;
  a->irn.assign(irn, irn + nz);
  a->icn.assign(icn, icn + nz);
  a->ordering = orderKkt(n, nz, irn, icn, hint);
  a->symbolic = analyseSymbolic(n, nz, irn, icn, a->ordering);
  const std::lock_guard<std::mutex> lock(c.mutex);
  a->stamp = c.next_stamp++;
  if (c.next_stamp <= 0) c.next_stamp = 1;
  if (c.entries.size() >= kCapacity) c.entries.erase(c.entries.begin());
  c.entries.push_back(a);
  return a;
}

std::shared_ptr<const Analysis> analysisWithStamp(int stamp) {
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  for (const auto& e : c.entries) {
    if (e->stamp == stamp) return e;
  }
  return nullptr;
}

}  // namespace momentum::linear_solver
