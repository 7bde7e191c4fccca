#pragma once
// Shared fixtures of the tests: the built-in ballbot model and random states within its limits.
#include <cmath>
#include <random>

#include "momentum/model/model_loader.hpp"

namespace momentum::test {

inline const Model& ballbot() {
  static const Model model = loadModel(defaultModelConfigPath());
  return model;
}

struct State {
  VectorX q, qd, qdd;
};

inline State randomState(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = model.nq();
  State s{VectorX(n), VectorX(n), VectorX(n)};
  for (int k = 0; k < n; ++k) {
    const double lo = model.limits.q_lower[k], hi = model.limits.q_upper[k];
    if (std::isfinite(lo) && std::isfinite(hi)) {
      s.q[k] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
    } else {
      s.q[k] = 2.0 * unit(rng);
    }
    s.qd[k] = unit(rng);
    s.qdd[k] = 2.0 * unit(rng);
  }
  return s;
}

// Largest entry of |a - b|, relative to the largest entry of |b| (at least 1).
template <class A, class B>
double relativeError(const A& a, const B& b) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace momentum::test
