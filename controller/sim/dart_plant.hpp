#pragma once
// The simulated CMU ballbot: DART 6.12 loads the same URDF, and its own dynamics (not ours) move
// it, on the skeleton of ballbot_skeleton.hpp (the ball's spin as carrier mass). The ball rolls
// without slip and has no spin about the vertical.
// Inputs: the ball drive's torque τ_b = r_b (−f_y, f_x, 0) acts on the ball (the generalized force f
// on x, y) and −τ_b on the body (an external torque DART maps through its own Jacobians); the yaw
// motor and the arm motors act on their joints; the two lean angles are unactuated.
#include <dart/dynamics/Skeleton.hpp>
#include <random>
#include <string>
#include <vector>

#include "momentum/controller/plant.hpp"
#include "momentum/controller_config.pb.h"
#include "momentum/model/model.hpp"

namespace momentum::controller {

class DartPlant : public Plant {
 public:
  // model: names, ball parameters and limits only; the dynamics are DART's.
  DartPlant(const Model& model, const std::string& urdf_path, const SimulationConfig& config);

  void reset(const VectorX& q, const VectorX& qd) override;
  void apply(const VectorX& u, double duration) override;
  const VectorX& q() const override { return q_measured_; }
  const VectorX& qd() const override { return qd_measured_; }
  double time() const override { return time_; }
  Vector3 linkPosition(const std::string& link) const override;

  // The true (noise-free) state.
  VectorX trueQ() const;
  VectorX trueQd() const;
  const VectorX& appliedInputs() const { return u_applied_; }  // after the torque limits

 private:
  void measure();
  void step(double dt);

  const Model& model_;
  SimulationConfig config_;
  dart::dynamics::SkeletonPtr skel_;
  dart::dynamics::BodyNode* body_ = nullptr;
  std::vector<int> index_;  // our coordinate k is DART's dof index_[k]
  std::vector<dart::dynamics::BodyNode*> push_links_;
  VectorX q_measured_, qd_measured_, u_applied_, input_limit_;
  Eigen::VectorXd forces_;  // in DART's order
  double time_ = 0.0;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace momentum::controller
