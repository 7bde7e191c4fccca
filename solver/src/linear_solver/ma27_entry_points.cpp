// Our supernodal LDLᵀ behind the Fortran interface of HSL's MA27, which Debian's Ipopt 3.11 loads at
// run time from a library named libhsl.so (linear_solver = "ma27"). This library has that soname
// and is linked into our binaries, so Ipopt's dlopen finds it already loaded.
//
// As in MA27, the state of a factorization lives in the caller's arrays: IKEEP carries the ordering
// and the analysis's stamp to the factorization, IW the symbolic structure and the pivots, A the
// factor. So any number of solves may run at once on different threads; only the cache of
// analyses (analysis_cache.hpp) is shared, behind a lock taken once per solve. Semantics follow
// MA27's documentation: INFO(1) = 0 success, 3 rank deficient (INFO(2) = the rank), −3 / −4 IW / A
// too small (INFO(2) = the size needed), 1 an index out of range in the analysis, −5 an internal
// failure; INFO(5) / INFO(6) the A / IW sizes the factorization needs; INFO(15) the number of
// negative eigenvalues. This solver prints nothing.
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <span>
#include <stdexcept>
#include <vector>

#include "analysis_cache.hpp"
#include "momentum/linear_solver/kkt_capture.hpp"
#include "momentum/linear_solver/kkt_layout_hint.hpp"
#include "momentum/linear_solver/ma27.hpp"
#include "supernodal_ldlt.hpp"
#include "supernodal_symbolic.hpp"

namespace momentum::linear_solver {

namespace entry {

thread_local int t_constraint_rows = 0;
thread_local ForkJoin t_fork_join;
thread_local std::vector<CapturedKkt>* t_capture = nullptr;

// IW: the symbolic structure, then the pivots (N).
std::int64_t intsNeeded(const Symbolic& s) { return serializedSize(s) + s.n; }

std::int64_t doublesNeeded(const Symbolic& s) { return doubleLayout(sizesOf(s)).total; }

// OpenBLAS's threads on blocks of at most a few hundred rows cost more than they give (reach_single's
// cold solve: factorization 0.79 s wall and 0.52 s system time with them, 0.68 s and 0.01 s
// without), and a process solving on two workers already has its parallelism. One thread, then,
// when the BLAS is OpenBLAS (the call is looked up, so any BLAS links).
void useOneBlasThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  });
}

int clampToInt(std::int64_t v) { return static_cast<int>(std::min<std::int64_t>(v, 0x7fffffff)); }

// A number for each analysis call, process-wide (never 0): IKEEP carries it, and so does the
// structure MA27BD writes into IW after that call.
int nextGeneration() {
  static std::atomic<int> counter{0};
  int g = counter.fetch_add(1, std::memory_order_relaxed) + 1;
  while (g <= 0) g = counter.fetch_add(1, std::memory_order_relaxed) + 1;  // past a wrap
  return g;
}

// IKEEP: the elimination order (new → original, 0-based); where each supernode starts, a 1, or 2
// for the first of part 1 and 3 for the first after the parts (Ordering::part_end); then the stamp
// and the generation of this analysis call.
void writeKeep(const Analysis& a, int n, int* ikeep) {
  const Ordering& o = a.ordering;
  std::copy(o.perm.begin(), o.perm.end(), ikeep);
  std::fill(ikeep + n, ikeep + 3 * n, 0);
  const int nsuper = static_cast<int>(o.supernode_start.size()) - 1;
  for (int t = 0; t < nsuper; ++t) ikeep[n + o.supernode_start[t]] = 1;
  if (hasTwoParts(o.part_end)) {
    ikeep[n + o.supernode_start[o.part_end[0]]] = 2;
    if (o.part_end[1] < nsuper) ikeep[n + o.supernode_start[o.part_end[1]]] = 3;
  }
  ikeep[2 * n] = a.stamp;
  if (n >= 2) ikeep[2 * n + 1] = nextGeneration();
}

// The generation IKEEP carries; 0 (none: the structure is always written again) when n = 1
// leaves no room for it.
int generationOf(int n, const int* ikeep) { return n >= 2 ? ikeep[2 * n + 1] : 0; }

Ordering orderingFromKeep(int n, const int* ikeep) {
  Ordering o;
  o.perm.assign(ikeep, ikeep + n);
  int part1_begin = -1, rest_begin = -1;
  for (int c = 0; c < n; ++c) {
    if (ikeep[n + c] == 0) continue;
    if (ikeep[n + c] == 2) part1_begin = static_cast<int>(o.supernode_start.size());
    if (ikeep[n + c] == 3) rest_begin = static_cast<int>(o.supernode_start.size());
    o.supernode_start.push_back(c);
  }
  const int nsuper = static_cast<int>(o.supernode_start.size());
  o.supernode_start.push_back(n);
  if (part1_begin > 0) {
    o.part_end[0] = part1_begin;
    o.part_end[1] = rest_begin >= 0 ? rest_begin : nsuper;
  }
  return o;
}

}  // namespace entry

KktLayoutHint::KktLayoutHint(int constraint_rows, ForkJoin fork_join)
    : previous_rows_(entry::t_constraint_rows), previous_fork_join_(entry::t_fork_join) {
  entry::t_constraint_rows = constraint_rows;
  entry::t_fork_join = fork_join;
}
KktLayoutHint::~KktLayoutHint() {
  entry::t_constraint_rows = previous_rows_;
  entry::t_fork_join = previous_fork_join_;
}
int hintedConstraintRows() { return entry::t_constraint_rows; }
ForkJoin hintedForkJoin() { return entry::t_fork_join; }
void captureKktMatrices(std::vector<CapturedKkt>* sink) { entry::t_capture = sink; }

}  // namespace momentum::linear_solver

