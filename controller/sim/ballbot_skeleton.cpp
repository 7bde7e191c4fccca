#include "ballbot_skeleton.hpp"

#include <urdf_parser/urdf_parser.h>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/EulerJoint.hpp>
#include <dart/dynamics/TranslationalJoint2D.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <stdexcept>

#include "momentum/common/text_proto.hpp"

namespace momentum::controller {

BallbotSkeleton makeBallbotSkeleton(const Model& model, const std::string& urdf_path, BallSpin spin) {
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
  BallbotSkeleton out;
  out.skeleton = dart::dynamics::Skeleton::create("ballbot");
  dart::dynamics::TranslationalJoint2D::Properties ball_joint;
  ball_joint.mName = "ball_xy";
  ball_joint.mT_ParentBodyToJoint.translation() = Vector3(0, 0, model.ball_radius);
  auto* carrier =
      out.skeleton->createJointAndBodyNodePair<dart::dynamics::TranslationalJoint2D>(nullptr, ball_joint).second;
  carrier->setName("ball_carrier");
  const double r = model.ball_radius, inertia = model.ball_inertia;
  if (spin == BallSpin::kAsCarrierMass) {
    carrier->setMass(model.ball_mass + inertia / (r * r));
    carrier->setMomentOfInertia(0, 0, 0);
  } else {
    carrier->setMass(model.ball_mass);
    carrier->setMomentOfInertia(inertia, inertia, inertia);
  }
  if (auto* ball = loaded->getBodyNode(ball_link)) ball->remove();
  dart::dynamics::EulerJoint::Properties lean;
  lean.mName = "lean";
  lean.mAxisOrder = dart::dynamics::EulerJoint::AxisOrder::XYZ;
  auto* body = loaded->getBodyNode(body_link);
  if (body == nullptr) throw std::runtime_error("the URDF has no body link '" + body_link + "'");
  body->moveTo<dart::dynamics::EulerJoint>(carrier, lean);
  out.body = out.skeleton->getBodyNode(body_link);
  out.skeleton->setGravity(Vector3(0, 0, -model.gravity));
  if (static_cast<int>(out.skeleton->getNumDofs()) != model.nq()) {
    throw std::runtime_error("DART's ballbot has " + std::to_string(out.skeleton->getNumDofs()) +
                             " coordinates, the model " + std::to_string(model.nq()));
  }
  out.index.resize(static_cast<size_t>(model.nq()));
  auto* xy = out.skeleton->getJoint("ball_xy");
  auto* euler = out.skeleton->getJoint("lean");
  for (int i = 0; i < 2; ++i) {
    out.index[static_cast<size_t>(kBallX + i)] = static_cast<int>(xy->getIndexInSkeleton(static_cast<size_t>(i)));
  }
  for (int i = 0; i < 3; ++i) {
    out.index[static_cast<size_t>(kLeanX + i)] = static_cast<int>(euler->getIndexInSkeleton(static_cast<size_t>(i)));
  }
  for (int k = kBaseDofs; k < model.nq(); ++k) {
    auto* joint = out.skeleton->getJoint(model.joints[static_cast<size_t>(k)].name);
    if (joint == nullptr) {
      throw std::runtime_error("DART has no joint '" + model.joints[static_cast<size_t>(k)].name + "'");
    }
    out.index[static_cast<size_t>(k)] = static_cast<int>(joint->getIndexInSkeleton(0));
  }
  return out;
}

void applyMassChange(dart::dynamics::Skeleton& skeleton, const MassChange& change) {
  auto* node = skeleton.getBodyNode(change.link);
  if (node == nullptr) throw std::invalid_argument("mass change of '" + change.link + "': the robot has no such link");
  if (const std::string error = massChangeError(change); !error.empty()) {
    throw std::invalid_argument("mass change of '" + change.link + "': " + error);
  }
  const dart::dynamics::Inertia& own = node->getInertia();
  const Eigen::Matrix3d moment =
      own.getMoment() + 0.4 * change.added_mass * kAddedMassRadius * kAddedMassRadius * Eigen::Matrix3d::Identity();
  node->setInertia(
      dart::dynamics::Inertia(own.getMass() + change.added_mass, own.getLocalCOM() + change.shift, moment));
}

}  // namespace momentum::controller
