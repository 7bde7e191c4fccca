#include "momentum/controller/mass_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "momentum/algorithms/dynamics.hpp"

namespace momentum::controller {

namespace {
constexpr double kUnitMass = 1.0;    // kg
constexpr double kUnitShift = 0.01;  // m
// Regularization of the normal equations: a parameter nothing excites stays at 0.
constexpr double kRidge = 1e-6;
}  // namespace

MassEstimator::MassEstimator(const Model& model, MassEstimatorOptions options)
    : model_(model), options_(std::move(options)), data_(model) {
  for (const auto& link : options_.payload_links) {
    unit_models_.push_back(model);
    applyMassChange(unit_models_.back(), {link, kUnitMass, Vector3::Zero()});
    units_.push_back(kUnitMass);
  }
  if (!options_.body_link.empty()) {
    for (int axis = 0; axis < 2; ++axis) {
      unit_models_.push_back(model);
      applyMassChange(unit_models_.back(), {options_.body_link, 0.0, kUnitShift * Vector3::Unit(axis)});
      units_.push_back(kUnitShift);
    }
  }
  const int n = model.nq(), p = static_cast<int>(units_.size());
  s_ = MatrixX::Zero(n, model.nu());
  y_ = MatrixX::Zero(n, p);
  a_ = MatrixX::Zero(p, p);
  r_ = tau_ = unexplained_ = qd_filtered_ = qdd_filtered_ = VectorX::Zero(n);
  u_filtered_ = VectorX::Zero(model.nu());
  b_ = theta_ = VectorX::Zero(p);
  ldlt_.compute(MatrixX::Identity(p, p));  // sized, and its state set (LDLT(size) leaves it undefined)
}

void MassEstimator::observe(const VectorX& q, const VectorX& qd, const VectorX& u, double dt) {
  if (units_.empty() || !(dt > 0.0)) return;
  if (!started_) {
    qd_filtered_ = qd;
    u_filtered_ = u;
    started_ = true;
  }
  const double blend = std::min(1.0, dt / options_.filter);
  qdd_filtered_ = (qd - qd_filtered_) / options_.filter;
  qd_filtered_ += blend * (qd - qd_filtered_);
  u_filtered_ += blend * (u - u_filtered_);
  time_ += dt;
  if (time_ < options_.filter) return;  // the filters have not forgotten their start yet
  if (qdd_filtered_.cwiseAbs().maxCoeff() > options_.max_acceleration) {
    ++fast_;
    return;
  }
  actuationMatrix(model_, q, s_);
  rnea(model_, data_, q, qd_filtered_, qdd_filtered_);
  tau_ = data_.tau;
  r_.noalias() = s_ * u_filtered_;
  r_ -= tau_;
  for (size_t j = 0; j < units_.size(); ++j) {
    rnea(unit_models_[j], data_, q, qd_filtered_, qdd_filtered_);
    y_.col(static_cast<Eigen::Index>(j)) = (data_.tau - tau_) / units_[j];
  }
  unexplained_ = r_;
  unexplained_.noalias() -= y_ * theta_;
  const double square = unexplained_.squaredNorm();
  const bool outlier =
      time_ > options_.settle && square > options_.outlier_ratio * options_.outlier_ratio * mean_square_;
  if (!outlier) {
    outliers_since_ = -1.0;
  } else if (outliers_since_ < 0.0) {
    outliers_since_ = time_;
  }
  if (outlier && time_ - outliers_since_ < options_.persistent) {
    ++left_out_;
    return;
  }
  const double keep = std::exp(-dt / options_.time_constant);
  // Unexplained for longer than a push lasts: the robot changed (or the estimate was wrong), and the
  // rms starts over from here instead of locking every later tick out.
  mean_square_ = outlier ? square : keep * mean_square_ + (1.0 - keep) * square;
  a_ *= keep;
  b_ *= keep;
  a_.noalias() += dt * y_.transpose() * y_;
  b_.noalias() += dt * y_.transpose() * r_;
  for (Eigen::Index j = 0; j < a_.rows(); ++j) a_(j, j) += kRidge * dt;
  ldlt_.compute(a_);
  theta_ = ldlt_.solve(b_);
  ++observed_;
}

std::vector<MassChange> MassEstimator::changes() const {
  std::vector<MassChange> out;
  size_t j = 0;
  for (const auto& link : options_.payload_links)
    out.push_back({link, std::max(0.0, theta_[static_cast<Eigen::Index>(j++)]), Vector3::Zero()});
  if (!options_.body_link.empty()) {
    out.push_back({options_.body_link, 0.0,
                   Vector3(theta_[static_cast<Eigen::Index>(j)], theta_[static_cast<Eigen::Index>(j + 1)], 0.0)});
  }
  return out;
}

}  // namespace momentum::controller
