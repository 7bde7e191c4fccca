#include "momentum/controller/plan_reference.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "momentum/algorithms/cubic_hermite.hpp"

namespace momentum::controller {

namespace {

VectorX toVector(const google::protobuf::RepeatedField<double>& r, int n, const std::string& what) {
  if (r.size() != n) {
    throw std::invalid_argument(what + " has " + std::to_string(r.size()) + " values, expected " + std::to_string(n));
  }
  VectorX v(n);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(r[i])) throw std::invalid_argument(what + " is not finite");
    v[i] = r[i];
  }
  return v;
}

}  // namespace

PlanReference::PlanReference(const plan::Plan& plan, int nq, int nu) {
  if (plan.knots_size() < 2) throw std::invalid_argument("the plan has fewer than 2 knots");
  for (int k = 0; k < plan.knots_size(); ++k) {
    const auto& knot = plan.knots(k);
    const std::string at = "knot " + std::to_string(k);
    if (k > 0 && !(knot.t() > times_.back())) throw std::invalid_argument(at + ": times must increase");
    times_.push_back(knot.t());
    q_.push_back(toVector(knot.q(), nq, at + " q"));
    qd_.push_back(toVector(knot.qd(), nq, at + " qd"));
    u_.push_back(knot.actuator_inputs_size() == 0 ? VectorX::Zero(nu)
                                                  : toVector(knot.actuator_inputs(), nu, at + " actuator_inputs"));
  }
  // Midpoint accelerations on every interval or on none (knot 0 ends none).
  if (plan.knots_size() > 1 && plan.knots(1).qdd_mid_size() > 0) {
    for (int k = 1; k < plan.knots_size(); ++k) {
      qdd_mid_.push_back(toVector(plan.knots(k).qdd_mid(), nq, "knot " + std::to_string(k) + " qdd_mid"));
    }
  } else {
    for (int k = 2; k < plan.knots_size(); ++k) {
      if (plan.knots(k).qdd_mid_size() > 0) {
        throw std::invalid_argument("knot " + std::to_string(k) + " has qdd_mid, knot 1 has none");
      }
    }
  }
  for (const auto& pose : plan.knots(plan.knots_size() - 1).end_effectors()) {
    final_ee_.emplace_back(pose.position().x(), pose.position().y(), pose.position().z());
  }
  ee_names_.assign(plan.end_effector_names().begin(), plan.end_effector_names().end());
}

void PlanReference::sample(double t, VectorX& q, VectorX& qd, VectorX& u) const {
  if (t <= times_.front()) {
    q = q_.front();
    qd = qd_.front();
    u = u_.front();
    return;
  }
  if (t >= times_.back()) {
    q = q_.back();
    qd.setZero();
    u = u_.back();
    return;
  }
  const size_t k = static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  const double h = times_[k + 1] - times_[k];
  const double s = (t - times_[k]) / h;
  if (qdd_mid_.empty()) {
    cubicHermite(s, h, q_[k], qd_[k], q_[k + 1], qd_[k + 1], q, qd);
  } else {
    quarticHermite(s, h, q_[k], qd_[k], q_[k + 1], qd_[k + 1], qdd_mid_[k], q, qd);
  }
  u = (1.0 - s) * u_[k] + s * u_[k + 1];
}

}  // namespace momentum::controller
