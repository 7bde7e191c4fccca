// The paper's three experiments, solved in-process, checked against the optimizer's acceptance.
#include <gtest/gtest.h>

#include <iostream>
#include <thread>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

task::Task loadTask(const std::string& name) {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/" + name + ".pbtxt", &task);
  // These tests are about what the plans are, not how fast they come: a CPU budget that also holds
  // under the sanitizers with two tests running at once (speed is in `momentum bench`).
  task.mutable_solver()->set_time_budget(600.0);
  return task;
}

Vector3 toVector(const geometry::Vec3& v) { return {v.x(), v.y(), v.z()}; }

void expectBalancedAndFeasible(const plan::Plan& plan) {
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  EXPECT_LE(plan.statistics().constraint_violation(), 1e-6);
  ASSERT_EQ(plan.knots_size(), 41);
  const auto& last = plan.knots(40);
  const double h = toVector(last.momentum().linear()).norm() + toVector(last.momentum().angular()).norm();
  const double hd = toVector(last.momentum_rate().linear()).norm() + toVector(last.momentum_rate().angular()).norm();
  EXPECT_LE(h, 1e-6);
  EXPECT_LE(hd, 1e-6);
  EXPECT_LE(plan.goal_errors().final_com_offset(), 0.01);
  // Cold, with the NLP's own scaling (nlp/scaling.hpp): 16–41 iterations (base_goal 40, its left
  // hand held off the body by the self-collision rows; 34 without them; reach_behind 40, 41 since
  // knot 0's self-collision rows are unbounded); Ipopt's gradient-based scaling took 41–46 without
  // the limits.
  EXPECT_LE(plan.statistics().iterations(), 41);
  // At rest at the end for the robot, not only for the h variables: every joint stopped.
  EXPECT_LE(plan.goal_errors().final_max_velocity(), 1e-6);
  // One momentum: at every knot the plan's h and ṙ are the full model's A(q) q̇ and J_com(q) q̇
  // (computeCentroidal is checked against DART's momentum in dart_crosscheck_test).
  const Model& model = test::ballbot();
  Data data(model);
  for (const auto& k : plan.knots()) {
    const Eigen::Map<const VectorX> q(k.q().data(), model.nq()), qd(k.qd().data(), model.nq());
    computeCentroidal(model, data, q, qd);
    Vector6 plan_h;
    plan_h << toVector(k.momentum().linear()), toVector(k.momentum().angular());
    EXPECT_LE((plan_h - data.momentum).cwiseAbs().maxCoeff(), 1e-8) << "knot at t = " << k.t();
    EXPECT_LE((toVector(k.com_velocity()) - data.com_jacobian * qd).cwiseAbs().maxCoeff(), 1e-8) << "t = " << k.t();
  }
  // The trajectory the controller tracks (the Hermite of q, q̇; reference_consistency_test checks
  // the measure on DART) balances about the contact within 2 N m at every knot and midpoint; the
  // paper's backward Euler left 43-161 N m there.
  EXPECT_LE(plan.statistics().reference_dynamic_consistency(), 2.0);
  // The task files plan within the actuators' limits: every knot's inputs from the full model's
  // inverse dynamics (actuator_check, least squares on S(q) u = τ) within them.
  EXPECT_LE(plan.actuator_check().max_ratio(), 1.0 + 1e-6) << plan.actuator_check().worst_input();
  // No self-collision: the arms keep the model's 2 cm margin at every knot, and the tracked curve
  // between knots dips at most a few millimetres below it.
  EXPECT_GE(plan.collision_check().min_distance(), test::ballbot().collision_margin - 0.005)
      << plan.collision_check().closest_pair() << " at t = " << plan.collision_check().closest_time();
  // Friction cone and unilateral contact at every knot.
  for (const auto& k : plan.knots()) {
    const Vector3 f = toVector(k.contact_force());
    EXPECT_GE(f.z(), -1e-6);
    EXPECT_LE(f.head<2>().norm(), 0.8 * f.z() + 1e-6);
  }
}

