#include "kkt_ordering.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

namespace momentum::linear_solver {

namespace {

struct CholmodSession {
  cholmod_common common;
  CholmodSession() { cholmod_start(&common); }
  ~CholmodSession() { cholmod_finish(&common); }
  CholmodSession(const CholmodSession&) = delete;
  CholmodSession& operator=(const CholmodSession&) = delete;
};

// Symmetric adjacency lists (no diagonal, no duplicates) of the 1-based triplets.
std::vector<std::vector<int>> adjacency(int n, int nz, const int* irn, const int* icn) {
  std::vector<std::vector<int>> adj(n);
  for (int k = 0; k < nz; ++k) {
    const int i = irn[k] - 1, j = icn[k] - 1;
    if (i < 0 || i >= n || j < 0 || j >= n) {
      throw std::invalid_argument("entry " + std::to_string(k + 1) + " of the KKT matrix is at (" +
                                  std::to_string(irn[k]) + ", " + std::to_string(icn[k]) + "), outside 1.." +
                                  std::to_string(n));
    }
    if (i == j) continue;
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

constexpr int kPairingRounds = 3;
constexpr int kMaxGroup = 8;  // indices ordered as one node at most

// CHOLMOD's order and supernodes of the graph whose nodes are groups of indices (`members`, from
// member_begin), expanded back into indices and column ranges.
Ordering orderNodes(int n, const std::vector<std::vector<int>>& adj, const std::vector<int>& node,
                    const std::vector<int>& members, const std::vector<int>& member_begin) {
  const int nodes = static_cast<int>(member_begin.size()) - 1;
  std::vector<std::vector<int>> upper(nodes);
  for (int v = 0; v < n; ++v) {
    for (int w : adj[v]) {
      const int a = node[v], b = node[w];
      if (a < b) upper[b].push_back(a);
    }
  }
  std::size_t entries = 0;
  for (int b = 0; b < nodes; ++b) {
    upper[b].push_back(b);  // the diagonal
    std::sort(upper[b].begin(), upper[b].end());
    upper[b].erase(std::unique(upper[b].begin(), upper[b].end()), upper[b].end());
    entries += upper[b].size();
  }

  CholmodSession session;
  cholmod_common& c = session.common;
  c.print = 0;
  c.supernodal = CHOLMOD_SUPERNODAL;
  // AMD alone: on these matrices METIS's nested dissection filled 50 % more, and trying both
  // costs a second ordering on every solve.
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  cholmod_sparse* a = cholmod_allocate_sparse(nodes, nodes, entries, 1, 1, 1, CHOLMOD_PATTERN, &c);
  if (a == nullptr) throw std::runtime_error("CHOLMOD could not allocate the KKT pattern");
  auto* ap = static_cast<int*>(a->p);
  auto* ai = static_cast<int*>(a->i);
  ap[0] = 0;
  for (int b = 0; b < nodes; ++b) {
    std::copy(upper[b].begin(), upper[b].end(), ai + ap[b]);
    ap[b + 1] = ap[b] + static_cast<int>(upper[b].size());
  }
  cholmod_factor* l = cholmod_analyze(a, &c);
  cholmod_free_sparse(&a, &c);
  if (l == nullptr || !l->is_super) {
    if (l) cholmod_free_factor(&l, &c);
    throw std::runtime_error("CHOLMOD's analysis of the KKT pattern failed (status " + std::to_string(c.status) + ")");
  }
  Ordering out;
  out.perm.reserve(n);
  const auto* perm = static_cast<const int*>(l->Perm);
  const auto* super = static_cast<const int*>(l->super);
  std::vector<int> first_column(nodes + 1);
  for (int k = 0; k < nodes; ++k) {
    first_column[k] = static_cast<int>(out.perm.size());
    const int id = perm[k];
    for (int m = member_begin[id]; m < member_begin[id + 1]; ++m) out.perm.push_back(members[m]);
  }
  first_column[nodes] = n;
  for (std::size_t t = 0; t <= l->nsuper; ++t) out.supernode_start.push_back(first_column[super[t]]);
  cholmod_free_factor(&l, &c);
  return out;
}

}  // namespace

Ordering orderKkt(int n, int nz, const int* irn, const int* icn, int multiplier_count) {
  const auto adj = adjacency(n, nz, irn, icn);
  if (multiplier_count < 0 || multiplier_count > n) multiplier_count = 0;
  const int primal_count = n - multiplier_count;

  // Groups of indices ordered as one node (union–find), so that they share a supernode.
  std::vector<int> parent(n), group_size(n, 1);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&parent](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  Ordering ordering;
  for (int round = 0;; ++round) {
    std::vector<int> node(n, -1), members, member_begin{0};
    std::vector<std::vector<int>> by_root(n);
    for (int v = 0; v < n; ++v) by_root[root(v)].push_back(v);
    for (int r = 0; r < n; ++r) {
      if (by_root[r].empty()) continue;
      for (int v : by_root[r]) {
        node[v] = static_cast<int>(member_begin.size()) - 1;
        members.push_back(v);
      }
      member_begin.push_back(static_cast<int>(members.size()));
    }
    ordering = orderNodes(n, adj, node, members, member_begin);
    if (round == kPairingRounds) break;

    // A constraint row (its diagonal −δc, or 0) ordered before every primal variable it couples,
    // none of them in its own supernode, is a pivot Bunch–Kaufman cannot pair: group it with the
    // first of them to be eliminated. Rows that share a supernode with one are left to the 2 × 2
    // pivots; primal variables with a zero diagonal to the static pivots (supernodal_ldlt.cpp):
    // grouping those too cost 33 % more flops and gave the same iterations.
    std::vector<int> position(n), supernode(n);
    for (int k = 0; k < n; ++k) position[ordering.perm[k]] = k;
    for (std::size_t t = 0; t + 1 < ordering.supernode_start.size(); ++t) {
      for (int k = ordering.supernode_start[t]; k < ordering.supernode_start[t + 1]; ++k) {
        supernode[ordering.perm[k]] = static_cast<int>(t);
      }
    }
    int paired = 0;
    for (int v = primal_count; v < n; ++v) {
      if (group_size[root(v)] > 1) continue;
      int first = -1;
      bool early = true;
      for (int w : adj[v]) {
        if (w >= primal_count) continue;
        if (position[w] < position[v] || supernode[w] == supernode[v]) {
          early = false;
          break;
        }
        if (group_size[root(w)] < kMaxGroup && (first < 0 || position[w] < position[first])) first = w;
      }
      if (early && first >= 0) {
        const int a = root(v), b = root(first);
        parent[a] = b;
        group_size[b] += group_size[a];
        ++paired;
      }
    }
    if (paired == 0) break;
  }
  return ordering;
}

}  // namespace momentum::linear_solver
