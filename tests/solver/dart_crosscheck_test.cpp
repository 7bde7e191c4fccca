// Independent cross-check of our rigid-body algorithms against DART, which loads the same URDF.
// DART's tree for the check: world -> TranslationalJoint2D (ball x, y at height r_b, carrying the
// ball's mass) -> EulerJoint XYZ -> Link_Body and the arms as in the URDF. DART's tree has no
// rolling spin, so its analytic terms are added to DART's side.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/EulerJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/TranslationalJoint2D.hpp>
#include <dart/utils/urdf/DartLoader.hpp>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/text_proto.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

using dart::dynamics::BodyNode;
using dart::dynamics::SkeletonPtr;

constexpr double kTolerance = 1e-9;
constexpr int kStates = 100;

class DartCrossCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string urdf_path = std::string(MOMENTUM_CONFIG_DIR) + "/ballbot/ballbot.urdf";
    dart::utils::DartLoader loader;
    SkeletonPtr loaded = loader.parseSkeletonString(readFile(urdf_path), "file://" + urdf_path);
    ASSERT_TRUE(loaded);
    skel_ = dart::dynamics::Skeleton::create("ballbot");
    dart::dynamics::TranslationalJoint2D::Properties ball_joint;
    ball_joint.mName = "ball_xy";
    ball_joint.mT_ParentBodyToJoint.translation() = Vector3(0, 0, model_.ball_radius);
    BodyNode* carrier =
        skel_->createJointAndBodyNodePair<dart::dynamics::TranslationalJoint2D>(nullptr, ball_joint).second;
    carrier->setMass(model_.ball_mass);
    carrier->setMomentOfInertia(model_.ball_inertia, model_.ball_inertia, model_.ball_inertia);
    loaded->getBodyNode("Link_Ball")->remove();
    // DART gives a link without <inertial> a default 1 kg; URDF means massless.
    const auto urdf = urdf::parseURDF(readFile(urdf_path));
    for (size_t b = 0; b < loaded->getNumBodyNodes(); ++b) {
      if (!urdf->getLink(loaded->getBodyNode(b)->getName())->inertial) {
        loaded->getBodyNode(b)->setMass(0.0);
        loaded->getBodyNode(b)->setMomentOfInertia(0, 0, 0);
      }
    }
    dart::dynamics::EulerJoint::Properties lean;
    lean.mName = "lean";
    lean.mAxisOrder = dart::dynamics::EulerJoint::AxisOrder::XYZ;
    loaded->getBodyNode("Link_Body")->moveTo<dart::dynamics::EulerJoint>(carrier, lean);
    skel_->setGravity(Vector3(0, 0, -model_.gravity));
    ASSERT_EQ(static_cast<int>(skel_->getNumDofs()), model_.nq());

    // Our coordinate k is DART's dof index_[k].
    index_.resize(static_cast<size_t>(model_.nq()));
    auto* xy = skel_->getJoint("ball_xy");
    auto* euler = skel_->getJoint("lean");
    for (int i = 0; i < 2; ++i)
      index_[static_cast<size_t>(i)] = static_cast<int>(xy->getIndexInSkeleton(static_cast<size_t>(i)));
    for (int i = 0; i < 3; ++i)
      index_[static_cast<size_t>(2 + i)] = static_cast<int>(euler->getIndexInSkeleton(static_cast<size_t>(i)));
    for (int k = kBaseDofs; k < model_.nq(); ++k) {
      auto* joint = skel_->getJoint(model_.joints[static_cast<size_t>(k)].name);
      ASSERT_NE(joint, nullptr) << model_.joints[static_cast<size_t>(k)].name;
      index_[static_cast<size_t>(k)] = static_cast<int>(joint->getIndexInSkeleton(0));
    }
  }

  // Our vector in DART's dof order.
  Eigen::VectorXd toDart(const VectorX& v) const {
    Eigen::VectorXd out(v.size());
    for (int k = 0; k < v.size(); ++k) out[index_[static_cast<size_t>(k)]] = v[k];
    return out;
  }
  VectorX fromDart(const Eigen::VectorXd& v) const {
    VectorX out(v.size());
    for (int k = 0; k < v.size(); ++k) out[k] = v[index_[static_cast<size_t>(k)]];
    return out;
  }
  // DART's [angular; linear] Jacobian in its dof order → ours [linear; angular] in our order.
  Matrix6X jacobianFromDart(const dart::math::Jacobian& j) const {
    Matrix6X out(6, model_.nq());
    for (int k = 0; k < model_.nq(); ++k) {
      out.col(k).head<3>() = j.col(index_[static_cast<size_t>(k)]).tail<3>();
      out.col(k).tail<3>() = j.col(index_[static_cast<size_t>(k)]).head<3>();
    }
    return out;
  }
  void setDartState(const test::State& s) {
    skel_->setPositions(toDart(s.q));
    skel_->setVelocities(toDart(s.qd));
    skel_->setAccelerations(toDart(s.qdd));
  }
  double spin() const { return model_.ball_inertia / (model_.ball_radius * model_.ball_radius); }

  const Model& model_ = test::ballbot();
  Data data_{model_};
  SkeletonPtr skel_;
  std::vector<int> index_;
  std::mt19937 rng_{2024};
};

