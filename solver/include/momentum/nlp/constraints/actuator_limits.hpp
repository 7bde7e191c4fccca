#pragma once
// Actuator limits (beyond the paper), one row per actuator input per knot, u within ±u_max: the
// inputs that produce the full model's inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + G(q) on the
// actuated coordinates (actuatorInputs): the ball drive's force f = τ_ball (N, against the model
// config's ball_drive_force), the yaw motor's torque τ_yaw less the drive's reaction on yaw
// (against yaw_torque), the arm torques τ_arm (against the URDF's efforts). The exact Hessian
// differences their gradient along q, as the kinematic rows'.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class ActuatorLimitConstraint final : public ConstraintTerm {
 public:
  explicit ActuatorLimitConstraint(const Model& model);
  const char* name() const override { return "actuator_limits"; }
  int rows() const override { return static_cast<int>(limit_.size()); }
  void bounds(double* lower, double* upper) const override;
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  bool throughAcceleration() const override { return true; }
  bool throughInverseDynamics() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
  void addInverseDynamicsWeights(const Eigen::Ref<const VectorX>& q, const double* lambda,
                                 double* per_coordinate) const override;
  void addInverseDynamicsWeightGradient(const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& tau,
                                        const double* lambda, double* grad) const override;

 private:
  // λᵀ u as weights on τ's coordinates, add(coordinate, weight): each input its own coordinate,
  // and the yaw row also the ball rows (the drive's reaction on yaw), at the lean angles of q.
  template <class Add>
  void forEachWeight(const Eigen::Ref<const VectorX>& q, const double* lambda, Add add) const;

  const Model& model_;
  VectorX limit_;  // per input: N for the ball drive, N m for the motors
};

}  // namespace momentum
