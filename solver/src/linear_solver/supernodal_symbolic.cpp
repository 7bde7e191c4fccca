#include "supernodal_symbolic.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace momentum::linear_solver {

namespace {

constexpr int kMagic = 0x4d4b4b54;  // "MKKT"
constexpr int kHeaderInts = 20;

int checkedInt(std::int64_t v, const char* what) {
  if (v > std::numeric_limits<int>::max()) {
    throw std::length_error(std::string("KKT factor too large: ") + what);
  }
  return static_cast<int>(v);
}

// Position of `row` in the sorted row list of a supernode (own columns first, ascending too).
int localRow(const int* rows, int count, int row) {
  const int* it = std::lower_bound(rows, rows + count, row);
  if (it == rows + count || *it != row) return -1;
  return static_cast<int>(it - rows);
}

// 0 or 1 for a supernode in that part, 2 for one after them.
int partOf(const Symbolic& s, int t) { return t < s.part_end[0] ? 0 : t < s.part_end[1] ? 1 : 2; }

}  // namespace

Symbolic analyseSymbolic(int n, int nz, const int* irn, const int* icn, const Ordering& ordering) {
  Symbolic s;
  s.n = n;
  s.nz = nz;
  s.perm = ordering.perm;
  s.iperm.assign(n, -1);
  for (int k = 0; k < n; ++k) s.iperm[s.perm[k]] = k;
  s.super_begin = ordering.supernode_start;
  const int nsuper = static_cast<int>(s.super_begin.size()) - 1;
  if (ordering.part_end[0] < 0 || ordering.part_end[0] > ordering.part_end[1] || ordering.part_end[1] > nsuper) {
    throw std::invalid_argument("the ordering's parts are not ranges of its supernodes");
  }
  s.part_end[0] = ordering.part_end[0];
  s.part_end[1] = ordering.part_end[1];
  std::vector<int> snode(n);
  for (int t = 0; t < nsuper; ++t) {
    for (int c = s.super_begin[t]; c < s.super_begin[t + 1]; ++c) snode[c] = t;
  }

  // The strictly lower pattern of the permuted matrix, by column.
  std::vector<int> col_count(n + 1, 0);
  for (int k = 0; k < nz; ++k) {
    if (irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n) {
      throw std::invalid_argument("entry " + std::to_string(k + 1) + " of the KKT matrix is at (" +
                                  std::to_string(irn[k]) + ", " + std::to_string(icn[k]) + "), outside 1.." +
                                  std::to_string(n));
    }
    const int a = s.iperm[irn[k] - 1], b = s.iperm[icn[k] - 1];
    if (a != b) ++col_count[std::min(a, b) + 1];
  }
  for (int c = 0; c < n; ++c) col_count[c + 1] += col_count[c];
  std::vector<int> lower(col_count[n]);
  {
    std::vector<int> next(col_count.begin(), col_count.end() - 1);
    for (int k = 0; k < nz; ++k) {
      const int a = s.iperm[irn[k] - 1], b = s.iperm[icn[k] - 1];
      if (a != b) lower[next[std::min(a, b)]++] = std::max(a, b);
    }
  }

  // Row structure of each supernode: its own columns, then the union of its columns' rows and its
  // children's rows below it (children come first: their columns are numbered lower).
  s.row_begin.assign(nsuper + 1, 0);
  std::vector<int> mark(n, -1);
  std::vector<std::vector<int>> children(nsuper);
  std::vector<int> below;
  for (int t = 0; t < nsuper; ++t) {
    const int c0 = s.super_begin[t], c1 = s.super_begin[t + 1];
    below.clear();
    auto add = [&](int r) {
      if (r >= c1 && mark[r] != t) {
        mark[r] = t;
        below.push_back(r);
      }
    };
    for (int c = c0; c < c1; ++c) {
      for (int p = col_count[c]; p < col_count[c + 1]; ++p) add(lower[p]);
    }
    for (int child : children[t]) {
      for (int p = s.row_begin[child] + (s.super_begin[child + 1] - s.super_begin[child]); p < s.row_begin[child + 1];
           ++p) {
        add(s.rows[p]);
      }
    }
    std::sort(below.begin(), below.end());
    for (int c = c0; c < c1; ++c) s.rows.push_back(c);
    s.rows.insert(s.rows.end(), below.begin(), below.end());
    s.row_begin[t + 1] = checkedInt(static_cast<std::int64_t>(s.rows.size()), "rows");
    if (!below.empty()) children[snode[below.front()]].push_back(t);
  }

  // Panels, and where each input entry goes.
  s.panel_begin.assign(nsuper + 1, 0);
  std::int64_t total = 0;
  for (int t = 0; t < nsuper; ++t) {
    const int nc = s.super_begin[t + 1] - s.super_begin[t];
    const int nr = s.row_begin[t + 1] - s.row_begin[t];
    total += static_cast<std::int64_t>(nr) * nc;
    s.panel_begin[t + 1] = checkedInt(total, "panels");
    s.max_nr = std::max(s.max_nr, nr);
    s.max_nc = std::max(s.max_nc, nc);
    s.max_nb = std::max(s.max_nb, nr - nc);
    const double fnc = nc, fnb = nr - nc;
    s.flops += fnc * fnc * fnc / 3 + fnb * fnc * fnc + fnb * fnb * fnc;
  }
  std::vector<std::pair<int, int>> by_dest(nz);  // (offset, input index)
  for (int k = 0; k < nz; ++k) {
    const int a = s.iperm[irn[k] - 1], b = s.iperm[icn[k] - 1];
    const int col = std::min(a, b), row = std::max(a, b);
    const int t = snode[col];
    const int nr = s.row_begin[t + 1] - s.row_begin[t];
    const int lrow = localRow(s.rows.data() + s.row_begin[t], nr, row);
    by_dest[k] = {s.panel_begin[t] + lrow + nr * (col - s.super_begin[t]), k};
  }
  std::sort(by_dest.begin(), by_dest.end());
  s.entry_dest.resize(nz);
  s.entry_index.resize(nz);
  s.entry_row.resize(nz);
  s.entry_col.resize(nz);
  for (int p = 0; p < nz; ++p) {
    const int k = by_dest[p].second;
    s.entry_dest[p] = by_dest[p].first;
    s.entry_index[p] = k;
    s.entry_row[p] = s.iperm[irn[k] - 1];
    s.entry_col[p] = s.iperm[icn[k] - 1];
  }
  for (int part = 0; part < 2; ++part) {
    const int panel_end = s.panel_begin[s.part_end[part]];
    s.entry_part_end[part] =
        static_cast<int>(std::lower_bound(s.entry_dest.begin(), s.entry_dest.end(), panel_end) - s.entry_dest.begin());
  }

  // The updates each supernode sends to its ancestors, with the target-local row of every row.
  s.group_begin.assign(nsuper + 1, 0);
  s.relind_begin.push_back(0);
  for (int t = 0; t < nsuper; ++t) {
    const int nc = s.super_begin[t + 1] - s.super_begin[t];
    const int* rows = s.rows.data() + s.row_begin[t] + nc;
    const int nb = s.row_begin[t + 1] - s.row_begin[t] - nc;
    for (int first = 0; first < nb;) {
      const int target = snode[rows[first]];
      // A part's updates stay in it or go to the supernodes after both (what lets them run at once).
      if (partOf(s, t) < 2 && partOf(s, target) != partOf(s, t) && partOf(s, target) != 2) {
        throw std::invalid_argument("the ordering's parts are not whole subtrees");
      }
      int last = first;
      while (last < nb && snode[rows[last]] == target) ++last;
      s.groups.push_back({first, last, target});
      const int* trows = s.rows.data() + s.row_begin[target];
      const int tnr = s.row_begin[target + 1] - s.row_begin[target];
      for (int i = first; i < nb; ++i) {
        const int local = localRow(trows, tnr, rows[i]);
        if (local < 0) throw std::logic_error("supernodal structure is not closed under updates");
        s.relind.push_back(local);
      }
      s.relind_begin.push_back(checkedInt(static_cast<std::int64_t>(s.relind.size()), "updates"));
      s.max_update = std::max(s.max_update, (nb - first) * (last - first));
      first = last;
    }
    s.group_begin[t + 1] = static_cast<int>(s.groups.size());
  }
  return s;
}

