#pragma once
// The typical size of each decision variable and constraint row, so that Ipopt works on numbers of
// order one. Unscaled, the contact force is about m g ≈ 1000 N while the joint angles are below
// 1 rad, and the friction row is in N²: Ipopt's gradient-based scaling only shrinks rows, never
// variables, and on this problem it needed 41–46 iterations for what user scaling does in 20–31.
#include "momentum/model/model.hpp"
#include "momentum/nlp/variable_layout.hpp"

namespace momentum {

struct TypicalMagnitudes {
  explicit TypicalMagnitudes(const Model& model);
  double force;                  // N: the robot's weight, carried by the contact
  double linear_momentum;        // kg m/s: the whole robot at 1 m/s
  double angular_momentum;       // N m s: the body's lean inertia at about 0.5 rad/s
  double linear_momentum_rate;   // N: the whole robot at 1 m/s²
  double angular_momentum_rate;  // N m
  double contact_torque;         // N m: the floor's reaction to the yaw motor
};

// Ipopt's x_scaling: 1 / typical size per variable (1 for angles, lengths and their rates).
void variableScaling(const TypicalMagnitudes& typical, const VariableLayout& layout, double* x_scaling);
// The same for the variables of one knot (VariableLayout::perKnot() entries).
void knotVariableScaling(const TypicalMagnitudes& typical, const VariableLayout& layout, double* knot_scaling);

// The objective's scaling by Ipopt's gradient-based rule (largest scaled gradient entry at most
// 300; Ipopt's default is 100), on the variable-scaled gradient at the given point.
double objectiveScaling(const double* gradient, const double* x_scaling, int n);

}  // namespace momentum
