#pragma once
// The paper's tracking controller (section IV-B), one 2 ms tick at a time:
// - body: per horizontal axis a PD-PID cascade — the outer PD turns the ball's position and velocity
//   errors into a lean set-point around the planned lean, the inner PID drives the ball to hold it —
//   plus the plan's ball-drive input as feed-forward; yaw by PD;
// - arms: torque impedance, eq. (23): K_P e + K_D ė + G(q) from our model, plus the plan's
//   inverse-dynamics torques beyond gravity as feed-forward.
// A new plan (or the hold at a plan's end) takes over at once, its reference shifted to start from
// the last set-points and the shift decaying to zero over kBlendTime, so the set-points never jump. compute() allocates
// nothing and logs nothing.
#include <Eigen/Cholesky>

#include "momentum/controller/plan_reference.hpp"
#include "momentum/controller_config.pb.h"
#include "momentum/model/data.hpp"

namespace momentum::controller {

class TrackingController {
 public:
  TrackingController(const Model& model, const ControllerConfig& config);

  // How a new plan takes over. kBlend: its reference shifted to start from the last set-points, the
  // shift decaying over kBlendTime (a plan from elsewhere than where the robot stands). kJump: its
  // own reference at once (a re-plan from the robot's measured state already starts there, and a
  // blend would keep the set-points on the plan it replaces).
  enum class Switch { kBlend, kJump };
  // Follow `plan` from plant time `start` (the plan's t = 0). The reference must outlive its use.
  void follow(const PlanReference* plan, double start, Switch how = Switch::kBlend);
  // Balance in place at q (ball position, yaw and arms of q; the lean that balances is found by the loop).
  void hold(const VectorX& q);
  // Forgets plans, integrals and the clock (after the plant's clock restarts).
  void reset();
  // The actuator inputs for the measured state at plant time t.
  void compute(double t, const VectorX& q, const VectorX& qd, VectorX& u);

  // The reference used by the last compute() (q and q̇ in the planner's coordinates).
  const VectorX& referencePosition() const { return q_ref_; }
  const VectorX& referenceVelocity() const { return qd_ref_; }
  const PlanReference* plan() const { return plan_; }
  double planStart() const { return start_; }

  static constexpr double kBlendTime = 0.3;  // s

 private:
  void beginSwitch(double at);
  void sampleReference(double t);
  void balanceAxis(int axis, const AxisGains& g, double dt, const VectorX& q, const VectorX& qd, VectorX& u);

  const Model& model_;
  ControllerConfig config_;
  Data data_;
  VectorX arm_kp_, arm_kd_;  // per coordinate (zero for the base)

  const PlanReference* plan_ = nullptr;
  double start_ = 0.0;
  double switched_at_ = -1e9;
  bool from_plan_ = false;       // the switch left a plan (not the hold)
  bool offset_pending_ = false;  // the shift is taken at the first tick at or after switched_at_
  VectorX hold_q_;

  VectorX q_ref_, qd_ref_, u_ff_, q_prev_, qd_prev_, u_prev_, q_offset_, qd_offset_, u_offset_, gravity_;
  Eigen::LDLT<MatrixX> mass_ldlt_;
  MatrixX identity_, mass_inverse_;
  double integral_[2] = {0.0, 0.0};
  double last_t_ = -1.0;
};

}  // namespace momentum::controller