std::int64_t serializedSize(const Symbolic& s) {
  const std::int64_t nsuper = static_cast<std::int64_t>(s.super_begin.size()) - 1;
  return kHeaderInts + 2 * static_cast<std::int64_t>(s.n) + 4 * (nsuper + 1) +
         static_cast<std::int64_t>(s.rows.size()) + 4 * static_cast<std::int64_t>(s.nz) +
         3 * static_cast<std::int64_t>(s.groups.size()) + static_cast<std::int64_t>(s.relind_begin.size()) +
         static_cast<std::int64_t>(s.relind.size());
}

namespace {

// Header slots.
enum : int {
  kSlotMagic,
  kSlotStamp,
  kSlotN,
  kSlotNz,
  kSlotNsuper,
  kSlotNgroups,
  kSlotRows,
  kSlotRelind,
  kSlotMaxNr,
  kSlotMaxNc,
  kSlotMaxNb,
  kSlotMaxUpdate,
  kSlotSize,
  kSlotPart0End,
  kSlotPart1End,
  kSlotEntryPart0End,
  kSlotEntryPart1End,
  kSlotGeneration
};

}  // namespace

void serialize(const Symbolic& s, int stamp, std::span<int> out) {
  const int nsuper = static_cast<int>(s.super_begin.size()) - 1;
  int* p = out.data() + kHeaderInts;
  auto put = [&p](const std::vector<int>& v) { p = std::copy(v.begin(), v.end(), p); };
  put(s.perm);
  put(s.iperm);
  put(s.super_begin);
  put(s.row_begin);
  put(s.panel_begin);
  put(s.group_begin);
  put(s.rows);
  put(s.entry_dest);
  put(s.entry_index);
  put(s.entry_row);
  put(s.entry_col);
  for (const auto& g : s.groups) {
    *p++ = g.first;
    *p++ = g.last;
    *p++ = g.target;
  }
  put(s.relind_begin);
  put(s.relind);
  int* h = out.data();
  std::fill(h, h + kHeaderInts, 0);
  h[kSlotMagic] = kMagic;
  h[kSlotStamp] = stamp;
  h[kSlotN] = s.n;
  h[kSlotNz] = s.nz;
  h[kSlotNsuper] = nsuper;
  h[kSlotNgroups] = static_cast<int>(s.groups.size());
  h[kSlotRows] = static_cast<int>(s.rows.size());
  h[kSlotRelind] = static_cast<int>(s.relind.size());
  h[kSlotMaxNr] = s.max_nr;
  h[kSlotMaxNc] = s.max_nc;
  h[kSlotMaxNb] = s.max_nb;
  h[kSlotMaxUpdate] = s.max_update;
  h[kSlotSize] = static_cast<int>(serializedSize(s));
  h[kSlotPart0End] = s.part_end[0];
  h[kSlotPart1End] = s.part_end[1];
  h[kSlotEntryPart0End] = s.entry_part_end[0];
  h[kSlotEntryPart1End] = s.entry_part_end[1];
}

