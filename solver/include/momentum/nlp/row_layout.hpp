#pragma once
// Where each constraint row lives in Ipopt's vector g: the twin of VariableLayout. Every constraint
// term owns one block of rows, either at every knot (k = 0..N) or on every interval (k = 1..N,
// between knots k − 1 and k). All knots' rows come first, knot by knot, then all intervals' rows;
// within a knot or interval the blocks follow in the order the terms were added.
namespace momentum {

struct RowBlock {
  int offset = 0;  // within one knot's (or one interval's) rows
  int size = 0;
  bool per_interval = false;
};

class RowLayout {
 public:
  explicit RowLayout(int knots) : knots_(knots) {}

  RowBlock addKnotBlock(int size) {
    const RowBlock block{knot_rows_, size, false};
    knot_rows_ += size;
    return block;
  }
  RowBlock addIntervalBlock(int size) {
    const RowBlock block{interval_rows_, size, true};
    interval_rows_ += size;
    return block;
  }

  int knots() const { return knots_; }
  int knotRows() const { return knot_rows_; }
  int intervalRows() const { return interval_rows_; }
  int size() const { return knots_ * knot_rows_ + (knots_ - 1) * interval_rows_; }
  // First row of `block` at knot k, or on interval k (1..N).
  int row(const RowBlock& block, int k) const {
    return block.per_interval ? knots_ * knot_rows_ + (k - 1) * interval_rows_ + block.offset
                              : k * knot_rows_ + block.offset;
  }

 private:
  int knots_;
  int knot_rows_ = 0;
  int interval_rows_ = 0;
};

}  // namespace momentum
