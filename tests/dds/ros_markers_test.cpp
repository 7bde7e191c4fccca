// A plan as RViz draws it (visualization_msgs/MarkerArray): checked against the plan's own knots and
// its task's goals, on a real solve.
#include <gtest/gtest.h>

#include <set>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/transport/ros_markers.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

plan::Plan solved(const std::string& name) {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/" + name + ".pbtxt", &task);
  task.set_intervals(10);
  task.set_dt(0.4);
  task.set_actuator_limits(task::Task::IGNORE_LIMITS);
  task.set_self_collision(task::Task::ALLOW_COLLISION);
  task.mutable_solver()->set_time_budget(600);
  Planner planner(test::ballbot(), 1);
  plan::Plan plan = planner.plan(task);
  *plan.mutable_task() = task;  // as momentumd echoes it
  return plan;
}

TEST(RosMarkers, PathsThroughTheKnotsAndTheGoals) {
  const plan::Plan plan = solved("reach_double");
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  const auto array = transport::toPlanMarkers(plan, test::ballbot());
  const auto& m = array.markers();
  ASSERT_EQ(m.size(), 1u + 2u + 2u + 2u) << "clear, two hand paths, ball, COM, two goals";
  EXPECT_EQ(m[0].action(), 3) << "the first deletes the last plan's markers";
  std::set<int> ids;
  for (size_t i = 1; i < m.size(); ++i) {
    EXPECT_EQ(m[i].header().frame_id(), "world");
    EXPECT_EQ(m[i].ns(), transport::kPlanMarkerNamespace);
    EXPECT_EQ(m[i].action(), 0);
    EXPECT_EQ(m[i].color().a(), 1.0f);
    EXPECT_EQ(m[i].pose().orientation().w(), 1.0);
    EXPECT_TRUE(ids.insert(m[i].id()).second) << "ids are unique in the namespace";
  }
  for (int e = 0; e < 2; ++e) {
    const auto& path = m[static_cast<size_t>(1 + e)];
    EXPECT_EQ(path.type(), 4);
    ASSERT_EQ(static_cast<int>(path.points().size()), plan.knots_size());
    for (int k = 0; k < plan.knots_size(); ++k) {
      const auto& p = plan.knots(k).end_effectors(e).position();
      EXPECT_EQ(path.points()[static_cast<size_t>(k)].x(), p.x());
      EXPECT_EQ(path.points()[static_cast<size_t>(k)].z(), p.z());
    }
  }
  const auto& ball = m[3];
  EXPECT_EQ(ball.points().back().x(), plan.knots(plan.knots_size() - 1).q(0));
  EXPECT_EQ(ball.points().back().z(), test::ballbot().ball_radius);
  EXPECT_EQ(m[4].points().back().z(), plan.knots(plan.knots_size() - 1).com().z());
  for (int g = 0; g < 2; ++g) {
    const auto& goal = m[static_cast<size_t>(5 + g)];
    EXPECT_EQ(goal.type(), 2);
    EXPECT_EQ(goal.pose().position().y(), plan.task().end_effectors(g).position().y());
    // A goal sphere has its hand's colour.
    const auto& hand =
        m[static_cast<size_t>(1 + (plan.task().end_effectors(g).name() == plan.end_effector_names(0) ? 0 : 1))];
    EXPECT_EQ(goal.color().r(), hand.color().r());
  }
}

TEST(RosMarkers, ABaseGoalAtTheBallsHeight) {
  const plan::Plan plan = solved("base_goal");
  const auto m = transport::toPlanMarkers(plan, test::ballbot()).markers();
  ASSERT_EQ(m.back().type(), 2);
  EXPECT_EQ(m.back().pose().position().x(), plan.task().base().x());
  EXPECT_EQ(m.back().pose().position().z(), test::ballbot().ball_radius);
}

TEST(RosMarkers, NoBaseGoalNoSphere) {
  plan::Plan plan = solved("reach_single");
  plan.mutable_task()->mutable_base();  // present, without weights: no goal (as defaults fill it)
  const auto m = transport::toPlanMarkers(plan, test::ballbot()).markers();
  ASSERT_EQ(m.size(), 1u + 2u + 2u + 1u) << "clear, two hand paths, ball, COM, the right hand's goal";
}

TEST(RosMarkers, AnotherModelsPlanIsRefused) {
  plan::Plan plan = solved("base_goal");
  plan.mutable_joint_names(3)->assign("not_a_joint");
  EXPECT_THROW(transport::toPlanMarkers(plan, test::ballbot()), std::invalid_argument);
}

}  // namespace
}  // namespace momentum
