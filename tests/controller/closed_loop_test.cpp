// Acceptance of the planner and the controller together: each of the paper's experiments planned
// within the actuator limits, then executed on the DART-simulated robot with the plant's torque and
// drive limits on (config/controller.pbtxt). The robot never falls (|lean| < 15°), each end
// effector stays within 2 cm of its plan throughout, the robot ends within 3 cm of the plan's
// end-effector goals, base_goal's ball ends within 5 cm of (1, 1), and the momentum settles after
// the plan. The figures are printed for the record.
#include <gtest/gtest.h>

#include "dart_plant.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller/controller_config.hpp"
#include "momentum/planner/planner.hpp"
#include "support/random_state.hpp"

namespace momentum::controller {
namespace {

struct Executed {
  plan::Plan plan;
  TrackingSummary summary;
  std::vector<double> goal_errors;  // m, robot vs the task's goals, in the task's order
};

Executed planAndExecute(const std::string& name) {
  const Model& model = test::ballbot();
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/" + name + ".pbtxt", &task);
  task.mutable_solver()->set_time_budget(600.0);  // CPU seconds: the sanitizer build is ~10x slower
  Planner planner(model);
  Executed e;
  e.plan = planner.plan(task);
  EXPECT_EQ(e.plan.statistics().status(), plan::OK) << e.plan.statistics().message();
  const ControllerConfig config = readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  EXPECT_TRUE(config.simulation().torque_limits()) << "the shipped plant runs with its limits on";
  DartPlant plant(model, momentum::configDir() + "/ballbot/ballbot.urdf", config.simulation());
  const PlanReference reference(e.plan, model.nq(), model.nu());
  TrackingController controller(model, config);
  controller.hold(model.neutral_pose);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  ClosedLoopOptions options;
  options.rate = config.rate();
  options.settle_time = config.settle_time();
  e.summary = executePlan(plant, controller, monitor, reference, options);
  for (const auto& goal : task.end_effectors()) {
    const int ee = model.endEffectorIndex(goal.name());
    const Vector3 target(goal.position().x(), goal.position().y(), goal.position().z());
    const std::string& link =
        model.frames[static_cast<size_t>(model.end_effectors[static_cast<size_t>(ee)].frame)].name;
    e.goal_errors.push_back((plant.linkPosition(link) - target).norm());
  }
  std::cout << name << ": max lean " << e.summary.max_lean * 180 / M_PI << " deg, ball (" << e.summary.final_ball_x
            << ", " << e.summary.final_ball_y << ") m, |h| " << e.summary.final_linear_momentum << " kg m/s, "
            << e.summary.final_angular_momentum << " kg m^2/s";
  for (size_t i = 0; i < e.summary.rms_error.size(); ++i) {
    std::cout << ", " << e.summary.end_effector_names[i] << " rms " << e.summary.rms_error[i] * 100 << " cm, max "
              << e.summary.max_error[i] * 100 << " cm, final " << e.summary.final_error[i] * 100 << " cm";
  }
  for (double g : e.goal_errors) std::cout << ", goal error " << g * 100 << " cm";
  std::cout << "\n";
  return e;
}

void expectBalanced(const TrackingSummary& s) {
  EXPECT_FALSE(s.fallen);
  EXPECT_LT(s.max_lean, 15.0 * M_PI / 180.0);
  EXPECT_LT(s.final_linear_momentum, 2.0) << "kg m/s, 2 s after the plan";
  EXPECT_LT(s.final_angular_momentum, 1.0) << "kg m^2/s, 2 s after the plan";
  ASSERT_FALSE(s.max_error.empty());
  for (size_t i = 0; i < s.max_error.size(); ++i) {
    EXPECT_LT(s.max_error[i], 0.02) << s.end_effector_names[i] << ": m from its plan, at worst";
  }
}

TEST(ClosedLoop, ReachSingle) {
  const Executed e = planAndExecute("reach_single");
  expectBalanced(e.summary);
  ASSERT_EQ(e.goal_errors.size(), 1u);
  EXPECT_LT(e.goal_errors[0], 0.03);
  for (double f : e.summary.final_error) EXPECT_LT(f, 0.03);
}

TEST(ClosedLoop, ReachDouble) {
  const Executed e = planAndExecute("reach_double");
  expectBalanced(e.summary);
  ASSERT_EQ(e.goal_errors.size(), 2u);
  for (double g : e.goal_errors) EXPECT_LT(g, 0.03);
}

TEST(ClosedLoop, BaseGoal) {
  const Executed e = planAndExecute("base_goal");
  expectBalanced(e.summary);
  EXPECT_LT(std::hypot(e.summary.final_ball_x - 1.0, e.summary.final_ball_y - 1.0), 0.05);
}

}  // namespace
}  // namespace momentum::controller
