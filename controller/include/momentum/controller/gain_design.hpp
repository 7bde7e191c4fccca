#pragma once
// Default balance gains from our model: each horizontal axis (ball position, lean) is linearized
// about the balanced neutral pose with the arms held, and a discrete LQR at the control rate gives a
// state feedback u = -K [x, θ, ẋ, θ̇]. A PD-PID cascade with inner_kp = K_θ, inner_kd = K_θ̇,
// outer_kp = K_x / K_θ and outer_kd = K_ẋ / K_θ is exactly that feedback (the integral is extra).
#include "momentum/controller_config.pb.h"
#include "momentum/model/model.hpp"

namespace momentum::controller {

struct LqrWeights {
  double position = 20.0;       // 1/m²
  double lean = 200.0;          // 1/rad²
  double velocity = 2.0;        // s²/m²
  double lean_rate = 2.0;       // s²/rad²
  double input = 1e-4;          // 1/N²
  double integral_ratio = 0.2;  // inner_ki = ratio · inner_kp (1/s)
};

BalanceGains designBalanceGains(const Model& model, double rate, const LqrWeights& weights = {});

// Arm impedance gains per joint (7, the same for both arms) for a closed-loop bandwidth ω (rad/s) and
// damping ratio ζ: K_P = ω² m, K_D = 2ζω m with m = 1 / (M⁻¹)_ii, the joint's inertia when every other
// coordinate moves freely. Diagonal gains sized by M_ii instead are unstable at 500 Hz: the distal
// joints' free inertia is up to 20 times smaller than M_ii.
ArmGains designArmGains(const Model& model, double bandwidth = 30.0, double damping = 1.0);

}  // namespace momentum::controller
