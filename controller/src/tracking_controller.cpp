#include "momentum/controller/tracking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "momentum/algorithms/dynamics.hpp"

namespace momentum::controller {

namespace {

// The coordinates of one horizontal axis: the ball moves along it, the body leans about the other.
struct Axis {
  int ball, lean, input;
};
constexpr Axis kAxes[2] = {{kBallX, kLeanY, 0}, {kBallY, kLeanX, 1}};

VectorX perJoint(const google::protobuf::RepeatedField<double>& values, int nq, const char* what) {
  VectorX out = VectorX::Zero(nq);
  const int arms = nq - kBaseDofs;
  if (values.size() == 1) {
    out.tail(arms).setConstant(values[0]);
  } else if (values.size() == 7 && arms == 14) {
    for (int i = 0; i < 14; ++i) out[kBaseDofs + i] = values[i % 7];
  } else if (values.size() == arms) {
    for (int i = 0; i < arms; ++i) out[kBaseDofs + i] = values[i];
  } else {
    throw std::invalid_argument(std::string("arms.") + what + " needs 1, 7 or " + std::to_string(arms) +
                                " values, got " + std::to_string(values.size()));
  }
  return out;
}

}  // namespace

TrackingController::TrackingController(const Model& model, const ControllerConfig& config)
    : model_(model),
      config_(config),
      data_(model),
      arm_kp_(config.arms().bandwidth() > 0.0 ? VectorX::Zero(model.nq())
                                              : perJoint(config.arms().kp(), model.nq(), "kp")),
      arm_kd_(config.arms().bandwidth() > 0.0 ? VectorX::Zero(model.nq())
                                              : perJoint(config.arms().kd(), model.nq(), "kd")),
      hold_q_(model.neutral_pose),
      q_ref_(model.neutral_pose),
      qd_ref_(VectorX::Zero(model.nq())),
      u_ff_(VectorX::Zero(model.nu())),
      q_prev_(model.neutral_pose),
      qd_prev_(VectorX::Zero(model.nq())),
      u_prev_(VectorX::Zero(model.nu())),
      gravity_(VectorX::Zero(model.nq())),
      mass_ldlt_(model.nq()),
      identity_(MatrixX::Identity(model.nq(), model.nq())),
      mass_inverse_(model.nq(), model.nq()) {}

void TrackingController::follow(const PlanReference* plan, double start) {
  previous_ = plan_;
  previous_start_ = start_;
  switched_at_ = start;
  plan_ = plan;
  start_ = start;
}

void TrackingController::reset() {
  plan_ = previous_ = nullptr;
  start_ = previous_start_ = 0.0;
  switched_at_ = -1e9;
  integral_[0] = integral_[1] = 0.0;
  last_t_ = -1.0;
}

void TrackingController::hold(const VectorX& q) {
  hold_q_ = q;
  previous_ = plan_;
  previous_start_ = start_;
  plan_ = nullptr;
  switched_at_ = last_t_ < 0.0 ? -1e9 : last_t_;
}

void TrackingController::sampleReference(double t) {
  if (plan_ != nullptr) {
    plan_->sample(t - start_, q_ref_, qd_ref_, u_ff_);
  } else {
    q_ref_ = hold_q_;
    qd_ref_.setZero();
    u_ff_.setZero();
  }
  const double since = t - switched_at_;
  if (since >= kBlendTime) return;
  // Blend from what the previous reference would have been, with a smooth step.
  if (previous_ != nullptr) {
    previous_->sample(t - previous_start_, q_prev_, qd_prev_, u_prev_);
  } else {
    q_prev_ = hold_q_;
    qd_prev_.setZero();
    u_prev_ = u_ff_;
  }
  const double s = std::clamp(since / kBlendTime, 0.0, 1.0);
  const double a = s * s * (3.0 - 2.0 * s);
  q_ref_ = a * q_ref_ + (1.0 - a) * q_prev_;
  qd_ref_ = a * qd_ref_ + (1.0 - a) * qd_prev_;
  u_ff_ = a * u_ff_ + (1.0 - a) * u_prev_;
}

void TrackingController::balanceAxis(int axis, const AxisGains& g, double dt, const VectorX& q, const VectorX& qd,
                                     VectorX& u) {
  const Axis& a = kAxes[axis];
  // Outer PD: the lean that brings the ball back onto its planned path.
  const double lean_set =
      q_ref_[a.lean] - g.outer_kp() * (q[a.ball] - q_ref_[a.ball]) - g.outer_kd() * (qd[a.ball] - qd_ref_[a.ball]);
  // Inner PID on the lean.
  const double e = q[a.lean] - lean_set;
  const double limit = config_.balance().integral_limit();
  integral_[axis] = std::clamp(integral_[axis] + e * dt, -limit, limit);
  const double ff = config_.balance().feed_forward() ? u_ff_[a.input] : 0.0;
  u[a.input] = ff - g.inner_kp() * e - g.inner_ki() * integral_[axis] - g.inner_kd() * (qd[a.lean] - qd_ref_[a.lean]);
}

void TrackingController::compute(double t, const VectorX& q, const VectorX& qd, VectorX& u) {
  const double dt = last_t_ < 0.0 ? 0.0 : std::max(0.0, t - last_t_);
  last_t_ = t;
  sampleReference(t);
  balanceAxis(0, config_.balance().x(), dt, q, qd, u);
  balanceAxis(1, config_.balance().y(), dt, q, qd, u);
  const double yaw_ff = config_.balance().feed_forward() ? u_ff_[2] : 0.0;
  u[2] = yaw_ff + config_.balance().yaw_kp() * (q_ref_[kYaw] - q[kYaw]) +
         config_.balance().yaw_kd() * (qd_ref_[kYaw] - qd[kYaw]);

  // Arms: impedance around the reference, gravity compensated at the measured pose; the plan's
  // feed-forward is its inverse-dynamics torque less the gravity part (already compensated).
  const double bandwidth = config_.arms().bandwidth();
  if (bandwidth > 0.0) {
    crba(model_, data_, q);
    mass_ldlt_.compute(data_.mass_matrix);
    mass_inverse_ = identity_;
    mass_ldlt_.solveInPlace(mass_inverse_);
    const double zeta = config_.arms().damping() > 0.0 ? config_.arms().damping() : 1.0;
    for (int k = kBaseDofs; k < model_.nq(); ++k) {
      const double m = 1.0 / mass_inverse_(k, k);
      arm_kp_[k] = bandwidth * bandwidth * m;
      arm_kd_[k] = 2.0 * zeta * bandwidth * m;
    }
  }
  gravityVector(model_, data_, q);
  gravity_ = data_.tau;
  const bool ff = config_.arms().feed_forward() && plan_ != nullptr;
  if (ff) gravityVector(model_, data_, q_ref_);
  for (int k = kBaseDofs; k < model_.nq(); ++k) {
    double tau = arm_kp_[k] * (q_ref_[k] - q[k]) + arm_kd_[k] * (qd_ref_[k] - qd[k]) + gravity_[k];
    const int input = Model::inputOf(k);
    if (ff) tau += u_ff_[input] - data_.tau[k];
    u[input] = tau;
  }
}

}  // namespace momentum::controller
