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
      q_offset_(VectorX::Zero(model.nq())),
      qd_offset_(VectorX::Zero(model.nq())),
      u_offset_(VectorX::Zero(model.nu())),
      gravity_(VectorX::Zero(model.nq())),
      mass_ldlt_(model.nq()),
      identity_(MatrixX::Identity(model.nq(), model.nq())),
      mass_inverse_(model.nq(), model.nq()) {}

void TrackingController::follow(const PlanReference* plan, double start, Switch how) {
  beginSwitch(start);
  if (how == Switch::kJump) offset_pending_ = false;
  plan_ = plan;
  start_ = start;
}

void TrackingController::reset() {
  plan_ = nullptr;
  start_ = 0.0;
  switched_at_ = -1e9;
  offset_pending_ = false;
  integral_[0] = integral_[1] = 0.0;
  last_t_ = -1.0;
}

void TrackingController::hold(const VectorX& q) {
  hold_q_ = q;
  beginSwitch(last_t_ < 0.0 ? -1e9 : last_t_);
  plan_ = nullptr;
}

void TrackingController::beginSwitch(double at) {
  switched_at_ = at;
  from_plan_ = plan_ != nullptr;
  // Before the first tick (or after a reset) there is no set-point to continue from: no shift.
  offset_pending_ = last_t_ >= 0.0;
  q_offset_.setZero();
  qd_offset_.setZero();
  u_offset_.setZero();
}

void TrackingController::sampleReference(double t) {
  // Until the switch is blended, q_ref_, qd_ref_, u_ff_ still hold the last tick's reference.
  const bool take_offset = offset_pending_ && t >= switched_at_;
  if (take_offset) {
    q_prev_ = q_ref_;
    qd_prev_ = qd_ref_;
    u_prev_ = u_ff_;
    offset_pending_ = false;
  }
  if (plan_ != nullptr) {
    plan_->sample(t - start_, q_ref_, qd_ref_, u_ff_);
  } else {
    q_ref_ = hold_q_;
    qd_ref_.setZero();
    u_ff_.setZero();
  }
  const double since = t - switched_at_;
  if (since >= kBlendTime) return;
  if (take_offset) {
    // The new reference is shifted to start where the last one was, and the shift decays: the
    // set-points never jump, and the new plan's motion is followed from the switch on. Blending the
    // two references instead made the robot lag a plan that starts where it stands.
    q_offset_ = q_prev_ - q_ref_;
    qd_offset_ = qd_prev_ - qd_ref_;
    u_offset_ = u_prev_ - u_ff_;
    if (!from_plan_) {
      // Holding, the lean set-point is not where the robot balances (the loop's integral finds
      // that), and there is no feed-forward: take the plan's own.
      q_offset_[kLeanX] = q_offset_[kLeanY] = 0.0;
      qd_offset_[kLeanX] = qd_offset_[kLeanY] = 0.0;
      u_offset_.setZero();
    }
  }
  const double s = std::clamp(since / kBlendTime, 0.0, 1.0);
  const double remaining = 1.0 - s * s * (3.0 - 2.0 * s);
  q_ref_ += remaining * q_offset_;
  qd_ref_ += remaining * qd_offset_;
  u_ff_ += remaining * u_offset_;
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
