#include "supernodal_ldlt.hpp"

#include "bunch_kaufman.hpp"

#include <cblas.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>

extern "C" void dsytrf_rk_(const char* uplo, const int* n, double* a, const int* lda, double* e, int* ipiv,
                           double* work, const int* lwork, int* info, std::size_t uplo_len);

namespace momentum::linear_solver {

namespace {

constexpr int kLapackBlock = 64;         // dsytrf_rk's work per column of the block
constexpr double kStaticPivot = 1e-8;    // in the scaled matrix, whose columns peak at about 1
constexpr int kInlineUpdateColumns = 8;  // supernodes this narrow update their ancestors without BLAS
// Diagonal blocks this narrow are factorized by bunchKaufman (2.8 -> 2.7 ms a factorization on two
// threads; at 64 columns the separator's block still went to LAPACK), wider ones by LAPACK's
// blocked dsytrf_rk, whose unblocked part is the same algorithm through a BLAS call per column.
constexpr int kOwnPivotingColumns = 128;

int columns(const SymbolicView& s, int t) { return s.super_begin[t + 1] - s.super_begin[t]; }
int rowCount(const SymbolicView& s, int t) { return s.row_begin[t + 1] - s.row_begin[t]; }

// Applies dsytrf_rk's interchanges (as Pᵀ) to the columns of a column-major block.
void swapColumns(const int* ipiv, int nc, double* block, int rows, int ld) {
  for (int k = 0; k < nc; ++k) {
    const int kp = std::abs(ipiv[k]) - 1;
    if (kp != k)
      cblas_dswap(rows, block + static_cast<std::ptrdiff_t>(ld) * k, 1, block + static_cast<std::ptrdiff_t>(ld) * kp,
                  1);
  }
}

// 1 / det of a 2 × 2 pivot [d e; e c]; 0 for a singular or non-finite one (counted as rank
// deficiency), which then passes nothing on instead of infinities.
double inverseDeterminant(double d, double c, double e) {
  const double det = d * c - e * e;
  return det != 0.0 && std::isfinite(det) ? 1.0 / det : 0.0;
}

// (u, v) ← (u, v) [d e; e c]⁻¹, with inv from inverseDeterminant.
void applyTwoByTwoInverse(double d, double c, double e, double inv, double& u, double& v) {
  const double u0 = u, v0 = v;
  u = (c * u0 - e * v0) * inv;
  v = (d * v0 - e * u0) * inv;
}

}  // namespace

FactorSizes sizesOf(const Symbolic& s) {
  const int nsuper = static_cast<int>(s.super_begin.size()) - 1;
  const std::int64_t total = s.panel_begin[nsuper];
  const bool parts = hasTwoParts(s.part_end);
  return {s.n, s.nz, s.max_nb, s.max_nc, s.max_update, total, parts, parts ? total - s.panel_begin[s.part_end[1]] : 0};
}

FactorSizes sizesOf(const SymbolicView& s) {
  const bool parts = hasTwoParts(s.part_end);
  return {s.n,          s.nz,          s.max_nb, s.max_nc,
          s.max_update, s.panel_total, parts,    parts ? s.panel_total - s.panel_begin[s.part_end[1]] : 0};
}

DoubleLayout doubleLayout(const FactorSizes& z) {
  const std::int64_t wide = static_cast<std::int64_t>(z.max_nb) * z.max_nc;
  const std::int64_t lapack = static_cast<std::int64_t>(kLapackBlock) * std::max(z.max_nc, 1);
  const bool parts = z.parts;
  DoubleLayout l{};
  l.panels = z.nz;
  l.offdiag = l.panels + z.panel_total;
  l.colmax = l.offdiag + z.n;
  l.scaling = l.colmax + z.n;
  l.wide = l.scaling + z.n;
  l.update = l.wide + wide;
  l.lapack = l.update + z.max_update;
  l.solve = l.lapack + lapack;
  l.wide1 = l.solve + z.n;
  l.update1 = l.wide1 + (parts ? wide : 0);
  l.lapack1 = l.update1 + (parts ? z.max_update : 0);
  l.colmax1 = l.lapack1 + (parts ? lapack : 0);
  l.rest_copy = l.colmax1 + (parts ? z.n : 0);
  l.total = l.rest_copy + z.rest_panels;
  return l;
}

namespace {

// One thread's share of a factorization: its scratch space, and where its updates of the
// supernodes from `redirect_from` on go (rest_copy, laid out like their panels; null: in place).
struct Worker {
  double* wide;
  double* update;
  double* lapack_work;
  int redirect_from;
  double* rest_copy;
  FactorResult result{0, 0, 0};
};

// Factorizes supernode t and sends its updates to its ancestors.
void factorSupernode(const SymbolicView& s, int t, double* panels, double* offdiag, const double* colmax, int* ipiv,
                     Worker& worker) {
  FactorResult& result = worker.result;
  double* wide = worker.wide;
  double* update = worker.update;
  double* lapack_work = worker.lapack_work;
  const int c0 = s.super_begin[t];
  const int nc = columns(s, t), nr = rowCount(s, t), nb = nr - nc;
  double* p = panels + s.panel_begin[t];
  int* piv = ipiv + c0;
  double* e = offdiag + c0;
  if (nc == 1) {
    // A third of the supernodes are one column: its pivot is its diagonal.
    piv[0] = 1;
    e[0] = 0.0;
  } else if (nc <= kOwnPivotingColumns) {
    bunchKaufman(p, nc, nr, piv, e);
  } else {
    const int lwork = kLapackBlock * nc;
    int info = 0;
    dsytrf_rk_("L", &nc, p, &nr, e, piv, lapack_work, &lwork, &info, 1);
  }

  // L21 D = A21 P L11⁻ᵀ, in the panel for now.
  double* below = p + nc;
  if (nb > 0 && nc > 1) {
    swapColumns(piv, nc, below, nb, nr);
    if (nc <= kInlineUpdateColumns) {
      // below ← below L11⁻ᵀ, column by column (L11 unit lower).
      for (int k = 1; k < nc; ++k) {
        double* bk = below + static_cast<std::ptrdiff_t>(nr) * k;
        for (int j = 0; j < k; ++j) {
          const double lkj = p[k + static_cast<std::ptrdiff_t>(nr) * j];
          if (lkj == 0.0) continue;
          const double* bj = below + static_cast<std::ptrdiff_t>(nr) * j;
          for (int i = 0; i < nb; ++i) bk[i] -= bj[i] * lkj;
        }
      }
    } else {
      cblas_dtrsm(CblasColMajor, CblasRight, CblasLower, CblasTrans, CblasUnit, nb, nc, 1.0, p, nr, below, nr);
    }
  }

  // Inertia and rank from D. A zero 1 × 1 pivot whose column goes on below the supernode is not a
  // zero of the matrix: its partner is an ancestor's row, where MA27 or MUMPS would delay it to.
  // It becomes a static pivot instead, small and positive: the inertia of [ε a; a c] is one
  // positive and one negative eigenvalue, as is that of [0 a; a c], and the error ε makes is
  // Ipopt's iterative refinement's to remove.
  // The input magnitude of the column the interchanges brought to each place (0: a zero column).
  double* scale = lapack_work;
  for (int k = 0; k < nc; ++k) scale[k] = colmax[c0 + k];
  for (int k = 0; k < nc; ++k) {
    const int kp = std::abs(piv[k]) - 1;
    if (kp != k) std::swap(scale[k], scale[kp]);
  }
  for (int k = 0; k < nc; ++k) {
    double& d = p[k + static_cast<std::ptrdiff_t>(nr) * k];
    if (piv[k] > 0) {
      if (d == 0.0 && nb > 0 && scale[k] > 0.0) {
        const double* column = below + static_cast<std::ptrdiff_t>(nr) * k;
        if (std::any_of(column, column + nb, [](double v) { return v != 0.0; })) {
          d = kStaticPivot;
          ++result.static_pivots;
        }
      }
      if (!std::isfinite(d) || d == 0.0) {
        --result.rank;
      } else if (d < 0) {
        ++result.negative_eigenvalues;
      }
    } else {
      const double c = p[k + 1 + static_cast<std::ptrdiff_t>(nr) * (k + 1)];
      const double det = d * c - e[k] * e[k];
      if (!std::isfinite(det) || det == 0.0) {
        result.rank -= 2;
      } else if (det < 0) {
        ++result.negative_eigenvalues;
      } else if (d + c < 0) {
        result.negative_eigenvalues += 2;
      }
      ++k;
    }
  }
  if (nb == 0) return;

  // Keep L21 D in `wide` for the updates, and turn the panel into L21.
  for (int j = 0; j < nc; ++j) {
    std::memcpy(wide + static_cast<std::ptrdiff_t>(nb) * j, below + static_cast<std::ptrdiff_t>(nr) * j,
                sizeof(double) * nb);
  }
  for (int k = 0; k < nc; ++k) {
    double* x = below + static_cast<std::ptrdiff_t>(nr) * k;
    if (piv[k] > 0) {
      // A zero pivot left (rank deficiency, counted above) passes nothing on, not infinities.
      const double d = p[k + static_cast<std::ptrdiff_t>(nr) * k];
      const double inv = d != 0.0 && std::isfinite(d) ? 1.0 / d : 0.0;
      for (int i = 0; i < nb; ++i) x[i] *= inv;
    } else {
      double* y = x + nr;
      const double d = p[k + static_cast<std::ptrdiff_t>(nr) * k];
      const double c = p[k + 1 + static_cast<std::ptrdiff_t>(nr) * (k + 1)];
      const double inv = inverseDeterminant(d, c, e[k]);
      for (int i = 0; i < nb; ++i) applyTwoByTwoInverse(d, c, e[k], inv, x[i], y[i]);
      ++k;
    }
  }

  // Fan out: for each ancestor whose columns hold rows of this one, (L21 D) L21ᵀ on its rows.
  auto target_panel = [&](int target) {
    return target >= worker.redirect_from
               ? worker.rest_copy + (s.panel_begin[target] - s.panel_begin[worker.redirect_from])
               : panels + s.panel_begin[target];
  };
  for (int g = s.group_begin[t]; g < s.group_begin[t + 1]; ++g) {
    const int first = s.groups[3 * g], last = s.groups[3 * g + 1], target = s.groups[3 * g + 2];
    const int m = nb - first, w = last - first;
    const int* rel = s.relind + s.relind_begin[g];
    const int tnr = rowCount(s, target);
    double* tp = target_panel(target);
    if (nc <= kInlineUpdateColumns) {
      // Few columns: the products summed in place, straight into the target. A BLAS call's
      // overhead (argument checks, OpenBLAS's buffer lock, which two threads factorizing at once
      // contend for) outweighs a rank-1 to rank-8 update.
      for (int j = 0; j < w; ++j) {
        double* tcol = tp + static_cast<std::ptrdiff_t>(tnr) * rel[j];
        for (int k = 0; k < nc; ++k) {
          const double ljk = below[first + j + static_cast<std::ptrdiff_t>(nr) * k];
          if (ljk == 0.0) continue;
          const double* wk = wide + static_cast<std::ptrdiff_t>(nb) * k + first;
          for (int i = j; i < m; ++i) tcol[rel[i]] -= wk[i] * ljk;
        }
      }
      continue;
    }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasTrans, m, w, nc, 1.0, wide + first, nb, below + first, nr, 0.0,
                update, m);
    for (int j = 0; j < w; ++j) {
      double* tcol = tp + static_cast<std::ptrdiff_t>(tnr) * rel[j];
      const double* ucol = update + static_cast<std::ptrdiff_t>(m) * j;
      for (int i = j; i < m; ++i) tcol[rel[i]] -= ucol[i];
    }
  }
}

void factorRange(const SymbolicView& s, int begin, int end, double* panels, double* offdiag, const double* colmax,
                 int* ipiv, Worker& w) {
  for (int t = begin; t < end; ++t) factorSupernode(s, t, panels, offdiag, colmax, ipiv, w);
}

}  // namespace

