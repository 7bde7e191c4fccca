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
  constexpr double kMaxGradient = 100.0;  // Ipopt's nlp_scaling_max_gradient
  double largest = 0.0;
  for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(gradient[i] / x_scaling[i]));
  return largest > kMaxGradient ? kMaxGradient / largest : 1.0;
}

}  // namespace momentum
