#pragma once
// Watches a run as the plant reports it: end-effector errors against the plan (the plan's poses from
// our kinematics at the reference, the robot's from the plant's own link poses), lean, ball position
// and centroidal momentum; summarizes a plan when it ends. Not part of the control tick.
#include <string>
#include <vector>

#include "momentum/controller/plant.hpp"
#include "momentum/model/data.hpp"

namespace momentum::controller {

struct TrackingSample {
  double t = 0.0;
  std::vector<double> end_effector_errors;  // m, per end effector
  double lean = 0.0;                        // tilt of the body's z axis from vertical, rad
  double lean_x = 0.0, lean_y = 0.0;        // rad
  double ball_x = 0.0, ball_y = 0.0;        // m
  double linear_momentum = 0.0;             // |h_lin|, kg m/s
  double angular_momentum = 0.0;            // |h_ang| about the COM, kg m²/s
};

struct TrackingSummary {
  std::vector<std::string> end_effector_names;
  std::vector<double> rms_error, max_error;  // m, over the plan's duration
  std::vector<double> final_error;           // m, robot vs the plan's last knot, after settling
  double max_lean = 0.0;                     // rad
  double final_ball_x = 0.0, final_ball_y = 0.0;
  double final_linear_momentum = 0.0, final_angular_momentum = 0.0;
  double duration = 0.0;  // s of plant time, plan plus settling
  bool fallen = false;
};

class TrackingMonitor {
 public:
  TrackingMonitor(const Model& model, std::vector<std::string> end_effector_links);

  // One observation: the plant's state and the reference the controller used. Allocates nothing;
  // the sample is valid until the next call.
  const TrackingSample& observe(const Plant& plant, const VectorX& q_ref, double t);
  void startPlan();
  // during_plan: whether t was within the plan (counts for RMS and max errors).
  void accumulate(const TrackingSample& s, bool during_plan);
  TrackingSummary summary(const std::vector<std::string>& names) const;

 private:
  const Model& model_;
  Data data_;
  std::vector<std::string> links_;
  std::vector<int> frames_;
  std::vector<double> sum_sq_, max_;
  int count_ = 0;
  double max_lean_ = 0.0;
  TrackingSample last_, sample_;
};

}  // namespace momentum::controller
