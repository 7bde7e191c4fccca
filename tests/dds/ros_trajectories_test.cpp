// The plan as ROS 2 trajectory messages: the arm trajectory passes the checks of ros2_control's
// joint_trajectory_controller (Humble's and Jazzy's, tests/support/jtc_validation.hpp) for the
// paper's three experiments, with the URDF's joint names; the base trajectory is the body's pose
// and its derivatives as the model's forward kinematics has them.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>

#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/transport/ros_trajectories.hpp"
#include "support/jtc_validation.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

namespace tm = trajectory_msgs::msg::dds_;
using test::JointTrajectoryControllerRules;
using test::refusal;

// The URDF's movable joints, read with urdfdom, not through our model.
std::vector<std::string> urdfRevoluteJoints() {
  std::ifstream file(momentum::configDir() + "/ballbot/ballbot.urdf");
  std::stringstream xml;
  xml << file.rdbuf();
  const auto urdf = urdf::parseURDF(xml.str());
  std::vector<std::string> names;
  for (const auto& [name, joint] : urdf->joints_) {
    if (joint->type == urdf::Joint::REVOLUTE) names.push_back(name);
  }
  return names;
}

class ArmTrajectory : public ::testing::TestWithParam<std::string> {};

TEST_P(ArmTrajectory, JointTrajectoryControllersTakeIt) {
  const Model& model = test::ballbot();
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/" + GetParam() + ".pbtxt", &task);
  // The messages' structure, not the plan's physics, is under test: the cheaper formulation.
  task.set_actuator_limits(task::Task::IGNORE_LIMITS);
  task.set_self_collision(task::Task::ALLOW_COLLISION);
  task.mutable_solver()->set_time_budget(600.0);
  Planner planner(model, 1);
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();

  const std::vector<std::string> joints = urdfRevoluteJoints();
  ASSERT_EQ(joints.size(), 14u);
  const tm::JointTrajectory_ arms = transport::toArmTrajectory(plan, model, false);
  EXPECT_EQ(arms.points().size(), static_cast<size_t>(plan.knots_size()));
  for (const auto& rules :
       {JointTrajectoryControllerRules::humble(joints), JointTrajectoryControllerRules::jazzy(joints)}) {
    EXPECT_EQ(refusal(rules, arms), std::nullopt) << rules.release << ": " << refusal(rules, arms).value_or("");
  }
  // With the planned torques as effort: Jazzy's controller commanding effort takes it, Humble's
  // never, Jazzy's commanding position not.
  const tm::JointTrajectory_ with_effort = transport::toArmTrajectory(plan, model, true);
  ASSERT_EQ(with_effort.points().back().effort().size(), 14u);
  EXPECT_EQ(refusal(JointTrajectoryControllerRules::jazzy(joints, true), with_effort), std::nullopt);
  EXPECT_NE(refusal(JointTrajectoryControllerRules::humble(joints), with_effort), std::nullopt);
  EXPECT_NE(refusal(JointTrajectoryControllerRules::jazzy(joints), with_effort), std::nullopt);
  // The arm torques are the plan's actuator inputs of those joints.
  const auto& knot = plan.knots(plan.knots_size() / 2);
  for (int c = kBaseDofs; c < model.nq(); ++c) {
    EXPECT_EQ(
        with_effort.points()[static_cast<size_t>(plan.knots_size() / 2)].effort()[static_cast<size_t>(c - kBaseDofs)],
        knot.actuator_inputs(Model::inputOf(c)));
  }
  // The whole-body reference for momentum-controller is not for ros2_control: pseudo-joints.
  const tm::JointTrajectory_ whole = transport::toJointTrajectory(plan, model);
  EXPECT_NE(refusal(JointTrajectoryControllerRules::jazzy(joints), whole), std::nullopt);
}

INSTANTIATE_TEST_SUITE_P(Experiments, ArmTrajectory, ::testing::Values("reach_single", "reach_double", "base_goal"));

