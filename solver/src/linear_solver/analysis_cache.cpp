#include "analysis_cache.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>

#include "kkt_ordering.hpp"

namespace momentum::linear_solver {

namespace {

// Patterns a process plans with at once: a few horizons, with and without limits.
constexpr std::size_t kCapacity = 8;
// Memory the analyses other than the most recently used may hold (a 40-interval one holds 2-3 MB).
constexpr std::size_t kByteBound = std::size_t{48} << 20;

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

std::size_t bytesOf(const Analysis& a) {
  auto ints = [](const std::vector<int>& v) { return v.capacity() * sizeof(int); };
  const Symbolic& s = a.symbolic;
  std::size_t b = ints(a.irn) + ints(a.icn) + ints(a.ordering.perm) + ints(a.ordering.supernode_start);
  for (const auto* v : {&s.perm, &s.iperm, &s.super_begin, &s.row_begin, &s.rows, &s.panel_begin, &s.entry_dest,
                        &s.entry_index, &s.entry_row, &s.entry_col, &s.group_begin, &s.relind_begin, &s.relind}) {
    b += ints(*v);
  }
  return b + s.groups.capacity() * sizeof(UpdateGroup);
}

// Evicts the least recently used analyses beyond the capacity and the memory bound; the newest
// always stays. Caller holds the lock.
void evict(Cache& c) {
  std::size_t older = 0;
  for (std::size_t i = 0; i + 1 < c.entries.size(); ++i) older += c.entries[i]->bytes;
  while (c.entries.size() > 1 && (c.entries.size() > kCapacity || older > kByteBound)) {
    older -= c.entries.front()->bytes;
    c.entries.erase(c.entries.begin());
  }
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
        evict(c);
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
  a->bytes = bytesOf(*a);
  const std::lock_guard<std::mutex> lock(c.mutex);
  a->stamp = c.next_stamp++;
  if (c.next_stamp <= 0) c.next_stamp = 1;
  c.entries.push_back(a);
  evict(c);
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
