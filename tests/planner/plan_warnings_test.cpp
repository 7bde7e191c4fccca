// Plans that come back OK but deserve a look carry warnings: a goal 10 m away came back OK with a
// 524 cm error and dt 1e-9 with 65 cm, and nothing said so.
#include <gtest/gtest.h>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/plan_warnings.hpp"
#include "momentum/planner/planner.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

// reach_single without the limits and collision rows (a cheap solve: the warnings are the point).
task::Task reachSingle() {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/reach_single.pbtxt", &task);
  task.set_actuator_limits(task::Task::IGNORE_LIMITS);
  task.set_self_collision(task::Task::ALLOW_COLLISION);
  task.mutable_solver()->set_time_budget(600);  // CPU seconds: enough under the sanitizers
  return task;
}

bool mentions(const plan::Plan& plan, const std::string& fragment) {
  for (const auto& w : plan.warnings()) {
    if (w.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(PlanWarnings, AReachedGoalHasNone) {
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(reachSingle());
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  EXPECT_EQ(plan.warnings_size(), 0) << plan.warnings(0);
}

TEST(PlanWarnings, AGoalOutOfReachIsNamedWithItsError) {
  auto task = reachSingle();
  task.mutable_end_effectors(0)->mutable_position()->set_x(10.0);
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(task);
  ASSERT_GT(plan.knots_size(), 0) << plan.statistics().message();
  ASSERT_GT(plan.goal_errors().end_effectors(0).position_error(), PlanWarningBounds::goal_position);
  EXPECT_TRUE(mentions(plan, "the right end effector ends ")) << plan.DebugString().substr(0, 2000);
  EXPECT_TRUE(mentions(plan, "cm from its goal (over 2 cm)"));
}

TEST(PlanWarnings, ATimeStepBelowTheControllersTickIsNamed) {
  auto task = reachSingle();
  task.set_dt(1e-4);
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(task);
  EXPECT_TRUE(mentions(plan, "dt 0.0001 s is below the controller's 2 ms tick")) << plan.statistics().message();
  EXPECT_TRUE(mentions(plan, "the right end effector ends")) << "and in 4 ms the arm gets nowhere";
}

TEST(PlanWarnings, TheProblemsOwnComeFirstThenTheBase) {
  // planWarnings on a plan made by hand: the problem's deprecation warnings first, then the base.
  PlanningProblem problem;
  problem.dt = 0.1;
  problem.intervals = 40;
  problem.warnings = {"the task field 'knots' is deprecated"};
  plan::Plan plan;
  plan.add_knots();
  plan.mutable_goal_errors()->set_base_position_error(0.5);
  const auto w = planWarnings(problem, plan);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "the task field 'knots' is deprecated");
  EXPECT_NE(w[1].find("the base ends 50 cm from its goal"), std::string::npos) << w[1];
}

}  // namespace
}  // namespace momentum