class Experiments : public ::testing::Test {
 protected:
  Planner planner{test::ballbot()};
};

TEST_F(Experiments, ReachSingleMovesTheBase) {
  const plan::Plan plan = planner.plan(loadTask("reach_single"));
  expectBalancedAndFeasible(plan);
  ASSERT_EQ(plan.goal_errors().end_effectors_size(), 1);
  // The goal is out of the arm's reach from the start: the ball must move.
  EXPECT_GE(plan.goal_errors().ball_travel(), 0.10);
  EXPECT_LE(plan.goal_errors().end_effectors(0).position_error(), 0.01);
}

TEST_F(Experiments, ReachDoubleMeetsPositionAndOrientation) {
  const plan::Plan plan = planner.plan(loadTask("reach_double"));
  expectBalancedAndFeasible(plan);
  ASSERT_EQ(plan.goal_errors().end_effectors_size(), 2);
  for (const auto& e : plan.goal_errors().end_effectors()) {
    EXPECT_LE(e.position_error(), 0.01) << e.name();
    EXPECT_LE(e.orientation_error(), 2.0 * M_PI / 180.0) << e.name();
  }
}

TEST_F(Experiments, WithoutActuatorLimitsTheReachingArmExceedsItsEffortLimit) {
  // Why the actuator limits are on by default: without them reach_single's plan asks 1.06x the
  // URDF's 30 N m of an arm joint (the shoulder holding the outstretched arm; 1.2x before the
  // task's jerk cost smoothed its accelerations).
  task::Task task = loadTask("reach_single");
  task.set_actuator_limits(task::Task::IGNORE_LIMITS);
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  EXPECT_GT(plan.actuator_check().max_ratio(), 1.03);
  EXPECT_EQ(plan.actuator_check().worst_input().substr(0, 3), "JRA");
}

TEST_F(Experiments, BaseGoalReachesTheGoalByLeaning) {
  const plan::Plan plan = planner.plan(loadTask("base_goal"));
  expectBalancedAndFeasible(plan);
  EXPECT_LE(plan.goal_errors().base_position_error(), 0.01);
  // As the paper's Fig. 8: the momentum that moves the robot comes from the ball and the lean,
  // not from swinging the arms. Compare the arms' share A_arms q̇_arms of the momentum with the peak.
  const Model& model = test::ballbot();
  Data data(model);
  double max_lean = 0.0, peak_linear = 0.0, peak_arm_linear = 0.0, peak_arm_angular = 0.0, peak_angular = 0.0;
  for (const auto& k : plan.knots()) {
    const Eigen::Map<const VectorX> q(k.q().data(), model.nq()), qd(k.qd().data(), model.nq());
    computeCentroidal(model, data, q, qd);
    const int arms = model.nq() - kBaseDofs;
    const Vector6 from_arms = data.centroidal_matrix.rightCols(arms) * qd.tail(arms);
    peak_linear = std::max(peak_linear, data.momentum.head<3>().norm());
    peak_angular = std::max(peak_angular, data.momentum.tail<3>().norm());
    peak_arm_linear = std::max(peak_arm_linear, from_arms.head<3>().norm());
    peak_arm_angular = std::max(peak_arm_angular, from_arms.tail<3>().norm());
    max_lean = std::max({max_lean, std::abs(k.q(kLeanX)), std::abs(k.q(kLeanY))});
  }
  EXPECT_GT(max_lean, 0.02);
  EXPECT_LT(peak_arm_linear, 0.1 * peak_linear) << "arms " << peak_arm_linear << " of " << peak_linear;
  std::cout << "base_goal: peak linear momentum " << peak_linear << " kg m/s, arms' share " << peak_arm_linear
            << "; peak angular " << peak_angular << ", arms' share " << peak_arm_angular << "; max lean " << max_lean
            << " rad\n";
}

