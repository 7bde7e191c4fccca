// A solved plan through the DDS wire type and back: the solve statistics, knots and goal errors
// arrive as they left, so a client sees what the daemon's planner measured.
#include <gtest/gtest.h>

#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/transport/convert.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

TEST(PlanOverTheWire, StatisticsKnotsAndGoalErrorsRoundTrip) {
  task::Task task;
  readMessage(std::string(MOMENTUM_CONFIG_DIR) + "/tasks/base_goal.pbtxt", &task);
  task.set_knots(8);
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  ASSERT_GT(plan.statistics().linear_solver_time(), 0.0);

  const plan::Plan back = transport::fromWire(transport::toWire(plan));
  const auto &a = plan.statistics(), &b = back.statistics();
  EXPECT_EQ(b.status(), a.status());
  EXPECT_EQ(b.ipopt_status(), a.ipopt_status());
  EXPECT_EQ(b.iterations(), a.iterations());
  EXPECT_EQ(b.wall_time(), a.wall_time());
  EXPECT_EQ(b.cpu_time(), a.cpu_time());
  EXPECT_EQ(b.objective(), a.objective());
  EXPECT_EQ(b.constraint_violation(), a.constraint_violation());
  EXPECT_EQ(b.function_evaluation_time(), a.function_evaluation_time());
  EXPECT_EQ(b.solver_time(), a.solver_time());
  EXPECT_EQ(b.linear_solver_time(), a.linear_solver_time());
  EXPECT_EQ(b.dynamic_consistency(), a.dynamic_consistency());
  ASSERT_EQ(back.knots_size(), plan.knots_size());
  for (int k = 0; k < plan.knots_size(); ++k) {
    for (int j = 0; j < plan.knots(k).q_size(); ++j) EXPECT_EQ(back.knots(k).q(j), plan.knots(k).q(j));
  }
  EXPECT_EQ(back.goal_errors().base_position_error(), plan.goal_errors().base_position_error());
}

}  // namespace
}  // namespace momentum
