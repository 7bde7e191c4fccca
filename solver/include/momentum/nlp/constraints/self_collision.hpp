#pragma once
// Self-collision (beyond the paper): at every knot, one row per group of the model's checked pairs
// of collision shapes (an arm and the base, or the two arms; Model::collision_pairs), the smooth
// minimum of their surface distances (algorithms/collision.hpp) at least the model's margin:
//   d_soft = m − ln Σ_i exp(−β (d_i − m)) / β,  m = min_i d_i,
// never above the closest pair's distance (so the margin holds for every pair) and within
// ln(n) / β of it when n pairs are equally close. One row a group instead of one a pair: with a
// row per pair (78 for the ballbot) the KKT systems grew by two thirds and each iteration took
// about four times as long. The exact Hessian differences the rows' gradient along q.
#include <vector>

#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class SelfCollisionConstraint final : public ConstraintTerm {
 public:
  explicit SelfCollisionConstraint(const Model& model);
  const char* name() const override { return "self_collision"; }
  int rows() const override { return static_cast<int>(groups_.size()); }
  void bounds(double* lower, double* upper) const override;
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  bool waivedAtStart() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
  // A group's distances change only with the coordinates that move one shape of a pair and not
  // the other: not with the base's, which carry both.
  bool sweptRowByRow() const override { return true; }
  bool rowMovesWith(int row, int coordinate) const override {
    return groups_[static_cast<size_t>(row)].moves_relative[static_cast<size_t>(coordinate)] != 0;
  }

  // 1/m: a pair 1 cm farther than the closest weighs e^-1.5 of it; two pairs equally close hold
  // d_soft 4.6 mm below their distance. base_goal (its left hand held off the body) took 35 / 11 /
  // 23 iterations cold / warm / along at 150, 34 / 13 / 47 at 100 and 40 / 13 / 54 at 500.
  static constexpr double kSharpness = 150.0;

 private:
  struct Group {
    std::vector<int> pairs;            // into Model::collision_pairs
    std::vector<int> columns;          // the coordinates that move any of them
    std::vector<char> moves_relative;  // per coordinate: moves one shape of a pair but not the other
  };
  // The group's smooth minimum; with add, also its gradient: add(coordinate, value) per pair and
  // coordinate (the same coordinate more than once).
  template <class Add>
  double smoothMinimum(const Data& data, const Group& group, Add add) const;

  const Model& model_;
  std::vector<Group> groups_;
};

}  // namespace momentum
