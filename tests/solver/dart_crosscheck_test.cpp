// Independent cross-check of our rigid-body algorithms against DART, which loads the same URDF, on
// the simulated plant's skeleton (ballbot_skeleton.hpp) with the ball's spin left out: DART's tree
// has no rolling joint, so the spin's analytic terms are added to DART's side.
#include <gtest/gtest.h>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "ballbot_skeleton.hpp"
#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/collision.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/model/mass_change.hpp"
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
    controller::BallbotSkeleton built = controller::makeBallbotSkeleton(
        model_, momentum::configDir() + "/ballbot/ballbot.urdf", controller::BallSpin::kLeftOut);
    skel_ = built.skeleton;
    index_ = built.index;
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
  // DART's mass matrix and inverse dynamics at its state, in our order, the ball's spin added.
  MatrixX dartMassMatrix() const {
    const Eigen::MatrixXd m = skel_->getMassMatrix();
    MatrixX out(model_.nq(), model_.nq());
    for (int a = 0; a < model_.nq(); ++a) {
      for (int b = 0; b < model_.nq(); ++b)
        out(a, b) = m(index_[static_cast<size_t>(a)], index_[static_cast<size_t>(b)]);
    }
    out(kBallX, kBallX) += spin();
    out(kBallY, kBallY) += spin();
    return out;
  }
  VectorX dartInverseDynamics(const VectorX& qdd) const {
    skel_->computeInverseDynamics(false, false, false);
    VectorX out = fromDart(skel_->getForces());
    out[kBallX] += spin() * qdd[kBallX];
    out[kBallY] += spin() * qdd[kBallY];
    return out;
  }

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
    ASSERT_LE(test::relativeError(data_.mass_matrix, dartMassMatrix()), kTolerance) << i;
  }
}

TEST_F(DartCrossCheck, InverseDynamics) {
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    rnea(model_, data_, s.q, s.qd, s.qdd);
    ASSERT_LE(test::relativeError(data_.tau, dartInverseDynamics(s.qdd)), kTolerance) << i;
  }
}

// A model with mass changes (a payload in a hand, COMs moved, on links that are bodies and on links
// merged into their parent's body, with and without mass of their own) against DART's skeleton with
// the same changes made on its links: mass, COM, mass matrix and inverse dynamics.
TEST_F(DartCrossCheck, MassChangesAsOnDartsLinks) {
  const std::vector<MassChange> changes = {
      {"toolR", 3.0, Vector3(0.01, -0.02, 0.03)},         // massless, merged into RArm7's body
      {"R_bh_base_link", 0.5, Vector3(0.0, 0.02, 0.01)},  // has mass, merged
      {"Link_Body", 0.0, Vector3(0.02, -0.01, 0.01)},     // the body itself
      {"LArm4", 1.2, Vector3(-0.01, 0.0, 0.02)},
  };
  Model changed = model_;
  for (const auto& c : changes) {
    applyMassChange(changed, c);
    controller::applyMassChange(*skel_, c);
  }
  Data data(changed);
  EXPECT_NEAR(skel_->getMass(), changed.total_mass, kTolerance);
  EXPECT_NEAR(changed.total_mass, model_.total_mass + 4.7, kTolerance);
  for (int i = 0; i < kStates; ++i) {
    const auto s = test::randomState(changed, rng_);
    setDartState(s);
    computeCentroidal(changed, data, s.q, s.qd);
    ASSERT_LE((data.com - skel_->getCOM()).norm(), kTolerance) << i;
    crba(changed, data, s.q);
    ASSERT_LE(test::relativeError(data.mass_matrix, dartMassMatrix()), kTolerance) << i;
    rnea(changed, data, s.q, s.qd, s.qdd);
    ASSERT_LE(test::relativeError(data.tau, dartInverseDynamics(s.qdd)), kTolerance) << i;
  }
}

TEST_F(DartCrossCheck, AMassChangeNamesWhatIsWrong) {
  Model changed = model_;
  auto message = [&](const MassChange& c) {
    try {
      applyMassChange(changed, c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"toolX", 1.0, Vector3::Zero()}).find("'toolX': the model has no such link"), std::string::npos);
  EXPECT_NE(message({"Link_Ball", 1.0, Vector3::Zero()}).find("ball"), std::string::npos);
  EXPECT_NE(message({"toolR", -1.0, Vector3::Zero()}).find("added_mass must be in [0, 1000] kg"), std::string::npos);
  EXPECT_NE(message({"toolR", 1.0, Vector3(NAN, 0, 0)}).find("within 1 m"), std::string::npos);
  EXPECT_NE(message({"toolR", 1.0, Vector3(2, 0, 0)}).find("within 1 m"), std::string::npos);
  EXPECT_EQ(changed.total_mass, model_.total_mass);  // nothing applied
}

