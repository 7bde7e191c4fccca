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
// Graphs of more nodes than this share of the whole are dissected: the whole once, its halves not.
constexpr double kDissectedShare = 0.6;
// Two parts are worth a second thread when the estimated time with it is at most this share of
// the time without (the part after them, the separator, runs on one).
constexpr double kWorthSplitting = 0.8;
constexpr double kBalanced = 1.05;
// Supernodes are cut into pieces of at most this many columns (at node boundaries): the dense
// diagonal block of a wide supernode is factorized column by column (bunch_kaufman.hpp), a piece's
// update of the next by BLAS-3, and the pieces' rows are exact where CHOLMOD's relaxed supernode
// kept zeros. A factorization on one thread 4.30 -> 3.91 ms (reach_single's solves; 24 columns:
// slower again). Pivots are then chosen within each piece; the matching below keeps every
// constraint row with a primal variable it can pivot with.
constexpr int kMaxSupernodeColumns = 48;  // the larger part at most 5 % more work than the smaller

// Assigns each node of a forest (`parent`, −1 for roots; children numbered before parents) to part
// 0, part 1 or 2, the rest: parts 0 and 1 are unions of whole subtrees, the rest their ancestors.
// Geist and Ng's greedy mapping: of the subtrees left, the one of the most work gives up its root to
// the rest, until the subtrees pack into two parts of nearly equal work (largest first, into the
// lighter part); the best split seen is kept. Everything is part 2 when no split pays.
std::vector<int> splitInTwo(const std::vector<int>& parent, const std::vector<double>& work) {
  const int count = static_cast<int>(parent.size());
  std::vector<double> subtree(work);
  std::vector<std::vector<int>> children(count);
  std::vector<int> roots;
  double total = 0;
  for (int t = 0; t < count; ++t) {
    total += work[t];
    if (parent[t] >= 0) {
      subtree[parent[t]] += subtree[t];
      children[parent[t]].push_back(t);
    } else {
      roots.push_back(t);
    }
  }
  std::vector<int> part(count, 2);
  if (total <= 0) return part;
  std::vector<int> best_roots, best_bins;
  double best_time = kWorthSplitting * total, rest = 0;
  std::vector<int> bins;
  for (int step = 0; step < count && !roots.empty(); ++step) {
    std::sort(roots.begin(), roots.end(), [&](int a, int b) { return subtree[a] > subtree[b]; });
    double load[2] = {0, 0};
    bins.clear();
    for (int r : roots) {
      const int lighter = load[0] <= load[1] ? 0 : 1;
      load[lighter] += subtree[r];
      bins.push_back(lighter);
    }
    const double time = rest + std::max(load[0], load[1]);
    if (time < best_time && std::min(load[0], load[1]) > 0) {
      best_time = time;
      best_roots = roots;
      best_bins = bins;
    }
    if (std::max(load[0], load[1]) <= kBalanced * std::min(load[0], load[1])) break;
    const int top = roots.front();
    roots.erase(roots.begin());
    rest += work[top];
    roots.insert(roots.end(), children[top].begin(), children[top].end());
  }
  // Mark the chosen subtrees; every node below a marked root takes its part (parents come later).
  for (std::size_t i = 0; i < best_roots.size(); ++i) part[best_roots[i]] = best_bins[i];
  for (int t = count - 1; t >= 0; --t) {
    if (parent[t] >= 0 && part[parent[t]] != 2) part[t] = part[parent[t]];
  }
  return part;
}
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
  // One level of nested dissection: METIS's separator splits the horizon in two halves, each
  // ordered by CAMD, the separator last. The two halves are independent subtrees of the elimination
  // tree, which two threads factorize at once (splitInTwo). It also fills less than AMD on the
  // whole (reach_single: 41 Mflop a factorization against 53); dissecting further (METIS down to
  // CHOLMOD's default 200 nodes) filled 50 % more.
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_NESDIS;
  c.method[0].nd_small = static_cast<int>(kDissectedShare * nodes);
  c.method[0].nd_camd = 1;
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
  if (l == nullptr) {  // a CHOLMOD built without METIS: AMD, which has no two halves to run at once
    c.method[0].ordering = CHOLMOD_AMD;
    l = cholmod_analyze(a, &c);
  }
  cholmod_free_sparse(&a, &c);
  if (l == nullptr || !l->is_super) {
    if (l) cholmod_free_factor(&l, &c);
    throw std::runtime_error("CHOLMOD's analysis of the KKT pattern failed (status " + std::to_string(c.status) + ")");
  }
  const auto* perm = static_cast<const int*>(l->Perm);
  const auto* super = static_cast<const int*>(l->super);
  const auto* pi = static_cast<const int*>(l->pi);
  const auto* srows = static_cast<const int*>(l->s);
  const int nsuper = static_cast<int>(l->nsuper);

  // The supernodal tree and each supernode's work, in indices (a node is a group of them).
  auto weight = [&](int column) { return member_begin[perm[column] + 1] - member_begin[perm[column]]; };
  std::vector<int> supernode_of(nodes), parent(nsuper, -1);
  std::vector<double> work(nsuper);
  for (int t = 0; t < nsuper; ++t) {
    for (int k = super[t]; k < super[t + 1]; ++k) supernode_of[k] = t;
  }
  for (int t = 0; t < nsuper; ++t) {
    const int own = super[t + 1] - super[t];
    double nc = 0, nb = 0;
    for (int p = pi[t]; p < pi[t + 1]; ++p) (p - pi[t] < own ? nc : nb) += weight(srows[p]);
    if (pi[t + 1] - pi[t] > own) parent[t] = supernode_of[srows[pi[t] + own]];
    work[t] = nc * nc * nc / 3 + nb * nc * nc + nb * nb * nc;
  }
  const std::vector<int> part = splitInTwo(parent, work);

  // Supernodes in the order part 0, part 1, the rest: each part is whole subtrees and the rest
  // their ancestors, so children still come before their parents.
  Ordering out;
  out.perm.reserve(n);
  for (int which = 0; which < 3; ++which) {
    for (int t = 0; t < nsuper; ++t) {
      if (part[t] != which) continue;
      int chunk = 0;
      for (int k = super[t]; k < super[t + 1]; ++k) {
        const int id = perm[k];
        if (k == super[t] || chunk + weight(k) > kMaxSupernodeColumns) {
          out.supernode_start.push_back(static_cast<int>(out.perm.size()));
          chunk = 0;
        }
        chunk += weight(k);
        for (int m = member_begin[id]; m < member_begin[id + 1]; ++m) out.perm.push_back(members[m]);
      }
    }
    if (which < 2) out.part_end[which] = static_cast<int>(out.supernode_start.size());
  }
  out.supernode_start.push_back(n);
  cholmod_free_factor(&l, &c);
  return out;
}

