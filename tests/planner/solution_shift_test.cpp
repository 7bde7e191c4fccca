// The shifted warm start: a solution advanced along time by s knots gives every knot the
// variables and bound multipliers, and every knot's and interval's row multipliers, of s knots
// later (linear between knots for a fractional s); past the end it repeats the last. And a warm
// re-plan from a state along its own plan, started from the solution advanced by the same time,
// converges.
#include <gtest/gtest.h>

#include <cmath>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/nlp/solution_shift.hpp"
#include "momentum/planner/planner.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

// Each value tells where it was: 1000 × block + offset within the block, per vector.
NlpSolution labelled(const VariableLayout& v, const RowLayout& r) {
  NlpSolution s;
  for (int k = 0; k < v.knots(); ++k) {
    for (int i = 0; i < v.perKnot(); ++i) {
      s.x.push_back(1000.0 * k + i);
      s.z_lower.push_back(-1000.0 * k - i);
      s.z_upper.push_back(0.5 * (1000.0 * k + i));
    }
  }
  for (int k = 0; k < r.knots(); ++k) {
    for (int i = 0; i < r.knotRows(); ++i) s.lambda.push_back(1000.0 * k + i);
  }
  for (int k = 1; k < r.knots(); ++k) {
    for (int i = 0; i < r.intervalRows(); ++i) s.lambda.push_back(-1000.0 * k - i);
  }
  return s;
}

TEST(SolutionShift, KnotsAndIntervalsMoveForwardAndTheLastRepeats) {
  const int knots = 6, shift = 2;
  const VariableLayout v(3, knots);
  RowLayout r(knots);
  r.addKnotBlock(4);
  r.addIntervalBlock(3);
  NlpSolution s = labelled(v, r);
  shiftSolution(v, r, shift, s);
  for (int k = 0; k < knots; ++k) {
    const int from = std::min(k + shift, knots - 1);
    for (int i = 0; i < v.perKnot(); ++i) {
      EXPECT_EQ(s.x[static_cast<size_t>(v.knot(k) + i)], 1000.0 * from + i) << "knot " << k;
      EXPECT_EQ(s.z_lower[static_cast<size_t>(v.knot(k) + i)], -1000.0 * from - i);
      EXPECT_EQ(s.z_upper[static_cast<size_t>(v.knot(k) + i)], 0.5 * (1000.0 * from + i));
    }
    for (int i = 0; i < r.knotRows(); ++i) {
      EXPECT_EQ(s.lambda[static_cast<size_t>(k * r.knotRows() + i)], 1000.0 * from + i) << "knot rows " << k;
    }
  }
  for (int k = 1; k < knots; ++k) {
    const int from = std::min(k + shift, knots - 1);
    for (int i = 0; i < r.intervalRows(); ++i) {
      EXPECT_EQ(s.lambda[static_cast<size_t>(knots * r.knotRows() + (k - 1) * r.intervalRows() + i)],
                -1000.0 * from - i)
          << "interval " << k;
    }
  }
}

TEST(SolutionShift, NoShiftChangesNothingAndTooFarLeavesTheLastEverywhere) {
  const VariableLayout v(2, 4);
  RowLayout r(4);
  r.addKnotBlock(2);
  r.addIntervalBlock(1);
  const NlpSolution original = labelled(v, r);
  NlpSolution same = original;
  shiftSolution(v, r, 0, same);
  EXPECT_EQ(same.x, original.x);
  EXPECT_EQ(same.lambda, original.lambda);
  NlpSolution far = original;
  shiftSolution(v, r, 100, far);
  for (int k = 0; k < v.knots(); ++k) EXPECT_EQ(far.x[static_cast<size_t>(v.knot(k))], 3000.0);
}

TEST(SolutionShift, AFractionalShiftIsLinearBetweenTheKnotsAround) {
  const VariableLayout v(2, 5);
  RowLayout r(5);
  r.addKnotBlock(2);
  r.addIntervalBlock(1);
  NlpSolution s = labelled(v, r);
  shiftSolution(v, r, 1.25, s);
  // knot 0 from knots 1 and 2 at 3:1; knot 3 from knot 4 (the last) alone
  EXPECT_DOUBLE_EQ(s.x[static_cast<size_t>(v.knot(0) + 3)], 0.75 * 1003.0 + 0.25 * 2003.0);
  EXPECT_DOUBLE_EQ(s.x[static_cast<size_t>(v.knot(3) + 3)], 4003.0);
  EXPECT_DOUBLE_EQ(s.lambda[1], 0.75 * 1001.0 + 0.25 * 2001.0);
  // interval 1 from intervals 2 and 3
  EXPECT_DOUBLE_EQ(s.lambda[static_cast<size_t>(5 * r.knotRows())], 0.75 * -2000.0 + 0.25 * -3000.0);
}

