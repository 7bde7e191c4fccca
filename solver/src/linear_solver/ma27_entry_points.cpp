// Our supernodal LDLᵀ behind the Fortran interface of HSL's MA27, which Debian's Ipopt 3.11 loads at
// run time from a library named libhsl.so (linear_solver = "ma27"). This library has that soname
// and is linked into our binaries, so Ipopt's dlopen finds it already loaded.
//
// As in MA27, every byte of state lives in the caller's arrays: IKEEP carries the ordering from the
// analysis to the factorization, IW the symbolic structure and the pivots, A the factor. So any
// number of solves may run at once on different threads. Semantics follow MA27's documentation:
// INFO(1) = 0 success, 3 rank deficient (INFO(2) = rank), −3 / −4 IW / A too small (INFO(2) = the
// size needed), 1 an index out of range in the analysis; INFO(5) / INFO(6) the A / IW sizes the
// factorization needs; INFO(15) the number of negative eigenvalues.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <chrono>
#include <cstring>
#include <exception>
#include <limits>
#include <span>
#include <stdexcept>

#include "kkt_ordering.hpp"
#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "momentum/linear_solver/ma27.hpp"
#include "supernodal_ldlt.hpp"
#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

namespace entry {

thread_local int t_constraint_rows = 0;

// Each analysis gets a stamp, kept in IKEEP(2N+1); the factorization recognises its own symbolic
// structure in IW by it and rebuilds it when IW is new memory.
std::atomic<int> g_next_stamp{1};

int nextStamp() {
  int stamp = g_next_stamp.fetch_add(1, std::memory_order_relaxed);
  if (stamp == 0) stamp = g_next_stamp.fetch_add(1, std::memory_order_relaxed);
  return stamp;
}

Ordering orderingFromKeep(int n, const int* ikeep) {
  Ordering o;
  o.perm.assign(ikeep, ikeep + n);
  for (int c = 0; c < n; ++c) {
    if (ikeep[n + c] != 0) o.supernode_start.push_back(c);
  }
  o.supernode_start.push_back(n);
  return o;
}

std::int64_t intsNeeded(const Symbolic& s) { return serializedSize(s) + s.n; }

std::int64_t doublesNeeded(const Symbolic& s) {
  return doubleLayout(s.n, s.nz, s.panel_begin.back(), s.max_nb, s.max_nc, s.max_update).total;
}

int clampToInt(std::int64_t v) { return static_cast<int>(std::min<std::int64_t>(v, 0x7fffffff)); }

}  // namespace entry

KktLayoutHint::KktLayoutHint(int constraint_rows) : previous_(entry::t_constraint_rows) {
  entry::t_constraint_rows = constraint_rows;
}
KktLayoutHint::~KktLayoutHint() { entry::t_constraint_rows = previous_; }
int hintedConstraintRows() { return entry::t_constraint_rows; }

}  // namespace momentum::linear_solver

namespace ls = momentum::linear_solver;

