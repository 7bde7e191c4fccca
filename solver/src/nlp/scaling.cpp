#include "momentum/nlp/scaling.hpp"

#include <algorithm>
#include <cmath>

namespace momentum {

TypicalMagnitudes::TypicalMagnitudes(const Model& model)
    : force(model.total_mass * model.gravity),
      linear_momentum(model.total_mass * 1.0),
      angular_momentum(10.0),
      linear_momentum_rate(model.total_mass * 1.0),
      angular_momentum_rate(10.0),
      contact_torque(10.0) {}

void knotVariableScaling(const TypicalMagnitudes& typical, const VariableLayout& layout, double* s) {
  std::fill(s, s + layout.perKnot(), 1.0);
  for (int j = 0; j < 3; ++j) {
    s[layout.force(0) + j] = 1.0 / typical.force;
    s[layout.momentum(0) + j] = 1.0 / typical.linear_momentum;
    s[layout.momentum(0) + 3 + j] = 1.0 / typical.angular_momentum;
    s[layout.momentumRate(0) + j] = 1.0 / typical.linear_momentum_rate;
    s[layout.momentumRate(0) + 3 + j] = 1.0 / typical.angular_momentum_rate;
  }
  s[layout.torqueZ(0)] = 1.0 / typical.contact_torque;
}

void variableScaling(const TypicalMagnitudes& typical, const VariableLayout& layout, double* x_scaling) {
  for (int k = 0; k < layout.knots(); ++k) knotVariableScaling(typical, layout, x_scaling + layout.knot(k));
}

double objectiveScaling(const double* gradient, const double* x_scaling, int n) {
  // Ipopt's rule (nlp_scaling_max_gradient) with 300 for its 100. Over the three experiments, each
  // re-planned warm after 8 goal moves of 4-10 cm: 134 warm iterations in all instead of 163 (100)
  // or 148 (500), and 30/22/18 cold instead of 30/23/21 (100).
  constexpr double kMaxGradient = 300.0;
  double largest = 0.0;
  for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(gradient[i] / x_scaling[i]));
  return largest > kMaxGradient ? kMaxGradient / largest : 1.0;
}

}  // namespace momentum