// Our analytic derivatives of inverse dynamics against central differences of DART's own inverse
// dynamics (the ball's spin, constant in the mass matrix, drops out of the q and q̇ derivatives).
TEST_F(DartCrossCheck, InverseDynamicsDerivatives) {
  constexpr double kStep = 1e-6;
  InverseDynamicsDerivatives ours(model_);
  const auto dartTau = [&](const VectorX& q, const VectorX& qd, const VectorX& qdd) {
    setDartState({q, qd, qdd});
    skel_->computeInverseDynamics(false, false, false);
    VectorX tau = fromDart(skel_->getForces());
    tau[kBallX] += spin() * qdd[kBallX];
    tau[kBallY] += spin() * qdd[kBallY];
    return tau;
  };
  for (int i = 0; i < 20; ++i) {
    const auto s = test::randomState(model_, rng_);
    computeInverseDynamicsDerivatives(model_, s.q, s.qd, s.qdd, ours);
    MatrixX dq(model_.nq(), model_.nq()), dqd(model_.nq(), model_.nq()), dqdd(model_.nq(), model_.nq());
    for (int k = 0; k < model_.nq(); ++k) {
      VectorX plus = s.q, minus = s.q;
      plus[k] += kStep;
      minus[k] -= kStep;
      dq.col(k) = (dartTau(plus, s.qd, s.qdd) - dartTau(minus, s.qd, s.qdd)) / (2.0 * kStep);
      plus = s.qd;
      minus = s.qd;
      plus[k] += kStep;
      minus[k] -= kStep;
      dqd.col(k) = (dartTau(s.q, plus, s.qdd) - dartTau(s.q, minus, s.qdd)) / (2.0 * kStep);
      plus = s.qdd;
      minus = s.qdd;
      plus[k] += kStep;
      minus[k] -= kStep;
      dqdd.col(k) = (dartTau(s.q, s.qd, plus) - dartTau(s.q, s.qd, minus)) / (2.0 * kStep);
    }
    ASSERT_LE(test::relativeError(ours.dq, dq), 1e-6) << i;
    ASSERT_LE(test::relativeError(ours.dqd, dqd), 1e-6) << i;
    ASSERT_LE(test::relativeError(ours.dqdd, dqdd), 1e-6) << i;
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

TEST_F(DartCrossCheck, SelfCollisionDistancesAgainstTheUrdfsShapes) {
  // DART (FCL) on the URDF's own shapes, posed by DART's kinematics: our capsules contain them, so
  // where ours are apart DART's are at least as far; for two spheres the distances agree to the
  // facets of the meshes DART gives FCL for them (FCL's primitive cylinder gave distances of
  // 1e-321 m here). The ball is DART's carrier without a shape here: its pairs are left out.
  auto detector = dart::collision::FCLCollisionDetector::create();
  dart::collision::DistanceOption option;
  int compared = 0, spheres = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const auto s = test::randomState(model_, rng_);
    setDartState(s);
    forwardKinematics(model_, data_, s.q);
    for (const CollisionPair& pair : model_.collision_pairs) {
      const CollisionShape& a = model_.collision_shapes[static_cast<size_t>(pair.first)];
      const CollisionShape& b = model_.collision_shapes[static_cast<size_t>(pair.second)];
      BodyNode* na = skel_->getBodyNode(a.link);
      BodyNode* nb = skel_->getBodyNode(b.link);
      if (na == nullptr || nb == nullptr) continue;
      const double ours = collisionDistance(model_, data_, pair);
      if (ours <= 1e-3) continue;
      auto ga = detector->createCollisionGroup(na), gb = detector->createCollisionGroup(nb);
      dart::collision::DistanceResult result;
      const double theirs = detector->distance(ga.get(), gb.get(), option, &result);
      EXPECT_GE(theirs, ours - 1e-4) << a.link << " / " << b.link;
      if (a.geometry == "sphere" && b.geometry == "sphere") {
        EXPECT_LE(theirs - ours, 0.008) << a.link << " / " << b.link;  // measured up to 6.4 mm
        ++spheres;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(spheres, 50);
}

}  // namespace
}  // namespace momentum
