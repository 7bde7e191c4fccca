#pragma once
// The symbolic half of our supernodal LDLᵀ: where every entry of the factor lives.
//
// Columns are numbered in the elimination order (the "new" index). A supernode is a run of
// consecutive columns sharing one row structure; it is stored as one dense column-major panel of
// nr × nc doubles (its nc own columns first, then the nb = nr − nc rows below them). Everything here
// is plain int arrays so that it can live in the integer workspace its caller owns (the MA27
// interface keeps it in IW, Ipopt's array): the factorization then needs no memory of its own.
#include <cstdint>
#include <span>
#include <vector>

namespace momentum::linear_solver {

// The elimination order and the supernode partition, as the ordering step chose them.
struct Ordering {
  std::vector<int> perm;             // new index → original index (0-based)
  std::vector<int> supernode_start;  // first new column of each supernode, then n
  // Supernodes [0, part_end[0]) and [part_end[0], part_end[1]) are two unions of whole subtrees of
  // the elimination tree, which can be factorized at once; the supernodes after them are their
  // ancestors. {0, 0}: no such parts.
  int part_end[2] = {0, 0};
};

// Whether part_end (of an Ordering, Symbolic or SymbolicView) holds two non-empty parts.
inline bool hasTwoParts(const int* part_end) { return part_end[0] > 0 && part_end[0] < part_end[1]; }

// One update from a supernode to one of its ancestors: the rows [first, last) of the supernode's
// below-diagonal part are columns of `target`; the update touches rows [first, nb) of the source.
struct UpdateGroup {
  int first;
  int last;
  int target;
};

// The symbolic factorization, as vectors (built once per sparsity pattern).
struct Symbolic {
  int n = 0;
  int nz = 0;
  std::vector<int> perm, iperm;
  std::vector<int> super_begin;  // nsuper + 1
  std::vector<int> row_begin;    // nsuper + 1, into rows
  std::vector<int> rows;         // new indices, own columns first, then sorted rows below
  std::vector<int> panel_begin;  // nsuper + 1, offsets of the panels (doubles)
  // The input entries in the order of their offsets in the panels (so that assembling them writes
  // the panels in order, and each part's entries are a range): per position, the offset, the
  // entry's index in the input, its new row and column.
  std::vector<int> entry_dest, entry_index, entry_row, entry_col;
  int entry_part_end[2] = {0, 0};  // positions where part 1's entries and the rest's begin
  std::vector<int> group_begin;    // nsuper + 1, into groups
  std::vector<UpdateGroup> groups;
  std::vector<int> relind_begin;  // per group + 1, into relind
  std::vector<int> relind;        // per group, rows [first, nb) as local rows of the target
  int max_nr = 0, max_nc = 0, max_nb = 0, max_update = 0;
  int part_end[2] = {0, 0};  // as in Ordering
  double flops = 0;          // of one factorization
};

// Builds the symbolic factorization of the pattern (1-based triplets, either triangle, duplicates
// allowed) in the given order. Throws std::invalid_argument on an index out of range.
Symbolic analyseSymbolic(int n, int nz, const int* irn, const int* icn, const Ordering& ordering);

// A read-only view of a Symbolic as it is laid out in an int array.
struct SymbolicView {
  int ints;  // its size in the array
  int n, nz, nsuper, ngroups;
  int max_nr, max_nc, max_nb, max_update;
  int part_end[2];
  std::int64_t panel_total;
  const int* perm;
  const int* super_begin;
  const int* row_begin;
  const int* rows;
  const int* panel_begin;
  const int* entry_dest;
  const int* entry_index;
  const int* entry_row;
  const int* entry_col;
  int entry_part_end[2];
  const int* group_begin;
  const int* groups;  // 3 ints each: first, last, target
  const int* relind_begin;
  const int* relind;
};

// Ints needed to store `s` in an array (header included).
std::int64_t serializedSize(const Symbolic& s);
// Writes `s` into `out` (serializedSize(s) ints), stamped with `stamp`: the analysis it belongs to.
void serialize(const Symbolic& s, int stamp, std::span<int> out);
// The view of an array written by serialize with that stamp, or false when the array holds
// something else (another analysis's structure, or memory never written).
bool deserialize(std::span<const int> in, int stamp, SymbolicView& view);
// The stamp an array written by serialize carries (0 when it is too short to carry one).
int storedStamp(std::span<const int> in);
// The generation an array written by serialize carries (set with setGeneration; 0 when none):
// which analysis call (MA27AD) it was written after, so that a structure left in reused memory by
// an earlier one is not taken for this one's.
int storedGeneration(std::span<const int> in);
void setGeneration(std::span<int> out, int generation);

}  // namespace momentum::linear_solver