namespace {

// The largest magnitude in each row and column of the entries at positions [begin, end).
void columnMaxima(const SymbolicView& s, const double* a, int begin, int end, double* colmax) {
  std::fill(colmax, colmax + s.n, 0.0);
  for (int p = begin; p < end; ++p) {
    const double v = std::abs(a[s.entry_index[p]]);
    double& row = colmax[s.entry_row[p]];
    double& col = colmax[s.entry_col[p]];
    row = std::max(row, v);
    col = std::max(col, v);
  }
}

// Zeroes the panels of supernodes [t0, t1) and adds the scaled entries at positions [begin, end),
// theirs, into them, in the order of the panels (duplicates sum, as MA27 does).
void assemble(const SymbolicView& s, const double* a, const double* scaling, int t0, int t1, int begin, int end,
              double* panels) {
  std::fill(panels + s.panel_begin[t0], panels + s.panel_begin[t1], 0.0);
  for (int p = begin; p < end; ++p) {
    panels[s.entry_dest[p]] += a[s.entry_index[p]] * scaling[s.entry_row[p]] * scaling[s.entry_col[p]];
  }
}

// The symmetric scaling D A D from the column maxima (Ruiz's equilibration in the max norm, one
// pass): the diagonal of an interior-point KKT matrix spans 1e-8 to 1e8 near the solution, and
// Bunch–Kaufman's pivot choices inside a supernode, which cannot be delayed to its parent, are only
// as good as the matrix's scaling. Without it, warm re-plans took 1.3–1.9× the iterations they
// take with MUMPS (which scales). The inertia of D A D is that of A. After it every column's
// largest entry is about 1; colmax keeps the input's, so that a column of zeros stays recognisable.
void scalingFrom(int n, const double* colmax, double* scaling) {
  for (int i = 0; i < n; ++i) {
    scaling[i] = colmax[i] > 0.0 && std::isfinite(colmax[i]) ? 1.0 / std::sqrt(colmax[i]) : 1.0;
  }
}

}  // namespace