// The constraint rows (indices from primal_count on) left unmatched by a maximum matching of rows
// to the primal variables they couple in which each row's variable is in its own supernode or an
// earlier one: the rows whose pivots are structurally zero however each supernode pivots. Rows are
// matched in elimination order, each by an augmenting path (Kuhn's algorithm, restricted so that
// no row is moved to a later variable). `seen` is stamped with the row a search starts from.
std::vector<int> unmatchedRows(const Ordering& ordering, const std::vector<std::vector<int>>& adj,
                               const std::vector<int>& supernode, int primal_count) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> row_of(primal_count, -1), seen(primal_count, -1), unmatched;
  // The augmenting path's search, depth first with a stack of its own (a path may run along the
  // whole horizon): per row on the path, the next neighbour to try and the variable taken.
  struct Step {
    int row, next, via;
  };
  std::vector<Step> path;
  for (int k = 0; k < n; ++k) {
    const int root = ordering.perm[k];
    if (root < primal_count) continue;
    bool found = false;
    path.assign(1, {root, 0, -1});
    while (!path.empty() && !found) {
      Step& top = path.back();
      if (top.next == static_cast<int>(adj[top.row].size())) {
        path.pop_back();
        continue;
      }
      const int w = adj[top.row][static_cast<size_t>(top.next++)];
      if (w >= primal_count || supernode[w] > supernode[top.row] || seen[w] == root) continue;
      seen[w] = root;
      top.via = w;
      if (row_of[w] < 0) {
        for (const Step& step : path) row_of[step.via] = step.row;
        found = true;
      } else {
        path.push_back({row_of[w], 0, -1});
      }
    }
    if (!found) unmatched.push_back(root);
  }
  return unmatched;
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

    // A constraint row (its diagonal −δc, or 0) that no primal variable ordered before it or in its
    // supernode can pivot with is a pivot Bunch–Kaufman cannot pair (it would be a static pivot,
    // and the factorization's inertia and accuracy are then at risk): group it with the first of
    // the later primal variables it couples. Which rows those are, a matching says (each row to a
    // primal variable of its own, no later than its supernode). Primal variables with a zero
    // diagonal are left to the static pivots (supernodal_ldlt.cpp): grouping those too cost 33 %
    // more flops and gave the same iterations.
    std::vector<int> position(n), supernode(n);
    for (int k = 0; k < n; ++k) position[ordering.perm[k]] = k;
    for (std::size_t t = 0; t + 1 < ordering.supernode_start.size(); ++t) {
      for (int k = ordering.supernode_start[t]; k < ordering.supernode_start[t + 1]; ++k) {
        supernode[ordering.perm[k]] = static_cast<int>(t);
      }
    }
    const std::vector<int> unmatched = unmatchedRows(ordering, adj, supernode, primal_count);
    int paired = 0;
    for (int v : unmatched) {
      int first = -1;
      for (int w : adj[v]) {
        if (w >= primal_count || supernode[w] <= supernode[v]) continue;
        if (group_size[root(w)] < kMaxGroup && (first < 0 || position[w] < position[first])) first = w;
      }
      if (first >= 0 && root(v) != root(first)) {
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