namespace ls = momentum::linear_solver;

extern "C" {

// Defaults: ICNTL(1..2) message streams (unused), CNTL(1) the pivot threshold (Ipopt sets it;
// Bunch–Kaufman inside each supernode takes none).
void ma27id_(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  icntl[0] = 6;
  icntl[1] = 6;
  cntl[0] = 0.1;
}

void ma27ad_(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep, int* /*iw1*/,
             int* nsteps, int* iflag, int* /*icntl*/, double* /*cntl*/, int* info, double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0;
  if (*n < 1 || *nz < 0) {
    info[0] = *n < 1 ? -1 : -2;
    info[1] = *n < 1 ? *n : *nz;
    return;
  }
  try {
    ls::entry::useOneBlasThread();
    const auto a = ls::analysisFor(*n, *nz, irn, icn, ls::hintedConstraintRows());
    ls::entry::writeKeep(*a, *n, ikeep);
    *nsteps = static_cast<int>(a->ordering.supernode_start.size()) - 1;
    info[4] = ls::entry::clampToInt(ls::entry::doublesNeeded(a->symbolic));
    info[5] = ls::entry::clampToInt(ls::entry::intsNeeded(a->symbolic));
    info[8] = ls::entry::clampToInt(a->symbolic.panel_begin.back());
    info[9] = ls::entry::clampToInt(ls::serializedSize(a->symbolic));
    *ops = a->symbolic.flops;
    *iflag = 0;
  } catch (const std::invalid_argument&) {
    info[0] = 1;  // an index out of range
  } catch (const std::exception&) {
    info[0] = -5;
  }
}

namespace {

// Puts the symbolic structure of the analysis `stamp` into IW (unless it is there) and views it.
// Returns MA27's INFO(1): 0, −3 / −4 with INFO(2) the size needed, −5.
// "There" means written into this IW since the analysis call whose generation IKEEP carries: Ipopt
// allocates a new IW after each analysis (uninitialised), and memory freed by an earlier solve of
// the same analysis can still hold a structure whose header checks but whose body other
// allocations have overwritten since (a daemon's two workers crashed in factorSupernode on such an
// IW under a 2,000-request flood, 3 runs in 3).
int viewSymbolic(int n, int nz, const int* irn, const int* icn, int stamp, const int* ikeep, std::span<int> iw, int la,
                 int* info, ls::SymbolicView& view) {
  const int generation = ls::entry::generationOf(n, ikeep);
  try {
    if (generation == 0 || ls::storedGeneration(iw) != generation || !ls::deserialize(iw, stamp, view)) {
      // IW is new memory: the structure comes from the cache, or is built again from IKEEP.
      const auto cached = ls::analysisWithStamp(stamp);
      const ls::Symbolic rebuilt =
          cached ? ls::Symbolic{} : ls::analyseSymbolic(n, nz, irn, icn, ls::entry::orderingFromKeep(n, ikeep));
      const ls::Symbolic& s = cached ? cached->symbolic : rebuilt;
      if (s.n != n || s.nz != nz) return -5;
      if (ls::entry::intsNeeded(s) > static_cast<std::int64_t>(iw.size())) {
        info[1] = ls::entry::clampToInt(ls::entry::intsNeeded(s));
        return -3;
      }
      ls::serialize(s, stamp, iw);
      ls::setGeneration(iw, generation);
      ls::deserialize(iw, stamp, view);
    }
  } catch (const std::exception&) {
    return -5;
  }
  const ls::DoubleLayout layout = ls::doubleLayout(ls::sizesOf(view));
  if (layout.total > la) {
    info[1] = ls::entry::clampToInt(layout.total);
    return -4;
  }
  return 0;
}

}  // namespace

void ma27bd_(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw, int* ikeep,
             int* nsteps, int* maxfrt, int* /*iw1*/, int* /*icntl*/, double* /*cntl*/, int* info) {
  std::fill(info, info + 20, 0);
  const std::span<int> iw_span(iw, static_cast<std::size_t>(std::max(*liw, 0)));
  ls::SymbolicView view{};
  if ((info[0] = viewSymbolic(*n, *nz, irn, icn, ikeep[2 * *n], ikeep, iw_span, *la, info, view)) != 0) return;
  if (ls::entry::t_capture != nullptr) {
    ls::entry::t_capture->push_back({*n, ls::hintedConstraintRows(), std::vector<int>(irn, irn + *nz),
                                     std::vector<int>(icn, icn + *nz), std::vector<double>(a, a + *nz)});
  }
  const ls::FactorResult r = ls::factorize(view, a, iw + view.ints, ls::hintedForkJoin());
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

void ma27cd_(int* n, double* a, int* /*la*/, int* iw, int* liw, double* w, int* /*maxfrt*/, double* rhs, int* /*iw1*/,
             int* /*nsteps*/, int* /*icntl*/, double* /*cntl*/) {
  const std::span<const int> in(iw, static_cast<std::size_t>(std::max(*liw, 0)));
  ls::SymbolicView view{};
  if (!ls::deserialize(in, ls::storedStamp(in), view) || view.n != *n) {
    // No factorization to solve with (cannot happen after a successful MA27BD): say so in the answer.
    std::fill(rhs, rhs + std::max(*n, 0), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  ls::solve(view, a, iw + view.ints, rhs, w, ls::hintedForkJoin());
}

}  // extern "C"