extern "C" {

// Defaults: ICNTL(1..2) message streams (unused: this solver prints nothing), CNTL(1) the pivot
// threshold (Ipopt sets it; Bunch–Kaufman inside each supernode needs none).
void ma27id_(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  icntl[0] = 6;
  icntl[1] = 6;
  icntl[2] = 0;
  cntl[0] = 0.1;
}

void ma27ad_(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep,
             int* /*iw1*/, int* nsteps, int* iflag, int* /*icntl*/, double* /*cntl*/, int* info,
             double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0;
  if (*n < 1 || *nz < 0) {
    info[0] = *n < 1 ? -1 : -2;
    info[1] = *n < 1 ? *n : *nz;
    return;
  }
  try {
    const ls::Ordering ordering = ls::orderKkt(*n, *nz, irn, icn, std::getenv("MOMENTUM_KKT_NOHINT") ? 0 : ls::hintedConstraintRows());
    const ls::Symbolic s = ls::analyseSymbolic(*n, *nz, irn, icn, ordering);
    std::copy(ordering.perm.begin(), ordering.perm.end(), ikeep);
    std::fill(ikeep + *n, ikeep + 3 * *n, 0);
    for (std::size_t t = 0; t + 1 < ordering.supernode_start.size(); ++t) {
      ikeep[*n + ordering.supernode_start[t]] = 1;
    }
    ikeep[2 * *n] = ls::entry::nextStamp();
    *nsteps = static_cast<int>(ordering.supernode_start.size()) - 1;
    info[4] = ls::entry::clampToInt(ls::entry::doublesNeeded(s));
    info[5] = ls::entry::clampToInt(ls::entry::intsNeeded(s));
    info[8] = ls::entry::clampToInt(s.panel_begin.back());
    info[9] = ls::entry::clampToInt(serializedSize(s));
    *ops = s.flops;
    if (std::getenv("MOMENTUM_KKT_DEBUG")) std::fprintf(stderr, "KKT n=%d nz=%d hint=%d nsuper=%d panels=%d flops=%.3g max_nc=%d max_nr=%d groups=%zu relind=%zu scatter=%.3g contiguous=%.3g\n", *n, *nz, ls::hintedConstraintRows(), *nsteps, info[8], s.flops, s.max_nc, s.max_nr, s.groups.size(), s.relind.size(), s.scatter_volume, s.contiguous_volume);
    *iflag = 0;
  } catch (const std::invalid_argument&) {
    info[0] = 1;  // an index out of range
  } catch (const std::exception&) {
    info[0] = -5;
  }
}

void ma27bd_(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
             int* ikeep, int* nsteps, int* maxfrt, int* /*iw1*/, int* /*icntl*/, double* /*cntl*/,
             int* info) {
  std::fill(info, info + 20, 0);
  const int stamp = ikeep[2 * *n];
  ls::SymbolicView view{};
  try {
    if (!ls::deserialize(std::span<const int>(iw, static_cast<std::size_t>(*liw)), stamp, view)) {
      // IW is new: the structure is built again from the pattern and the ordering in IKEEP.
      const ls::Symbolic s = ls::analyseSymbolic(*n, *nz, irn, icn, ls::entry::orderingFromKeep(*n, ikeep));
      if (ls::entry::intsNeeded(s) > *liw) {
        info[0] = -3;
        info[1] = ls::entry::clampToInt(ls::entry::intsNeeded(s));
        return;
      }
      ls::serialize(s, stamp, std::span<int>(iw, static_cast<std::size_t>(*liw)));
      ls::deserialize(std::span<const int>(iw, static_cast<std::size_t>(*liw)), stamp, view);
    }
  } catch (const std::exception&) {
    info[0] = -5;
    return;
  }
  const ls::DoubleLayout layout =
      ls::doubleLayout(view.n, view.nz, view.panel_total, view.max_nb, view.max_nc, view.max_update);
  if (layout.total > *la) {
    info[0] = -4;
    info[1] = ls::entry::clampToInt(layout.total);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ls::FactorResult r = ls::factorize(view, irn, icn, a, iw + view.ints);
  if (std::getenv("MOMENTUM_KKT_DEBUG")) std::fprintf(stderr, "BD %.3f ms neg=%d rank=%d\n", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(), r.negative_eigenvalues, r.rank);
  *nsteps = view.nsuper;
  *maxfrt = std::max(view.max_nb, 1);
  info[14] = r.negative_eigenvalues;
  if (r.rank < *n) {
    info[0] = 3;
    info[1] = r.rank;
  }
  info[8] = ls::entry::clampToInt(view.panel_total);
  info[9] = view.ints;
}

void ma27cd_(int* n, double* a, int* /*la*/, int* iw, int* liw, double* w, int* /*maxfrt*/,
             double* rhs, int* /*iw1*/, int* /*nsteps*/, int* /*icntl*/, double* /*cntl*/) {
  const std::span<const int> in(iw, static_cast<std::size_t>(*liw));
  ls::SymbolicView view{};
  if (!ls::deserialize(in, ls::storedStamp(in), view) || view.n != *n) {
    // No factorization to solve with (cannot happen after a successful MA27BD): say so in the answer.
    std::fill(rhs, rhs + std::max(*n, 0), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  ls::solve(view, a, iw + view.ints, rhs, w);
}

}  // extern "C"
