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

void variableScaling(const TypicalMagnitudes& typical, const VariableLayout& layout, double* x_scaling) {
  std::fill(x_scaling, x_scaling + layout.size(), 1.0);
  for (int k = 0; k < layout.knots(); ++k) {
    for (int j = 0; j < 3; ++j) {
      x_scaling[layout.force(k) + j] = 1.0 / typical.force;
      x_scaling[layout.momentum(k) + j] = 1.0 / typical.linear_momentum;
      x_scaling[layout.momentum(k) + 3 + j] = 1.0 / typical.angular_momentum;
      x_scaling[layout.momentumRate(k) + j] = 1.0 / typical.linear_momentum_rate;
      x_scaling[layout.momentumRate(k) + 3 + j] = 1.0 / typical.angular_momentum_rate;
    }
    x_scaling[layout.torqueZ(k)] = 1.0 / typical.contact_torque;
  }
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