TEST_F(Experiments, ReachBehindGoesAroundTheBody) {
  // The right hand to a point behind the left shoulder: the straight way passes through the body.
  task::Task task = loadTask("reach_behind");
  const plan::Plan plan = planner.plan(task);
  expectBalancedAndFeasible(plan);
  EXPECT_LE(plan.goal_errors().end_effectors(0).position_error(), 0.01);
  // Without the self-collision rows the optimum puts the hand about 20 cm inside the body.
  task.set_self_collision(task::Task::ALLOW_COLLISION);
  Planner unconstrained(test::ballbot());
  const plan::Plan through = unconstrained.plan(task);
  ASSERT_EQ(through.statistics().status(), plan::OK) << through.statistics().message();
  EXPECT_LT(through.collision_check().min_distance(), -0.05) << through.collision_check().closest_pair();
  std::cout << "reach_behind: min distance " << plan.collision_check().min_distance() << " m ("
            << plan.collision_check().closest_pair() << "), without the constraints "
            << through.collision_check().min_distance() << " m (" << through.collision_check().closest_pair() << ")\n";
}

TEST_F(Experiments, AStartInsideTheCollisionMarginIsPlanned) {
  // The state a re-plan of base_goal (20 intervals of 0.2 s) started from at 4.0 s, predicted on the
  // executing plan between its knots: the left arm's smoothed distance to the body is 0.1 mm inside
  // the margin there. Knot 0 is given, so its self-collision rows are not the plan's to meet; bounded,
  // every such plan was INFEASIBLE ("self_collision row 0 at knot 0"), warm and cold.
  task::Task task = loadTask("base_goal");
  task.set_intervals(20);
  task.set_dt(0.2);
  const double q[] = {0.9933, 0.9887,  0.0292, -0.0482, -0.0834, 0.1216, 0.0222,  0.0890,  -0.7810, -0.0080,
                      0.2099, -0.0340, 0.3089, 0.7840,  0.6152,  1.4708, -0.0357, -0.1040, -0.1350};
  const double qd[] = {0.0361, 0.0342,  -0.0027, 0.0047, 0.0120, -0.1593, 0.0304, 0.0201,  -0.0004, 0.0023,
                       0.0069, -0.0189, 0.1516,  0.1997, 0.0899, 0.1847,  0.0001, -0.0841, -0.0212};
  auto* initial = task.mutable_initial_state();
  initial->clear_q();
  initial->clear_qd();
  initial->clear_qdd();
  for (int i = 0; i < 19; ++i) {
    initial->add_q(q[i]);
    initial->add_qd(qd[i]);
    initial->add_qdd(0.0);
  }
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  // The rows still hold from knot 1 on: the arms stay out of the body (the tracked curve's dip
  // between knots, as in expectBalancedAndFeasible).
  EXPECT_GE(plan.collision_check().min_distance(), test::ballbot().collision_margin - 0.005)
      << plan.collision_check().closest_pair() << " at t = " << plan.collision_check().closest_time();
}

TEST_F(Experiments, ARefinedGridPlansTheSameMotion) {
  // The running cost is an integral over time (nlp/cost_sum.hpp): halving dt over the same horizon
  // refines the motion instead of doubling the running cost's weight against the terminal one. With
  // the cost a sum over knots, reach_double's hands ended 0.52 cm from their goals at dt 0.1 and
  // 0.78 cm at dt 0.05; as an integral 0.52 and 0.56 cm. The quadrature does not depend on the
  // actuator limits, which are left off here for speed (the README has the figures with them).
  task::Task coarse = loadTask("reach_double");
  coarse.set_actuator_limits(task::Task::IGNORE_LIMITS);
  task::Task fine = coarse;
  fine.set_intervals(2 * coarse.intervals());
  fine.set_dt(coarse.dt() / 2.0);
  const plan::Plan a = planner.plan(coarse);
  Planner fine_planner(test::ballbot());
  const plan::Plan b = fine_planner.plan(fine);
  ASSERT_EQ(a.statistics().status(), plan::OK) << a.statistics().message();
  ASSERT_EQ(b.statistics().status(), plan::OK) << b.statistics().message();
  ASSERT_EQ(b.knots_size(), 2 * a.knots_size() - 1);
  for (int e = 0; e < 2; ++e) {
    const auto &ea = a.goal_errors().end_effectors(e), &eb = b.goal_errors().end_effectors(e);
    EXPECT_LE(eb.position_error(), 0.01) << eb.name();
    EXPECT_NEAR(eb.position_error(), ea.position_error(), 0.001) << eb.name();
  }
  // The same motion: the hands' paths at the coarse plan's knots agree within 1 cm.
  double worst = 0.0;
  for (int k = 0; k < a.knots_size(); ++k) {
    for (int e = 0; e < 2; ++e) {
      const auto &pa = a.knots(k).end_effectors(e).position(), &pb = b.knots(2 * k).end_effectors(e).position();
      worst = std::max(worst, (toVector(pa) - toVector(pb)).norm());
    }
  }
  EXPECT_LE(worst, 0.01);
  std::cout << "reach_double at dt 0.1 and 0.05: goal errors " << a.goal_errors().end_effectors(1).position_error()
            << " / " << b.goal_errors().end_effectors(1).position_error() << " m, paths apart by at most " << worst
            << " m\n";
}