tm::JointTrajectory_ twoPointTrajectory() {
  tm::JointTrajectory_ t;
  t.joint_names({"a", "b"});
  for (int i = 0; i < 2; ++i) {
    tm::JointTrajectoryPoint_ p;
    p.positions({0.1 * i, 0.2 * i});
    p.velocities({0.0, 0.0});
    p.time_from_start().sec(i + 1);
    t.points().push_back(p);
  }
  return t;
}

// The restated checks refuse what the controllers refuse (each a one-field change of a good one).
TEST(JointTrajectoryControllerChecks, RefuseWhatTheControllersRefuse) {
  const auto humble = JointTrajectoryControllerRules::humble({"a", "b"});
  const auto jazzy = JointTrajectoryControllerRules::jazzy({"a", "b"});
  EXPECT_EQ(refusal(jazzy, twoPointTrajectory()), std::nullopt);

  auto moving = twoPointTrajectory();
  moving.points().back().velocities({0.0, 1e-3});
  EXPECT_NE(refusal(jazzy, moving), std::nullopt);
  EXPECT_EQ(refusal(humble, moving), std::nullopt);  // Humble's default allows it

  auto unordered = twoPointTrajectory();
  unordered.points().back().time_from_start(unordered.points().front().time_from_start());
  EXPECT_NE(refusal(humble, unordered), std::nullopt);

  auto renamed = twoPointTrajectory();
  renamed.joint_names({"a", "ball_x"});
  EXPECT_NE(refusal(humble, renamed), std::nullopt);

  auto short_positions = twoPointTrajectory();
  short_positions.points().front().positions({0.0});
  EXPECT_NE(refusal(jazzy, short_positions), std::nullopt);

  auto no_positions = twoPointTrajectory();
  no_positions.points().front().positions({});
  EXPECT_NE(refusal(jazzy, no_positions), std::nullopt);

  auto effort = twoPointTrajectory();
  effort.points().front().effort({1.0, 2.0});
  EXPECT_NE(refusal(humble, effort), std::nullopt);
  EXPECT_EQ(refusal(JointTrajectoryControllerRules::jazzy({"a", "b"}, true), effort), std::nullopt);

  auto past = twoPointTrajectory();
  past.header().stamp().sec(10);
  auto late = jazzy;
  late.now = 20.0;
  EXPECT_NE(refusal(late, past), std::nullopt);

  auto one_joint = twoPointTrajectory();
  one_joint.joint_names({"a"});
  EXPECT_NE(refusal(jazzy, one_joint), std::nullopt);
}

// A plan of random states, knot by knot (the base trajectory needs no solve).
plan::Plan randomPlan(const Model& model, std::mt19937& rng, int knots) {
  plan::Plan p;
  for (const auto& name : model.jointNames()) p.add_joint_names(name);
  for (int i = 0; i < knots; ++i) {
    const test::State s = test::randomState(model, rng);
    auto* k = p.add_knots();
    k->set_t(0.1 * i);
    for (int c = 0; c < model.nq(); ++c) {
      k->add_q(s.q[c]);
      k->add_qd(s.qd[c]);
      k->add_qdd(s.qdd[c]);
    }
  }
  return p;
}

Vector3 toEigen(const geometry_msgs::msg::dds_::Vector3_& v) { return {v.x(), v.y(), v.z()}; }