FactorResult factorize(const SymbolicView& s, double* a, int* ipiv, ForkJoin fork_join) {
  const DoubleLayout l = doubleLayout(sizesOf(s));
  double* panels = a + l.panels;
  double* offdiag = a + l.offdiag;
  double* colmax = a + l.colmax;
  double* scaling = a + l.scaling;  // by new index
  Worker main{a + l.wide, a + l.update, a + l.lapack, s.nsuper, nullptr};
  const int p1 = s.part_end[1];
  if (fork_join.run == nullptr || !hasTwoParts(s.part_end)) {
    columnMaxima(s, a, 0, s.nz, colmax);
    scalingFrom(s.n, colmax, scaling);
    assemble(s, a, scaling, 0, s.nsuper, 0, s.nz, panels);
    factorRange(s, 0, s.nsuper, panels, offdiag, colmax, ipiv, main);
    main.result.rank += s.n;
    return main.result;
  }

  // Two threads: the column maxima of each half of the entries; then each part assembled and
  // factorized at once, part 1 sending its updates of the supernodes after the parts to their
  // copy, added before those are factorized here.
  Worker second{a + l.wide1, a + l.update1, a + l.lapack1, p1, a + l.rest_copy};
  struct Context {
    const SymbolicView& s;
    double *a, *panels, *offdiag, *colmax, *colmax1, *scaling;
    int* ipiv;
    Worker* workers[2];
    bool maxima;  // the phase: column maxima, or the parts
  } c{s, a, panels, offdiag, colmax, a + l.colmax1, scaling, ipiv, {&main, &second}, true};
  const ForkJoin::Task task = [](void* context, int part) {
    auto& x = *static_cast<Context*>(context);
    const SymbolicView& v = x.s;
    if (x.maxima) {
      const int half = v.nz / 2;
      columnMaxima(v, x.a, part == 0 ? 0 : half, part == 0 ? half : v.nz, part == 0 ? x.colmax : x.colmax1);
      return;
    }
    const int t0 = part == 0 ? 0 : v.part_end[0], t1 = v.part_end[part];
    const int e0 = part == 0 ? 0 : v.entry_part_end[0], e1 = v.entry_part_end[part];
    assemble(v, x.a, x.scaling, t0, t1, e0, e1, x.panels);
    factorRange(v, t0, t1, x.panels, x.offdiag, x.colmax, x.ipiv, *x.workers[part]);
  };
  fork_join.run(fork_join.owner, task, &c);
  for (int i = 0; i < s.n; ++i) colmax[i] = std::max(colmax[i], c.colmax1[i]);
  scalingFrom(s.n, colmax, scaling);
  // The supernodes after the parts first: part 0 sends its updates straight into their panels.
  assemble(s, a, scaling, p1, s.nsuper, s.entry_part_end[1], s.nz, panels);
  const std::int64_t rest_begin = s.panel_begin[p1], rest_size = s.panel_total - rest_begin;
  std::fill(second.rest_copy, second.rest_copy + rest_size, 0.0);
  c.maxima = false;
  fork_join.run(fork_join.owner, task, &c);
  for (std::int64_t i = 0; i < rest_size; ++i) panels[rest_begin + i] += second.rest_copy[i];
  factorRange(s, p1, s.nsuper, panels, offdiag, colmax, ipiv, main);
  main.result.negative_eigenvalues += second.result.negative_eigenvalues;
  main.result.rank += second.result.rank + s.n;
  main.result.static_pivots += second.result.static_pivots;
  return main.result;
}

