// The plan converges to one motion as dt halves, ends included (issue 13): with the tasks' jerk
// cost, q̈ is smooth in time, so the rest at the end (q̈ = 0 at the last knot) is approached over
// the last few tenths of a second at every dt, and the balance residual on the trajectory the
// controller tracks shrinks about as dt². Without the jerk cost q̈ dropped to zero within the last
// interval whatever dt (the jerk there doubled at each halving: 1.22 → 2.70 rad/s³ in reach_double)
// and the residual shrank ÷3.5 (tests/bench/reference_convergence prints the whole picture).
#include <gtest/gtest.h>

#include "momentum/algorithms/cubic_hermite.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

plan::Plan planAt(int refine,
                  task::SolverOptions::Discretization discretization = task::SolverOptions::DISCRETIZATION_DEFAULT) {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/reach_double.pbtxt", &task);
  task.mutable_solver()->set_discretization(discretization);
  const double horizon = task.dt() * task.intervals();
  task.set_intervals(task.intervals() * refine);
  task.set_dt(horizon / task.intervals());
  task.mutable_solver()->set_time_budget(600.0);  // a budget the sanitizers cannot run out of
  Planner planner(test::ballbot());
  return planner.plan(task);
}

// The largest |q⃛| (q̈'s step over dt: the cubic's third derivative) over the intervals in the plan's
// last `span` seconds.
double endJerk(const plan::Plan& plan, double span) {
  const double dt = plan.dt(), horizon = dt * (plan.knots_size() - 1);
  double worst = 0.0;
  for (int k = 1; k < plan.knots_size(); ++k) {
    if ((k - 0.5) * dt < horizon - span) continue;
    for (int j = 0; j < plan.knots(k).qdd_size(); ++j) {
      worst = std::max(worst, std::abs(plan.knots(k).qdd(j) - plan.knots(k - 1).qdd(j)) / dt);
    }
  }
  return worst;
}

TEST(DiscretizationConvergence, HalvingDtRefinesTheSameMotionUpToTheRestAtTheEnd) {
  const plan::Plan coarse = planAt(1), fine = planAt(2);
  ASSERT_EQ(coarse.statistics().status(), plan::OK) << coarse.statistics().message();
  ASSERT_EQ(fine.statistics().status(), plan::OK) << fine.statistics().message();
  const double growth = endJerk(fine, 0.3) / endJerk(coarse, 0.3);
  EXPECT_LE(growth, 1.6) << "the jerk in the last 0.3 s grows as dt halves: a step within one interval";
  const double shrink =
      coarse.statistics().reference_dynamic_consistency() / fine.statistics().reference_dynamic_consistency();
  EXPECT_GE(shrink, 3.6) << coarse.statistics().reference_dynamic_consistency() << " N m at dt 0.1, "
                         << fine.statistics().reference_dynamic_consistency() << " at 0.05";
  EXPECT_LE(coarse.statistics().reference_dynamic_consistency(), 2.0);
}

// A knot's q, q̇, q̈ or qdd_mid as a vector.
Eigen::Map<const VectorX> at(const google::protobuf::RepeatedField<double>& v) { return {v.data(), v.size()}; }

// The quartic the plan hands the controller, through knots k − 1 and k's (q, q̇) and knot k's
// qdd_mid: its q̈ at both ends, largest difference from the knots' own q̈.
double quarticEndAccelerationMismatch(const plan::Plan& plan) {
  const int nq = plan.knots(0).q_size();
  double worst = 0.0;
  VectorX qdd(nq);
  for (int k = 1; k < plan.knots_size(); ++k) {
    const auto& a = plan.knots(k - 1);
    const auto& b = plan.knots(k);
    for (double s : {0.0, 1.0}) {
      quarticHermiteAcceleration(s, plan.dt(), at(a.q()), at(a.qd()), at(b.q()), at(b.qd()), at(b.qdd_mid()), qdd);
      worst = std::max(worst, (qdd - at((s == 0.0 ? a : b).qdd())).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

// What a ROS 2 consumer draws from the plan's JointTrajectory points (positions, velocities and
// accelerations, idl/src/ros_trajectories.cpp), as ros2_control's joint trajectory controller does:
// the quintic through both knots' (q, q̇, q̈). Largest distance from the plan's own curve (the
// quartic through (q, q̇) and qdd_mid) at the quarter points.
double quinticDistanceFromPlanCurve(const plan::Plan& plan) {
  const int nq = plan.knots(0).q_size();
  const double h = plan.dt();
  double worst = 0.0;
  VectorX q(nq), qd(nq);
  for (int k = 1; k < plan.knots_size(); ++k) {
    const auto& a = plan.knots(k - 1);
    const auto& b = plan.knots(k);
    for (double s : {0.25, 0.5, 0.75}) {
      const double s3 = s * s * s, s4 = s3 * s, s5 = s4 * s;
      const VectorX quintic = (1 - 10 * s3 + 15 * s4 - 6 * s5) * at(a.q()) + (10 * s3 - 15 * s4 + 6 * s5) * at(b.q()) +
                              h * (s - 6 * s3 + 8 * s4 - 3 * s5) * at(a.qd()) +
                              h * (-4 * s3 + 7 * s4 - 3 * s5) * at(b.qd()) +
                              h * h * (0.5 * s * s - 1.5 * s3 + 1.5 * s4 - 0.5 * s5) * at(a.qdd()) +
                              h * h * (0.5 * s3 - s4 + 0.5 * s5) * at(b.qdd());
      quarticHermite(s, h, at(a.q()), at(a.qd()), at(b.q()), at(b.qd()), at(b.qdd_mid()), q, qd);
      worst = std::max(worst, (quintic - q).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

// Hermite–Simpson: the balance also holds at each midpoint, on the plan's quartic, so the
// residual on the plan's quartic (measured at the quarter points too, where nothing is collocated)
// has three zeros per interval and shrinks as dt³ (÷7.6 in reach_double at this halving, ÷3.7 for
// the cubic scheme).
TEST(DiscretizationConvergence, HermiteSimpsonsResidualShrinksFasterThanDtSquared) {
  const plan::Plan coarse = planAt(1, task::SolverOptions::HERMITE_SIMPSON);
  const plan::Plan fine = planAt(2, task::SolverOptions::HERMITE_SIMPSON);
  ASSERT_EQ(coarse.statistics().status(), plan::OK) << coarse.statistics().message();
  ASSERT_EQ(fine.statistics().status(), plan::OK) << fine.statistics().message();
  ASSERT_EQ(coarse.knots(1).qdd_mid_size(), coarse.knots(1).qdd_size()) << "the plan carries its midpoints";
  // Its midpoints and its knots' q̈ are one C² curve: the quartic the controller draws ends on them.
  EXPECT_LE(quarticEndAccelerationMismatch(coarse), 1e-6);
  // So a consumer of the knots' (q, q̇, q̈) alone that interpolates by quintics draws it too.
  EXPECT_LE(quinticDistanceFromPlanCurve(coarse), 1e-9);
  const double at_coarse = coarse.statistics().reference_dynamic_consistency();
  const double at_fine = fine.statistics().reference_dynamic_consistency();
  EXPECT_GE(at_coarse / at_fine, 6.0) << at_coarse << " N m at dt 0.1, " << at_fine << " at 0.05";
  EXPECT_LE(at_coarse, 0.05);
}

}  // namespace
}  // namespace momentum
