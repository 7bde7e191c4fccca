// A solved plan through the DDS wire type and back: the solve statistics, knots and goal errors
// arrive as they left, so a client sees what the daemon's planner measured.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/transport/convert.hpp"
#include "support/fill_every_field.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

TEST(PlanOverTheWire, StatisticsKnotsAndGoalErrorsRoundTrip) {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/base_goal.pbtxt", &task);
  task.set_intervals(8);
  task.mutable_solver()->set_time_budget(600.0);  // CPU seconds that hold under ASan on a loaded machine
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  ASSERT_GT(plan.statistics().linear_solver_time(), 0.0);

  const plan::Plan back = transport::fromWire(transport::toWire(plan));
  // Every statistic crosses the wire but the Hessian mode's name (the request carries the mode).
  google::protobuf::util::MessageDifferencer same;
  same.IgnoreField(plan::SolveStatistics::descriptor()->FindFieldByName("hessian"));
  std::string difference;
  same.ReportDifferencesToString(&difference);
  EXPECT_TRUE(same.Compare(plan.statistics(), back.statistics())) << difference;
  ASSERT_EQ(back.knots_size(), plan.knots_size());
  for (int k = 0; k < plan.knots_size(); ++k) {
    for (int j = 0; j < plan.knots(k).q_size(); ++j) EXPECT_EQ(back.knots(k).q(j), plan.knots(k).q(j));
  }
  EXPECT_EQ(back.goal_errors().base_position_error(), plan.goal_errors().base_position_error());
}

std::string differences(const google::protobuf::Message& a, const google::protobuf::Message& b,
                        const std::set<std::string>& ignored = {}) {
  google::protobuf::util::MessageDifferencer same;
  for (const auto& name : ignored) {
    same.IgnoreField(google::protobuf::DescriptorPool::generated_pool()->FindFieldByName(name));
  }
  std::string out;
  same.ReportDifferencesToString(&out);
  return same.Compare(a, b) ? "" : out;
}

// Every field of the task crosses the wire, found by reflection: a new field of task.proto that
// convert.cpp leaves out fails here.
TEST(TaskOverTheWire, EveryFieldRoundTrips) {
  task::Task task;
  test::fillEveryField(&task);
  task.mutable_solver()->set_hessian(task::SolverOptions::EXACT);
  const task::Task back = transport::fromWire(transport::toWire(task));
  EXPECT_EQ(differences(task, back), "");
}

// An enum number the schema does not know arrives as that number, for validation to refuse by name
// (task_validation_test), not as a silent default.
TEST(TaskOverTheWire, UnknownEnumNumbersArriveAsThemselves) {
  task::Task task;
  test::fillEveryField(&task);
  auto spec = transport::toWire(task);
  spec.hessian(200);
  spec.discretization(7);
  spec.actuator_limits(255);
  const task::Task back = transport::fromWire(spec);
  EXPECT_EQ(static_cast<int>(back.solver().hessian()), 200);
  EXPECT_EQ(static_cast<int>(back.solver().discretization()), 7);
  EXPECT_EQ(static_cast<int>(back.actuator_limits()), 255);
}

// Every field of a plan crosses the wire but those that do not travel on purpose (named here).
TEST(PlanOverTheWire, EveryFieldRoundTrips) {
  const std::set<std::string> not_on_the_wire = {
      "momentum.plan.Plan.task",                // the client holds the task it sent
      "momentum.plan.SolveStatistics.hessian",  // the request carries the mode
  };
  plan::Plan plan;
  test::fillEveryField(&plan, not_on_the_wire);
  plan.mutable_statistics()->set_status(plan::OK);
  const plan::Plan back = transport::fromWire(transport::toWire(plan));
  EXPECT_EQ(differences(plan, back), "");
}

}  // namespace
}  // namespace momentum
