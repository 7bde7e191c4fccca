#include "dart_plant.hpp"

#include <algorithm>
#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <stdexcept>

#include "ballbot_skeleton.hpp"

namespace momentum::controller {

DartPlant::DartPlant(const Model& model, const std::string& urdf_path, const SimulationConfig& config)
    : model_(model),
      config_(config),
      q_measured_(VectorX::Zero(model.nq())),
      qd_measured_(VectorX::Zero(model.nq())),
      u_applied_(VectorX::Zero(model.nu())),
      rng_(config.seed()) {
  if (!(config_.step() > 0.0 && config_.step() <= 0.01)) {
    throw std::invalid_argument("simulation.step must be in (0, 0.01] s");
  }
  BallbotSkeleton built = makeBallbotSkeleton(model, urdf_path, BallSpin::kAsCarrierMass);
  skel_ = std::move(built.skeleton);
  body_ = built.body;
  index_ = std::move(built.index);
  for (const auto& push : config_.pushes()) {
    auto* node = skel_->getBodyNode(push.link());
    if (node == nullptr) throw std::invalid_argument("simulation.pushes: unknown link '" + push.link() + "'");
    push_links_.push_back(node);
  }
  for (const auto& error : config_.mass_errors()) {
    try {
      applyMassChange(*skel_, {error.link(), error.added_mass(), Vector3(error.x(), error.y(), error.z())});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("simulation.mass_errors: ") + e.what());
    }
  }
  forces_ = Eigen::VectorXd::Zero(model.nq());
  // effort_max is per coordinate; the inputs skip the two unactuated lean angles.
  input_limit_.resize(model.nu());
  for (int i = 0; i < model.nu(); ++i) input_limit_[i] = model.limits.effort_max[Model::coordinateOf(i)];
  reset(model.neutral_pose, VectorX::Zero(model.nq()));
}

void DartPlant::reset(const VectorX& q, const VectorX& qd) {
  Eigen::VectorXd p(q.size()), v(qd.size());
  for (int k = 0; k < q.size(); ++k) {
    p[index_[static_cast<size_t>(k)]] = q[k];
    v[index_[static_cast<size_t>(k)]] = qd[k];
  }
  skel_->setPositions(p);
  skel_->setVelocities(v);
  time_ = 0.0;
  measure();
}

VectorX DartPlant::trueQ() const {
  VectorX out(model_.nq());
  const Eigen::VectorXd p = skel_->getPositions();
  for (int k = 0; k < out.size(); ++k) out[k] = p[index_[static_cast<size_t>(k)]];
  return out;
}

VectorX DartPlant::trueQd() const {
  VectorX out(model_.nq());
  const Eigen::VectorXd v = skel_->getVelocities();
  for (int k = 0; k < out.size(); ++k) out[k] = v[index_[static_cast<size_t>(k)]];
  return out;
}

void DartPlant::measure() {
  for (int k = 0; k < model_.nq(); ++k) {
    const auto* dof = skel_->getDof(static_cast<size_t>(index_[static_cast<size_t>(k)]));
    q_measured_[k] = dof->getPosition() + config_.position_noise() * noise_(rng_);
    qd_measured_[k] = dof->getVelocity() + config_.velocity_noise() * noise_(rng_);
  }
}

void DartPlant::apply(const VectorX& u, double duration) {
  u_applied_ = u;
  if (config_.torque_limits()) {
    u_applied_ = u_applied_.cwiseMax(-input_limit_).cwiseMin(input_limit_);
  }
  const int steps = std::max(1, static_cast<int>(std::lround(duration / config_.step())));
  const double dt = duration / steps;
  for (int i = 0; i < steps; ++i) step(dt);
  measure();
}

void DartPlant::step(double dt) {
  const double r = model_.ball_radius;
  const double fx = u_applied_[0], fy = u_applied_[1];
  forces_.setZero();
  forces_[index_[kBallX]] = fx;
  forces_[index_[kBallY]] = fy;
  forces_[index_[kYaw]] = u_applied_[2];
  for (int k = kBaseDofs; k < model_.nq(); ++k) forces_[index_[static_cast<size_t>(k)]] = u_applied_[Model::inputOf(k)];
  skel_->setForces(forces_);
  skel_->clearExternalForces();
  // The drive's reaction on the body: −τ_b with τ_b = r (−f_y, f_x, 0), in {I}.
  body_->setExtTorque(Vector3(r * fy, -r * fx, 0.0), /*isLocal=*/false);
  for (int p = 0; p < config_.pushes_size(); ++p) {
    const auto& push = config_.pushes(p);
    if (time_ >= push.start() && time_ < push.start() + push.duration()) {
      push_links_[static_cast<size_t>(p)]->addExtForce(Vector3(push.x(), push.y(), push.z()),
                                                       Vector3(0, 0, push.offset_z()), false, true);
    }
  }
  skel_->computeForwardDynamics();
  skel_->integrateVelocities(dt);
  skel_->integratePositions(dt);
  time_ += dt;
}

Vector3 DartPlant::linkPosition(const std::string& link) const {
  const auto* node = skel_->getBodyNode(link);
  if (node == nullptr) throw std::invalid_argument("the simulated robot has no link '" + link + "'");
  return node->getWorldTransform().translation();
}

}  // namespace momentum::controller
