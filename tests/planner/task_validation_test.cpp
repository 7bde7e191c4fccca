// Bad tasks get INVALID_REQUEST with a reason naming the field, never a crash.
#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/planner/task_validation.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

task::Task reachSingle() {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/reach_single.pbtxt", &task);
  return task;
}

void expectInvalid(const task::Task& task, const std::string& fragment) {
  const auto result = validateTask(test::ballbot(), task);
  ASSERT_TRUE(std::holds_alternative<std::string>(result)) << "accepted; expected '" << fragment << "'";
  EXPECT_NE(std::get<std::string>(result).find(fragment), std::string::npos) << std::get<std::string>(result);
}

TEST(TaskValidation, ThePapersTasksAreValid) {
  for (const char* name : {"reach_single", "reach_double", "base_goal", "reach_behind"}) {
    task::Task task;
    readMessage(momentum::configDir() + "/tasks/" + name + ".pbtxt", &task);
    EXPECT_TRUE(std::holds_alternative<PlanningProblem>(validateTask(test::ballbot(), task))) << name;
  }
}

TEST(TaskValidation, NonFiniteGoals) {
  auto task = reachSingle();
  task.mutable_end_effectors(0)->mutable_position()->set_x(std::nan(""));
  expectInvalid(task, "end_effectors[0].position.x is not finite");
  task = reachSingle();
  task.mutable_end_effectors(0)->mutable_position()->set_z(INFINITY);
  expectInvalid(task, "position.z is not finite");
  task = reachSingle();
  task.mutable_base()->set_x(-INFINITY);
  expectInvalid(task, "base.x is not finite");
}

TEST(TaskValidation, TheStartTimeIsAStampRosCarries) {
  auto task = reachSingle();
  task.set_start_time(std::nan(""));
  expectInvalid(task, "start_time is not finite");
  task.set_start_time(-1.0);
  expectInvalid(task, "start_time must be in [0, 2^31) s since the epoch");
  task.set_start_time(4e9);
  expectInvalid(task, "start_time must be in [0, 2^31) s since the epoch");
  task.set_start_time(1766500000.25);
  EXPECT_TRUE(std::holds_alternative<PlanningProblem>(validateTask(test::ballbot(), task)));
}

TEST(TaskValidation, WrongSizesAndUnknownNames) {
  auto task = reachSingle();
  task.mutable_initial_state()->add_q(0.0);
  expectInvalid(task, "initial_state.q needs 19 values, got 1");
  task = reachSingle();
  for (int i = 0; i < 3; ++i) task.add_joint_acceleration_weight(1.0);
  expectInvalid(task, "joint_acceleration_weight needs 1 or 19 values, got 4");
  task = reachSingle();
  task.mutable_end_effectors(0)->set_name("middle");
  expectInvalid(task, "unknown end effector 'middle'");
  task = reachSingle();
  task.mutable_end_effectors(0)->set_name(std::string(100000, 'x'));
  expectInvalid(task, "end_effectors[0].name is longer than 256 characters");
  task = reachSingle();
  task.set_name(std::string(1 << 20, 'n'));
  expectInvalid(task, "name is 1048576 characters long");
  task = reachSingle();
  task.set_name("caf\xc3");  // a truncated two-byte sequence
  expectInvalid(task, "name is not valid UTF-8");
  task = reachSingle();
  task.set_name("caf\xc3\xa9 \xe2\x82\xac");  // "café €" is fine
  EXPECT_TRUE(std::holds_alternative<PlanningProblem>(validateTask(test::ballbot(), task)));
}

TEST(TaskValidation, HorizonAndStep) {
  auto task = reachSingle();
  task.set_intervals(1);
  expectInvalid(task, "intervals must be in [2, 1000], got 1");
  task.set_intervals(1001);
  expectInvalid(task, "got 1001");
  task = reachSingle();
  task.set_dt(0.0);
  expectInvalid(task, "dt must be in (0, 10]");
  task.set_dt(-0.1);
  expectInvalid(task, "dt must be in (0, 10]");
}

