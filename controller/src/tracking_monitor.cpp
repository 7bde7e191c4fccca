#include "momentum/controller/tracking_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/kinematics.hpp"

namespace momentum::controller {

TrackingMonitor::TrackingMonitor(const Model& model, std::vector<std::string> end_effector_links)
    : model_(model), data_(model), links_(std::move(end_effector_links)) {
  for (const auto& link : links_) {
    const int f = model.frameIndex(link);
    if (f < 0) throw std::invalid_argument("the model has no frame '" + link + "'");
    frames_.push_back(f);
  }
  sample_.end_effector_errors.assign(links_.size(), 0.0);
  last_ = sample_;
  startPlan();
}

void TrackingMonitor::startPlan() {
  sum_sq_.assign(links_.size(), 0.0);
  max_.assign(links_.size(), 0.0);
  count_ = 0;
  max_lean_ = 0.0;
}

const TrackingSample& TrackingMonitor::observe(const Plant& plant, const VectorX& q_ref, double t) {
  TrackingSample& s = sample_;
  s.t = t;
  forwardKinematics(model_, data_, q_ref);
  for (size_t i = 0; i < links_.size(); ++i) {
    const Vector3 planned = data_.frame_pose[static_cast<size_t>(frames_[i])].translation();
    s.end_effector_errors[i] = (plant.linkPosition(links_[i]) - planned).norm();
  }
  const VectorX& q = plant.q();
  s.lean_x = q[kLeanX];
  s.lean_y = q[kLeanY];
  // The body's z axis in {I} is R e_z with R = Rx Ry Rz: its vertical part is cos φx cos φy.
  s.lean = std::acos(std::clamp(std::cos(q[kLeanX]) * std::cos(q[kLeanY]), -1.0, 1.0));
  s.ball_x = q[kBallX];
  s.ball_y = q[kBallY];
  computeCentroidal(model_, data_, q, plant.qd());
  s.linear_momentum = data_.momentum.head<3>().norm();
  s.angular_momentum = data_.momentum.tail<3>().norm();
  return s;
}

void TrackingMonitor::accumulate(const TrackingSample& s, bool during_plan) {
  last_ = s;  // same-size vector assignment reuses last_'s storage: no allocation
  max_lean_ = std::max(max_lean_, s.lean);
  if (!during_plan) return;
  ++count_;
  for (size_t i = 0; i < s.end_effector_errors.size(); ++i) {
    sum_sq_[i] += s.end_effector_errors[i] * s.end_effector_errors[i];
    max_[i] = std::max(max_[i], s.end_effector_errors[i]);
  }
}

TrackingSummary TrackingMonitor::summary(const std::vector<std::string>& names) const {
  TrackingSummary out;
  // A plan from a JointTrajectory names no end effector: name them as the model does.
  if (names.size() == links_.size()) {
    out.end_effector_names = names;
  } else {
    for (size_t i = 0; i < links_.size(); ++i) {
      std::string name = links_[i];
      for (const auto& ee : model_.end_effectors) {
        if (ee.frame == frames_[i]) name = ee.name;
      }
      out.end_effector_names.push_back(name);
    }
  }
  for (size_t i = 0; i < links_.size(); ++i) {
    out.rms_error.push_back(count_ > 0 ? std::sqrt(sum_sq_[i] / count_) : 0.0);
    out.max_error.push_back(max_[i]);
    out.final_error.push_back(i < last_.end_effector_errors.size() ? last_.end_effector_errors[i] : 0.0);
  }
  out.max_lean = max_lean_;
  out.final_ball_x = last_.ball_x;
  out.final_ball_y = last_.ball_y;
  out.final_linear_momentum = last_.linear_momentum;
  out.final_angular_momentum = last_.angular_momentum;
  out.duration = last_.t;
  return out;
}

}  // namespace momentum::controller