TEST_F(DartCrossCheck, MassAndCenterOfMass) {
  EXPECT_NEAR(skel_->getMass(), model_.total_mass, kTolerance);
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    computeCentroidal(model_, data_, s.q, s.qd);
    ASSERT_LE((data_.com - skel_->getCOM()).norm(), kTolerance) << i;
    const Eigen::MatrixXd dart_jcom = skel_->getCOMLinearJacobian();
    Matrix3X ours_in_dart_order(3, model_.nq());
    for (int k = 0; k < model_.nq(); ++k)
      ours_in_dart_order.col(index_[static_cast<size_t>(k)]) = data_.com_jacobian.col(k);
    ASSERT_LE(test::relativeError(ours_in_dart_order, dart_jcom), kTolerance) << i;
  }
}

TEST_F(DartCrossCheck, FramePosesAndJacobians) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    forwardKinematics(model_, data_, s.q);
    for (size_t f = 0; f < model_.frames.size(); ++f) {
      const BodyNode* bn = skel_->getBodyNode(model_.frames[f].name);
      if (model_.frames[f].name == "Link_Ball") bn = skel_->getBodyNode(0);
      ASSERT_NE(bn, nullptr) << model_.frames[f].name;
      const Eigen::Isometry3d& dart_pose = bn->getWorldTransform();
      ASSERT_LE((data_.frame_pose[f].matrix() - dart_pose.matrix()).cwiseAbs().maxCoeff(), kTolerance)
          << model_.frames[f].name << " state " << i;
      Matrix6X ours(6, model_.nq());
      frameJacobian(model_, data_, static_cast<int>(f), ours);
      const Matrix6X theirs = jacobianFromDart(skel_->getWorldJacobian(bn));
      ASSERT_LE(test::relativeError(ours, theirs), kTolerance) << model_.frames[f].name << " state " << i;
    }
  }
}

TEST_F(DartCrossCheck, MassMatrix) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    crba(model_, data_, s.q);
    MatrixX theirs(model_.nq(), model_.nq());
    const Eigen::MatrixXd m = skel_->getMassMatrix();
    for (int a = 0; a < model_.nq(); ++a) {
      for (int b = 0; b < model_.nq(); ++b)
        theirs(a, b) = m(index_[static_cast<size_t>(a)], index_[static_cast<size_t>(b)]);
    }
    theirs(kBallX, kBallX) += spin();
    theirs(kBallY, kBallY) += spin();
    ASSERT_LE(test::relativeError(data_.mass_matrix, theirs), kTolerance) << i;
  }
}

TEST_F(DartCrossCheck, InverseDynamics) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    skel_->computeInverseDynamics(false, false, false);
    VectorX theirs = fromDart(skel_->getForces());
    theirs[kBallX] += spin() * s.qdd[kBallX];
    theirs[kBallY] += spin() * s.qdd[kBallY];
    rnea(model_, data_, s.q, s.qd, s.qdd);
    ASSERT_LE(test::relativeError(data_.tau, theirs), kTolerance) << i;
  }
}

TEST_F(DartCrossCheck, CentroidalMomentumFromDartBodies) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    computeCentroidal(model_, data_, s.q, s.qd);
    const Vector3 com = skel_->getCOM();
    Vector3 linear = Vector3::Zero(), angular = Vector3::Zero();
    for (size_t b = 0; b < skel_->getNumBodyNodes(); ++b) {
      const BodyNode* bn = skel_->getBodyNode(b);
      const double m = bn->getMass();
      const Vector3 v = bn->getCOMLinearVelocity();
      const Matrix3 rot = bn->getWorldTransform().linear();
      const Matrix3 inertia = rot * bn->getInertia().getMoment() * rot.transpose();
      linear += m * v;
      angular += inertia * bn->getAngularVelocity() + m * (bn->getCOM() - com).cross(v);
    }
    angular += model_.ball_inertia * ballAngularVelocity(model_, s.qd[kBallX], s.qd[kBallY]);
    ASSERT_LE((data_.momentum.head<3>() - linear).norm(), kTolerance * std::max(1.0, linear.norm())) << i;
    ASSERT_LE((data_.momentum.tail<3>() - angular).norm(), kTolerance * std::max(1.0, angular.norm())) << i;
  }
}

}  // namespace
}  // namespace momentum