TEST(SolutionShift, AFinerGridTakesEachKnotAtItsTimeOnTheOld) {
  // A shrinking horizon: 5 knots over 0.75 of the old span, 0.5 knot later. New knot k is at old
  // knot 0.5 + 0.75 k: 0.5, 1.25, 2, 2.75, 3.5; also before its own index (scale < 1).
  const VariableLayout v(2, 5);
  RowLayout r(5);
  r.addKnotBlock(2);
  r.addIntervalBlock(1);
  NlpSolution s = labelled(v, r);
  resampleSolution(v, r, 0.5, 0.75, s);
  const double at[] = {0.5, 1.25, 2.0, 2.75, 3.5};
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(s.x[static_cast<size_t>(v.knot(k) + 1)], 1000.0 * at[k] + 1.0) << "knot " << k;
    EXPECT_DOUBLE_EQ(s.lambda[static_cast<size_t>(k * r.knotRows())], 1000.0 * at[k]) << "knot rows " << k;
  }
  // intervals 1..4 are blocks 0..3, block b at old block 0.5 + 0.75 b (clamped to the last, 3)
  const double interval_at[] = {0.5, 1.25, 2.0, 2.75};
  for (int b = 0; b < 4; ++b) {
    EXPECT_DOUBLE_EQ(s.lambda[static_cast<size_t>(5 * r.knotRows() + b)], -1000.0 * (1.0 + interval_at[b]))
        << "interval " << b + 1;
  }
  NlpSolution bad = labelled(v, r);
  EXPECT_THROW(resampleSolution(v, r, 0.0, 0.0, bad), std::invalid_argument);
}

TEST(SolutionShift, RefusesANegativeShiftAndWrongSizes) {
  const VariableLayout v(2, 4);
  RowLayout r(4);
  r.addKnotBlock(2);
  NlpSolution s = labelled(v, r);
  EXPECT_THROW(shiftSolution(v, r, -1, s), std::invalid_argument);
  EXPECT_THROW(shiftSolution(v, r, std::nan(""), s), std::invalid_argument);
  s.lambda.pop_back();
  EXPECT_THROW(shiftSolution(v, r, 1, s), std::invalid_argument);
}

// A re-plan 0.2 s along reach_single's own plan (from its knot 2, the goals unchanged), warm from
// the solution advanced by 0.2 s: it must converge, and the statistics say it started warm.
TEST(SolutionShift, AWarmRePlanAlongThePlanFromTheAdvancedSolutionConverges) {
  const Model& model = test::ballbot();
  task::Task task;
  readMessage(configDir() + "/tasks/reach_single.pbtxt", &task);
  task.mutable_solver()->set_time_budget(600.0);  // CPU seconds: the sanitizer build is ~10x slower
  Planner planner(model, 1);
  const plan::Plan first = planner.plan(task);
  ASSERT_EQ(first.statistics().status(), plan::OK);
  task::Task next = task;
  next.mutable_solver()->set_warm_start(true);
  next.mutable_solver()->set_warm_start_shift(2 * task.dt());
  *next.mutable_initial_state()->mutable_q() = first.knots(2).q();
  *next.mutable_initial_state()->mutable_qd() = first.knots(2).qd();
  const plan::Plan along = planner.plan(next);
  EXPECT_EQ(along.statistics().status(), plan::OK) << along.statistics().message();
  EXPECT_TRUE(along.statistics().warm_started());
  std::cout << "re-plan 0.2 s along, advanced warm start: " << along.statistics().iterations() << " iterations\n";
}

TEST(SolutionShift, TheTaskValidatesTheShift) {
  task::Task task;
  readMessage(configDir() + "/tasks/reach_single.pbtxt", &task);
  task.mutable_solver()->set_warm_start_shift(-0.1);
  Planner planner(test::ballbot(), 1);
  const plan::Plan refused = planner.plan(task);
  EXPECT_EQ(refused.statistics().status(), plan::INVALID_REQUEST);
  EXPECT_NE(refused.statistics().message().find("solver.warm_start_shift"), std::string::npos)
      << refused.statistics().message();
}

}  // namespace
}  // namespace momentum