// The body frame's pose from forward kinematics, and its angular velocity and acceleration by
// central differences of that pose along the motion q(t) = q + t q̇ + t²/2 q̈.
TEST(BaseTrajectory, IsTheBodysPoseAndItsDerivatives) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(7);
  const plan::Plan plan = randomPlan(model, rng, 20);
  const tm::MultiDOFJointTrajectory_ base = transport::toBaseTrajectory(plan, model);
  ASSERT_EQ(base.joint_names(), std::vector<std::string>{"Link_Body"});
  ASSERT_EQ(base.points().size(), 20u);
  const auto body = static_cast<size_t>(model.body_index);
  const auto poseAt = [&](const VectorX& q) {
    forwardKinematics(model, data, q);
    return data.body_pose[body];
  };
  // The rotation's rate as a vector: vee((R(t+h) - R(t-h)) / 2h · Rᵀ).
  const auto omegaAt = [&](const VectorX& q, const VectorX& qd, const VectorX& qdd, double t, double h) {
    const auto at = [&](double s) -> Matrix3 { return poseAt(q + s * qd + 0.5 * s * s * qdd).rotation(); };
    const Matrix3 w = (at(t + h) - at(t - h)) / (2 * h) * at(t).transpose();
    Vector3 v;
    v << w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1);
    return Vector3(0.5 * v);
  };
  for (int i = 0; i < plan.knots_size(); ++i) {
    const auto& k = plan.knots(i);
    const VectorX q = Eigen::Map<const VectorX>(k.q().data(), model.nq());
    const VectorX qd = Eigen::Map<const VectorX>(k.qd().data(), model.nq());
    const VectorX qdd = Eigen::Map<const VectorX>(k.qdd().data(), model.nq());
    const auto& point = base.points()[static_cast<size_t>(i)];
    const Eigen::Isometry3d pose = poseAt(q);
    const auto& tr = point.transforms().front();
    EXPECT_LE((toEigen(tr.translation()) - pose.translation()).norm(), 1e-12);
    const Eigen::Quaterniond r(tr.rotation().w(), tr.rotation().x(), tr.rotation().y(), tr.rotation().z());
    EXPECT_NEAR(r.norm(), 1.0, 1e-12);
    EXPECT_LE((r.toRotationMatrix() - pose.rotation()).cwiseAbs().maxCoeff(), 1e-12);

    const double h = 1e-5;
    EXPECT_LE((toEigen(point.velocities().front().angular()) - omegaAt(q, qd, qdd, 0.0, h)).norm(), 1e-7);
    const Vector3 alpha = (omegaAt(q, qd, qdd, h, h) - omegaAt(q, qd, qdd, -h, h)) / (2 * h);
    EXPECT_LE((toEigen(point.accelerations().front().angular()) - alpha).norm(), 1e-3);
    Vector3 ball_velocity, ball_acceleration;
    ball_velocity << qd[kBallX], qd[kBallY], 0.0;
    ball_acceleration << qdd[kBallX], qdd[kBallY], 0.0;
    EXPECT_LE((toEigen(point.velocities().front().linear()) - ball_velocity).norm(), 1e-15);
    EXPECT_LE((toEigen(point.accelerations().front().linear()) - ball_acceleration).norm(), 1e-15);
  }
}

TEST(RosTrajectories, TheStampIsThePlansStartTime) {
  // A re-plan along time starts at its stamp: every trajectory of it says when (header.stamp), and a
  // plan without a start time is stamped zero, executed on receipt.
  const Model& model = test::ballbot();
  std::mt19937 rng(3);
  plan::Plan plan = randomPlan(model, rng, 5);
  plan.mutable_task()->set_start_time(1766500000.25);
  const auto expectStamp = [](const auto& header, int32_t sec, uint32_t nanosec, const char* which) {
    EXPECT_EQ(header.stamp().sec(), sec) << which;
    EXPECT_EQ(header.stamp().nanosec(), nanosec) << which;
  };
  expectStamp(transport::toJointTrajectory(plan, model).header(), 1766500000, 250000000u, "joint");
  expectStamp(transport::toArmTrajectory(plan, model, false).header(), 1766500000, 250000000u, "arm");
  expectStamp(transport::toBaseTrajectory(plan, model).header(), 1766500000, 250000000u, "base");
  plan.mutable_task()->clear_start_time();
  expectStamp(transport::toArmTrajectory(plan, model, false).header(), 0, 0u, "arm, no start time");
}

TEST(RosTrajectories, APlanOfAnotherModelIsRefusedByName) {
  const Model& model = test::ballbot();
  std::mt19937 rng(3);
  plan::Plan plan = randomPlan(model, rng, 2);
  plan.set_joint_names(7, "JXX9");
  try {
    transport::toArmTrajectory(plan, model, false);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("JXX9"), std::string::npos) << e.what();
  }
  plan = randomPlan(model, rng, 2);
  plan.mutable_knots(1)->mutable_qd()->RemoveLast();
  EXPECT_THROW(transport::toBaseTrajectory(plan, model), std::invalid_argument);
}

}  // namespace
}  // namespace momentum