// A warm re-plan ends at an optimum at least as good as a cold solve's of the same task, not at a
// worse local one its start led it to.
void expectNoWorseThanCold(task::Task task, const plan::Plan& warm) {
  Planner fresh(test::ballbot());
  task.mutable_solver()->set_warm_start(false);
  const plan::Plan cold = fresh.plan(task);
  ASSERT_EQ(cold.statistics().status(), plan::OK);
  EXPECT_LE(warm.statistics().objective(), cold.statistics().objective() * (1.0 + 1e-6))
      << "cold " << cold.statistics().objective();
}

// The bench's re-plan: each experiment's goal moved 5 cm in x (base_goal: the ball goal).
void checkWarmReplan(Planner& planner, const std::string& name, int max_iterations) {
  SCOPED_TRACE(name);
  task::Task task = loadTask(name);
  const plan::Plan cold = planner.plan(task);
  ASSERT_EQ(cold.statistics().status(), plan::OK);
  for (auto& e : *task.mutable_end_effectors()) e.mutable_position()->set_x(e.position().x() + 0.05);
  if (task.end_effectors_size() == 0) task.mutable_base()->set_x(task.base().x() + 0.05);
  task.mutable_solver()->set_warm_start(true);
  const plan::Plan warm = planner.plan(task);
  expectBalancedAndFeasible(warm);
  EXPECT_TRUE(warm.statistics().warm_started()) << warm.statistics().message();
  for (const auto& e : warm.goal_errors().end_effectors()) EXPECT_LE(e.position_error(), 0.01) << e.name();
  if (task.end_effectors_size() == 0) {
    EXPECT_LE(warm.goal_errors().base_position_error(), 0.01);
  }
  // Regression bounds (iteration counts do not vary from run to run; measured 9 / 9 / 11 with the
  // actuator limits, the costs as integrals and the self-collision rows; base_goal 9 without
  // those rows, 6 with the costs as sums over the knots).
  EXPECT_LE(warm.statistics().iterations(), max_iterations);
  expectNoWorseThanCold(task, warm);
}

TEST_F(Experiments, WarmReplansAfterMovingTheGoal) {
  checkWarmReplan(planner, "reach_single", 10);
  checkWarmReplan(planner, "reach_double", 10);
  checkWarmReplan(planner, "base_goal", 12);
}

