#include "dart_plant.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/EulerJoint.hpp>
#include <dart/dynamics/TranslationalJoint2D.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <stdexcept>

#include "momentum/common/text_proto.hpp"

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
  const std::string text = readFile(urdf_path);
  dart::utils::DartLoader loader;
  dart::dynamics::SkeletonPtr loaded = loader.parseSkeletonString(text, "file://" + urdf_path);
  if (!loaded) throw std::runtime_error("DART cannot load the URDF '" + urdf_path + "'");
  // DART gives a link without <inertial> a default 1 kg; the URDF means massless.
  const auto urdf = urdf::parseURDF(text);
  for (size_t b = 0; b < loaded->getNumBodyNodes(); ++b) {
    auto* node = loaded->getBodyNode(b);
    if (!urdf->getLink(node->getName())->inertial) {
      node->setMass(0.0);
      node->setMomentOfInertia(0, 0, 0);
    }
  }
  const std::string ball_link = model.frames[0].name;  // the model's first frame is the ball
  const std::string body_link = model.bodies[static_cast<size_t>(model.body_index)].name;
  skel_ = dart::dynamics::Skeleton::create("ballbot");
  dart::dynamics::TranslationalJoint2D::Properties ball_joint;
  ball_joint.mName = "ball_xy";
  ball_joint.mT_ParentBodyToJoint.translation() = Vector3(0, 0, model.ball_radius);
  auto* carrier = skel_->createJointAndBodyNodePair<dart::dynamics::TranslationalJoint2D>(nullptr, ball_joint).second;
  carrier->setName("ball_carrier");
  const double r = model.ball_radius;
  carrier->setMass(model.ball_mass + model.ball_inertia / (r * r));
  carrier->setMomentOfInertia(0, 0, 0);
  if (auto* ball = loaded->getBodyNode(ball_link)) ball->remove();
  dart::dynamics::EulerJoint::Properties lean;
  lean.mName = "lean";
  lean.mAxisOrder = dart::dynamics::EulerJoint::AxisOrder::XYZ;
  auto* body = loaded->getBodyNode(body_link);
  if (body == nullptr) throw std::runtime_error("the URDF has no body link '" + body_link + "'");
  body->moveTo<dart::dynamics::EulerJoint>(carrier, lean);
  body_ = skel_->getBodyNode(body_link);
  skel_->setGravity(Vector3(0, 0, -model.gravity));
  if (static_cast<int>(skel_->getNumDofs()) != model.nq()) {
    throw std::runtime_error("DART's ballbot has " + std::to_string(skel_->getNumDofs()) + " coordinates, the model " +
                             std::to_string(model.nq()));
  }
  index_.resize(static_cast<size_t>(model.nq()));
  auto* xy = skel_->getJoint("ball_xy");
  auto* euler = skel_->getJoint("lean");
  for (int i = 0; i < 2; ++i)
    index_[static_cast<size_t>(i)] = static_cast<int>(xy->getIndexInSkeleton(static_cast<size_t>(i)));
  for (int i = 0; i < 3; ++i)
    index_[static_cast<size_t>(2 + i)] = static_cast<int>(euler->getIndexInSkeleton(static_cast<size_t>(i)));
  for (int k = kBaseDofs; k < model.nq(); ++k) {
    auto* joint = skel_->getJoint(model.joints[static_cast<size_t>(k)].name);
    if (joint == nullptr)
      throw std::runtime_error("DART has no joint '" + model.joints[static_cast<size_t>(k)].name + "'");
    index_[static_cast<size_t>(k)] = static_cast<int>(joint->getIndexInSkeleton(0));
  }
  for (const auto& push : config_.pushes()) {
    auto* node = skel_->getBodyNode(push.link());
    if (node == nullptr) throw std::invalid_argument("simulation.pushes: unknown link '" + push.link() + "'");
    push_links_.push_back(node);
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