namespace {

// One thread's share of a solve: its gather space, and where its updates of rows from
// `redirect_from` on go (rest_y, by row − redirect_from; null: in place).
struct SolveWorker {
  double* gather;
  int redirect_from;
  double* rest_y;
};

// L z = y and then D w = z over supernodes [begin, end), in place in y.
void forwardRange(const SymbolicView& s, const double* panels, const double* offdiag, const int* ipiv, double* y,
                  int begin, int end, const SolveWorker& w) {
  for (int t = begin; t < end; ++t) {
    const int c0 = s.super_begin[t];
    const int nc = columns(s, t), nr = rowCount(s, t), nb = nr - nc;
    const double* p = panels + s.panel_begin[t];
    const int* piv = ipiv + c0;
    double* ys = y + c0;
    for (int k = 0; k < nc; ++k) {
      const int kp = std::abs(piv[k]) - 1;
      if (kp != k) std::swap(ys[k], ys[kp]);
    }
    // The triangular solve and the product below inline: BLAS's per-call overhead (and OpenBLAS's
    // lock, contended by two threads) outweighs the few hundred flops of most supernodes.
    for (int j = 0; j < nc; ++j) {
      const double* col = p + static_cast<std::ptrdiff_t>(nr) * j;
      const double yj = ys[j];
      if (yj == 0.0) continue;
      for (int i = j + 1; i < nc; ++i) ys[i] -= col[i] * yj;
    }
    if (nb > 0) {
      std::fill(w.gather, w.gather + nb, 0.0);
      for (int k = 0; k < nc; ++k) {
        const double* col = p + nc + static_cast<std::ptrdiff_t>(nr) * k;
        const double yk = ys[k];
        if (yk == 0.0) continue;
        for (int i = 0; i < nb; ++i) w.gather[i] += col[i] * yk;
      }
      const int* below = s.rows + s.row_begin[t] + nc;
      for (int i = 0; i < nb; ++i) {
        const int r = below[i];
        (r >= w.redirect_from ? w.rest_y[r - w.redirect_from] : y[r]) -= w.gather[i];
      }
    }
    // This supernode's rows are final: D's block on them.
    for (int k = 0; k < nc; ++k) {
      const double d = p[k + static_cast<std::ptrdiff_t>(nr) * k];
      if (piv[k] > 0) {
        ys[k] = d != 0.0 ? ys[k] / d : 0.0;
      } else {
        const double c = p[k + 1 + static_cast<std::ptrdiff_t>(nr) * (k + 1)];
        const double e = offdiag[c0 + k];
        applyTwoByTwoInverse(d, c, e, inverseDeterminant(d, c, e), ys[k], ys[k + 1]);
        ++k;
      }
    }
  }
}

// Lᵀ x = w over supernodes [begin, end), last first, in place in y.
void backwardRange(const SymbolicView& s, const double* panels, const int* ipiv, double* y, int begin, int end,
                   double* gather) {
  for (int t = end - 1; t >= begin; --t) {
    const int c0 = s.super_begin[t];
    const int nc = columns(s, t), nr = rowCount(s, t), nb = nr - nc;
    const double* p = panels + s.panel_begin[t];
    const int* piv = ipiv + c0;
    double* ys = y + c0;
    if (nb > 0) {
      const int* below = s.rows + s.row_begin[t] + nc;
      for (int i = 0; i < nb; ++i) gather[i] = y[below[i]];
      for (int k = 0; k < nc; ++k) {
        const double* col = p + nc + static_cast<std::ptrdiff_t>(nr) * k;
        double dot = 0.0;
        for (int i = 0; i < nb; ++i) dot += col[i] * gather[i];
        ys[k] -= dot;
      }
    }
    for (int j = nc - 1; j >= 0; --j) {
      const double* col = p + static_cast<std::ptrdiff_t>(nr) * j;
      double dot = 0.0;
      for (int i = j + 1; i < nc; ++i) dot += col[i] * ys[i];
      ys[j] -= dot;
    }
    for (int k = nc - 1; k >= 0; --k) {
      const int kp = std::abs(piv[k]) - 1;
      if (kp != k) std::swap(ys[k], ys[kp]);
    }
  }
}

}  // namespace