TEST_F(Experiments, WarmReplansAlongThePlan) {
  // Re-planned from the plan's own state 0.1 s in, same goals: what a robot re-planning online does.
  for (const auto& [name, max_iterations] : {std::pair{"reach_single", 8}, {"reach_double", 13}, {"base_goal", 25}}) {
    SCOPED_TRACE(name);
    task::Task task = loadTask(name);
    const plan::Plan first = planner.plan(task);
    ASSERT_EQ(first.statistics().status(), plan::OK);
    *task.mutable_initial_state()->mutable_q() = first.knots(1).q();
    *task.mutable_initial_state()->mutable_qd() = first.knots(1).qd();
    *task.mutable_initial_state()->mutable_qdd() = first.knots(1).qdd();
    task.mutable_solver()->set_warm_start(true);
    const plan::Plan next = planner.plan(task);
    expectBalancedAndFeasible(next);
    EXPECT_TRUE(next.statistics().warm_started());
    for (int j = 0; j < next.knots(0).q_size(); ++j) EXPECT_DOUBLE_EQ(next.knots(0).q(j), first.knots(1).q(j));
    // Regression bounds: measured 7 / 12 / 23 with the actuator limits and the self-collision rows
    // (base_goal: 10 without those rows, 8 with the costs as sums over the knots).
    EXPECT_LE(next.statistics().iterations(), max_iterations);
    expectNoWorseThanCold(task, next);
  }
}

TEST_F(Experiments, OutOfTimeReturnsTheIterateAsTimeout) {
  task::Task task = loadTask("reach_single");
  task.mutable_solver()->set_max_iterations(3);
  const plan::Plan plan = planner.plan(task);
  EXPECT_EQ(plan.statistics().status(), plan::TIMEOUT);
  EXPECT_EQ(plan.knots_size(), 41);
}

TEST_F(Experiments, TheTimeBudgetCountsPerSolve) {
  // A long-lived planner (the daemon's) solves job after job; each gets its whole budget.
  task::Task task = loadTask("base_goal");
  task.set_intervals(5);
  task.mutable_solver()->set_time_budget(1.0);
  for (int i = 0; i < 50; ++i) {
    task.mutable_base()->set_x(0.2 + 0.01 * i);
    const plan::Plan plan = planner.plan(task);
    // A slow machine (ASan) may use up a solve's own budget; a budget counted across solves would
    // end a later one that had used almost none of it.
    if (plan.statistics().status() == plan::TIMEOUT) {
      EXPECT_GE(plan.statistics().cpu_time(), 0.9) << "solve " << i << " ran out of a budget it had not used";
      continue;
    }
    ASSERT_EQ(plan.statistics().status(), plan::OK) << "solve " << i << ": " << plan.statistics().message();
  }
  task.mutable_solver()->set_time_budget(0.001);
  task.set_intervals(40);
  const plan::Plan out_of_time = planner.plan(task);
  EXPECT_EQ(out_of_time.statistics().status(), plan::TIMEOUT);
  EXPECT_NE(out_of_time.statistics().message().find("CPU-time budget"), std::string::npos);
  EXPECT_EQ(out_of_time.knots_size(), 41);
}

TEST_F(Experiments, CancelStopsTheSolve) {
  std::atomic<bool> cancel{true};
  const plan::Plan plan = planner.plan(loadTask("base_goal"), &cancel);
  EXPECT_EQ(plan.statistics().status(), plan::CANCELLED);
  // Cancelled with the budget used up as well: the requester's cancel is the answer.
  task::Task task = loadTask("base_goal");
  task.mutable_solver()->set_time_budget(1e-9);
  const plan::Plan both = planner.plan(task, &cancel);
  EXPECT_EQ(both.statistics().status(), plan::CANCELLED) << both.statistics().message();
}

TEST_F(Experiments, UnreachableGoalIsAValidPlanWithLargeError) {
  task::Task task = loadTask("reach_single");
  task.mutable_end_effectors(0)->mutable_position()->set_z(5.0);
  const plan::Plan plan = planner.plan(task);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();
  EXPECT_GT(plan.goal_errors().end_effectors(0).position_error(), 1.0);
}