TEST(TaskValidation, TheDeprecatedKnotsFieldIsReadAsIntervalsWithAWarning) {
  auto task = reachSingle();
  task.clear_intervals();
  ASSERT_TRUE(google::protobuf::TextFormat::MergeFromString("knots: 12", &task));  // as an old task file has it
  const auto problem = std::get<PlanningProblem>(validateTask(test::ballbot(), task));
  EXPECT_EQ(problem.intervals, 12);
  ASSERT_EQ(problem.warnings.size(), 1u);
  EXPECT_NE(problem.warnings[0].find("'knots' is deprecated"), std::string::npos) << problem.warnings[0];
  task.set_intervals(12);  // both, the same: fine, and no warning
  EXPECT_TRUE(std::get<PlanningProblem>(validateTask(test::ballbot(), task)).warnings.empty());
  task.set_intervals(13);
  expectInvalid(task, "intervals (13) and its deprecated name knots (12) disagree");
}

TEST(TaskValidation, UnsetOptionalFieldsTakeTheDefaults) {
  task::Task task;
  task.set_intervals(10);
  task.set_dt(0.1);
  const auto problem = std::get<PlanningProblem>(validateTask(test::ballbot(), task));
  EXPECT_EQ(problem.friction_coefficient, TaskDefaults::friction_coefficient);
  EXPECT_EQ(problem.terminal_weight, TaskDefaults::terminal_weight);
  EXPECT_EQ(problem.joint_jerk_weight, TaskDefaults::joint_jerk_weight);
  EXPECT_EQ(problem.time_budget, TaskDefaults::time_budget);
  EXPECT_EQ(problem.max_iterations, TaskDefaults::max_iterations);
  EXPECT_EQ(problem.tolerance, TaskDefaults::tolerance);
  EXPECT_EQ(problem.joint_acceleration_weight, VectorX::Constant(19, TaskDefaults::joint_acceleration_weight));
  const task::Task filled = applyTaskDefaults(task);
  EXPECT_EQ(filled.friction_coefficient(), TaskDefaults::friction_coefficient);
  EXPECT_EQ(filled.solver().time_budget(), TaskDefaults::time_budget);
}

TEST(TaskValidation, WeightsAndInitialState) {
  auto task = reachSingle();
  task.mutable_end_effectors(0)->mutable_position_weight()->set_y(-1.0);
  expectInvalid(task, "position_weight.y must be in [0, 1e8]");
  task = reachSingle();
  task.mutable_end_effectors(0)->mutable_position_weight()->set_y(1e12);
  expectInvalid(task, "position_weight.y must be in [0, 1e8]");
  task = reachSingle();
  task.set_terminal_weight(-5.0);
  expectInvalid(task, "terminal_weight must be in [0, 1e8]");
  task = reachSingle();
  task.set_joint_jerk_weight(std::nan(""));
  expectInvalid(task, "joint_jerk_weight is not finite");
  task = reachSingle();
  task.set_joint_jerk_weight(-1.0);
  expectInvalid(task, "joint_jerk_weight must be in [0, 1e8]");
  // Enum numbers the schema does not know (a binary task, the wire's uint8): refused by name.
  task = reachSingle();
  task.mutable_solver()->set_hessian(static_cast<task::SolverOptions::Hessian>(9));
  expectInvalid(task, "solver.hessian has no value 9");
  task = reachSingle();
  task.mutable_solver()->set_discretization(static_cast<task::SolverOptions::Discretization>(200));
  expectInvalid(task, "solver.discretization has no value 200");
  task = reachSingle();
  task.set_actuator_limits(static_cast<task::Task::ActuatorLimits>(3));
  expectInvalid(task, "actuator_limits has no value 3");
  task = reachSingle();
  auto* q = task.mutable_initial_state()->mutable_q();
  for (int i = 0; i < 19; ++i) q->Add(0.0);
  q->Set(kLeanX, 1.0);
  expectInvalid(task, "initial_state.q of lean_x (1.000000) is outside its limits");
  task = reachSingle();
  auto* o = task.mutable_end_effectors(0)->mutable_orientation();
  o->set_x(1.0);
  o->set_w(1.0);
  expectInvalid(task, "must be a unit quaternion");
}

TEST(TaskValidation, ThePlannerAnswersInvalidRequestWithTheReason) {
  Planner planner(test::ballbot());
  auto task = reachSingle();
  task.set_dt(std::nan(""));
  const plan::Plan plan = planner.plan(task);
  EXPECT_EQ(plan.statistics().status(), plan::INVALID_REQUEST);
  EXPECT_EQ(plan.statistics().message(), "dt is not finite");
  EXPECT_EQ(plan.knots_size(), 0);
}

}  // namespace
}  // namespace momentum