bool deserialize(std::span<const int> in, int stamp, SymbolicView& v) {
  if (in.size() < static_cast<std::size_t>(kHeaderInts)) return false;
  const int* h = in.data();
  if (h[kSlotMagic] != kMagic || h[kSlotStamp] != stamp) return false;
  const std::int64_t size = h[kSlotSize];
  if (size < kHeaderInts || size > static_cast<std::int64_t>(in.size())) return false;
  v.ints = static_cast<int>(size);
  v.n = h[kSlotN];
  v.nz = h[kSlotNz];
  v.nsuper = h[kSlotNsuper];
  v.ngroups = h[kSlotNgroups];
  v.max_nr = h[kSlotMaxNr];
  v.max_nc = h[kSlotMaxNc];
  v.max_nb = h[kSlotMaxNb];
  v.max_update = h[kSlotMaxUpdate];
  v.part_end[0] = h[kSlotPart0End];
  v.part_end[1] = h[kSlotPart1End];
  v.entry_part_end[0] = h[kSlotEntryPart0End];
  v.entry_part_end[1] = h[kSlotEntryPart1End];
  const int* p = h + kHeaderInts;
  v.perm = p;
  p += 2 * v.n;  // perm, iperm
  v.super_begin = p;
  p += v.nsuper + 1;
  v.row_begin = p;
  p += v.nsuper + 1;
  v.panel_begin = p;
  p += v.nsuper + 1;
  v.group_begin = p;
  p += v.nsuper + 1;
  v.rows = p;
  p += h[kSlotRows];
  v.entry_dest = p;
  p += v.nz;
  v.entry_index = p;
  p += v.nz;
  v.entry_row = p;
  p += v.nz;
  v.entry_col = p;
  p += v.nz;
  v.groups = p;
  p += 3 * v.ngroups;
  v.relind_begin = p;
  p += v.ngroups + 1;
  v.relind = p;
  v.panel_total = v.panel_begin[v.nsuper];
  return true;
}

int storedStamp(std::span<const int> in) {
  return in.size() < static_cast<std::size_t>(kHeaderInts) ? 0 : in[kSlotStamp];
}

int storedGeneration(std::span<const int> in) {
  return in.size() < static_cast<std::size_t>(kHeaderInts) ? 0 : in[kSlotGeneration];
}

void setGeneration(std::span<int> out, int generation) {
  if (out.size() >= static_cast<std::size_t>(kHeaderInts)) out[kSlotGeneration] = generation;
}

}  // namespace momentum::linear_solver