void solve(const SymbolicView& s, double* a, const int* ipiv, double* rhs, double* gather, ForkJoin fork_join) {
  const DoubleLayout l = doubleLayout(sizesOf(s));
  const double* panels = a + l.panels;
  const double* offdiag = a + l.offdiag;
  double* y = a + l.solve;
  const double* scaling = a + l.scaling;
  // A = D⁻¹ (D A D) D⁻¹: x = D (D A D)⁻¹ D b.
  for (int k = 0; k < s.n; ++k) y[k] = rhs[s.perm[k]] * scaling[k];

  const int p1 = s.part_end[1];
  const SolveWorker main{gather, s.n, nullptr};
  if (fork_join.run == nullptr || !hasTwoParts(s.part_end)) {
    forwardRange(s, panels, offdiag, ipiv, y, 0, s.nsuper, main);
    backwardRange(s, panels, ipiv, y, 0, s.nsuper, gather);
  } else {
    // The parts at once, forward (part 1's updates of the rows after the parts summed apart, then
    // added) and, after the rest both ways, backward (each part reads only its rows and the rest's).
    const int rest_row = s.super_begin[p1];
    const SolveWorker second{a + l.wide1, rest_row, a + l.rest_copy};
    std::fill(second.rest_y, second.rest_y + (s.n - rest_row), 0.0);
    struct Context {
      const SymbolicView& s;
      const double *panels, *offdiag;
      const int* ipiv;
      double* y;
      const SolveWorker* workers[2];
      bool forward;
    } c{s, panels, offdiag, ipiv, y, {&main, &second}, true};
    const ForkJoin::Task task = [](void* context, int part) {
      const auto& x = *static_cast<const Context*>(context);
      const int begin = part == 0 ? 0 : x.s.part_end[0], end = x.s.part_end[part];
      if (x.forward) {
        forwardRange(x.s, x.panels, x.offdiag, x.ipiv, x.y, begin, end, *x.workers[part]);
      } else {
        backwardRange(x.s, x.panels, x.ipiv, x.y, begin, end, x.workers[part]->gather);
      }
    };
    fork_join.run(fork_join.owner, task, &c);
    for (int r = rest_row; r < s.n; ++r) y[r] += second.rest_y[r - rest_row];
    forwardRange(s, panels, offdiag, ipiv, y, p1, s.nsuper, main);
    backwardRange(s, panels, ipiv, y, p1, s.nsuper, gather);
    c.forward = false;
    fork_join.run(fork_join.owner, task, &c);
  }
  for (int k = 0; k < s.n; ++k) rhs[s.perm[k]] = y[k] * scaling[k];
}

}  // namespace momentum::linear_solver