TEST(ConcurrentPlanners, TwoThreadsPlanAtOnce) {
  // Each thread has its own Planner; Ipopt's MUMPS is not thread-safe, so the Planner serializes
  // the solves (without that this crashes in dmumps_load_mem_update).
  plan::Plan a, b;
  std::thread other([&] {
    Planner planner(test::ballbot(), 1);
    a = planner.plan(loadTask("base_goal"));
  });
  Planner planner(test::ballbot(), 1);
  b = planner.plan(loadTask("reach_single"));
  other.join();
  EXPECT_EQ(a.statistics().status(), plan::OK);
  EXPECT_EQ(b.statistics().status(), plan::OK);
  EXPECT_LE(a.goal_errors().base_position_error(), 0.01);
  EXPECT_LE(b.goal_errors().end_effectors(0).position_error(), 0.01);
}

TEST_F(Experiments, PlansRoundTripThroughJsonTextAndBinary) {
  task::Task task = loadTask("base_goal");
  task.set_intervals(10);
  const plan::Plan plan = planner.plan(task);
  for (const std::string ext : {".json", ".pbtxt", ".pb"}) {
    const std::string path = ::testing::TempDir() + "/plan" + ext;
    writeMessage(path, plan);
    plan::Plan back;
    readMessage(path, &back);
    EXPECT_EQ(back.knots_size(), plan.knots_size()) << ext;
    EXPECT_NEAR(back.knots(5).q(0), plan.knots(5).q(0), 1e-12) << ext;
  }
  EXPECT_NE(readFile(::testing::TempDir() + "/plan.json").find("\"task_name\""), std::string::npos);
}

}  // namespace
}  // namespace momentum

namespace momentum {
namespace {

task::Task withLinearSolver(task::Task task, task::SolverOptions::LinearSolver solver) {
  task.mutable_solver()->set_linear_solver(solver);
  return task;
}

// Our KKT solver (libhsl.so behind Ipopt's MA27 interface) plans what MUMPS plans: the same
// optimum of the same NLP, whatever the factorization's round-off.
TEST(OurKktSolver, ColdSolvesReachMumpsOptimum) {
  for (const char* name : {"reach_double"}) {
    SCOPED_TRACE(name);
    Planner ours_planner(test::ballbot()), mumps_planner(test::ballbot());
    const plan::Plan ours = ours_planner.plan(withLinearSolver(loadTask(name), task::SolverOptions::SUPERNODAL));
    const plan::Plan mumps = mumps_planner.plan(withLinearSolver(loadTask(name), task::SolverOptions::MUMPS));
    expectBalancedAndFeasible(ours);
    ASSERT_EQ(mumps.statistics().status(), plan::OK);
    EXPECT_NEAR(ours.statistics().objective(), mumps.statistics().objective(),
                1e-5 * std::abs(mumps.statistics().objective()));
    // Measured: the same iterations (16), as on the other experiments (bench --linear-solver both).
    EXPECT_LE(ours.statistics().iterations(), mumps.statistics().iterations() + 2);
  }
}

// No process-wide lock with our solver: two planners on two threads solve at the same time, and
// each gets the plan it gets alone, charged for its own CPU time only (the budget's clock).
TEST(OurKktSolver, TwoPlannersSolveAtOnce) {
  const task::Task task = withLinearSolver(loadTask("reach_double"), task::SolverOptions::SUPERNODAL);
  Planner alone(test::ballbot());
  const plan::Plan reference = alone.plan(task);
  ASSERT_EQ(reference.statistics().status(), plan::OK);
  std::vector<plan::Plan> plans(2);
  {
    std::vector<std::thread> threads;
    for (int i = 0; i < 2; ++i) {
      threads.emplace_back([&plans, &task, i] {
        Planner planner(test::ballbot());
        plans[i] = planner.plan(task);
      });
    }
    for (auto& t : threads) t.join();
  }
  for (const auto& p : plans) {
    ASSERT_EQ(p.statistics().status(), plan::OK) << p.statistics().message();
    EXPECT_EQ(p.statistics().iterations(), reference.statistics().iterations());
    EXPECT_DOUBLE_EQ(p.statistics().objective(), reference.statistics().objective());
    // The process's CPU clock would charge each about twice the solo solve's.
    EXPECT_LT(p.statistics().cpu_time(), 1.7 * reference.statistics().cpu_time());
  }
}

}  // namespace
}  // namespace momentum
