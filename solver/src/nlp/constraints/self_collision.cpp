#include "momentum/nlp/constraints/self_collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "momentum/algorithms/collision.hpp"

namespace momentum {
namespace {

constexpr int kMaxCoordinates = 64;  // calcDiff's gradient lives on the stack
constexpr int kMaxPairs = 1024;      // and a group's distances

}  // namespace

SelfCollisionConstraint::SelfCollisionConstraint(const Model& model) : model_(model) {
  if (model.nq() > kMaxCoordinates) throw std::invalid_argument("self-collision: more than 64 coordinates");
  if (model.collision_pairs.size() > kMaxPairs) throw std::invalid_argument("self-collision: more than 1024 pairs");
  std::map<std::pair<int, int>, size_t> group_of;
  for (size_t i = 0; i < model.collision_pairs.size(); ++i) {
    const CollisionPair& pair = model.collision_pairs[i];
    const std::pair<int, int> chains{model.collision_shapes[static_cast<size_t>(pair.first)].chain,
                                     model.collision_shapes[static_cast<size_t>(pair.second)].chain};
    const auto [it, added] = group_of.emplace(chains, groups_.size());
    if (added) groups_.emplace_back();
    groups_[it->second].pairs.push_back(static_cast<int>(i));
  }
  for (auto& group : groups_) {
    group.moves_relative.assign(static_cast<size_t>(model.nq()), 0);
    for (int j = 0; j < model.nq(); ++j) {
      for (int p : group.pairs) {
        const CollisionPair& pair = model.collision_pairs[static_cast<size_t>(p)];
        const bool first = model.isAncestorOrSelf(j, model.collision_shapes[static_cast<size_t>(pair.first)].body);
        const bool second = model.isAncestorOrSelf(j, model.collision_shapes[static_cast<size_t>(pair.second)].body);
        if (first != second) group.moves_relative[static_cast<size_t>(j)] = 1;
      }
      if (std::any_of(group.pairs.begin(), group.pairs.end(),
                      [&](int p) { return movesPair(model, model.collision_pairs[static_cast<size_t>(p)], j); })) {
        group.columns.push_back(j);
      }
    }
  }
}

template <class Add>
double SelfCollisionConstraint::smoothMinimum(const Data& data, const Group& group, Add add) const {
  std::array<double, kMaxPairs> distance{};
  const size_t n = group.pairs.size();
  double closest = kInfinity;
  for (size_t i = 0; i < n; ++i) {
    distance[i] = collisionDistance(model_, data, model_.collision_pairs[static_cast<size_t>(group.pairs[i])]);
    closest = std::min(closest, distance[i]);
  }
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) sum += std::exp(-kSharpness * (distance[i] - closest));
  if constexpr (!std::is_same_v<Add, std::nullptr_t>) {
    for (size_t i = 0; i < n; ++i) {
      const double weight = std::exp(-kSharpness * (distance[i] - closest)) / sum;
      if (weight < 1e-12) continue;  // farther than 18 cm beyond the closest: below any tolerance
      const CollisionPair& pair = model_.collision_pairs[static_cast<size_t>(group.pairs[i])];
      CollisionWitness witness;
      collisionDistance(model_, data, pair, &witness);
      for (int j : group.columns) {
        if (movesPair(model_, pair, j)) add(j, weight * collisionDistanceDerivative(model_, data, pair, witness, j));
      }
    }
  }
  return closest - std::log(sum) / kSharpness;
}

void SelfCollisionConstraint::bounds(double* lower, double* upper) const {
  for (int i = 0; i < rows(); ++i) {
    lower[i] = model_.collision_margin;
    upper[i] = kIpoptInfinity;
  }
}

void SelfCollisionConstraint::rowScaling(const TypicalMagnitudes&, double* scaling) const {
  // Distances of a few centimetres to decimetres, in units of 10 cm.
  for (int i = 0; i < rows(); ++i) scaling[i] = 10.0;
}

void SelfCollisionConstraint::calc(const TermContext& c, int k, double* g) const {
  const Data& data = c.eval.knot(k).data;
  for (int i = 0; i < rows(); ++i) g[i] = smoothMinimum(data, groups_[static_cast<size_t>(i)], nullptr);
}

void SelfCollisionConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const Data& data = c.eval.knot(k).data;
  const int q = c.layout.q(k);
  for (int i = 0; i < rows(); ++i) {
    const Group& group = groups_[static_cast<size_t>(i)];
    std::array<double, kMaxCoordinates> gradient{};
    smoothMinimum(data, group, [&](int j, double v) { gradient[static_cast<size_t>(j)] += v; });
    for (int j : group.columns) emit(i, q + j, gradient[static_cast<size_t>(j)]);
  }
}

void SelfCollisionConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  for (int i = 0; i < rows(); ++i) {
    if (lambda[i] == 0.0) continue;
    smoothMinimum(kk.data, groups_[static_cast<size_t>(i)], [&](int j, double v) { grad[j] += lambda[i] * v; });
  }
}

}  // namespace momentum
