// The reference trajectory: passes through every knot, its velocity is the derivative of its
// position, it holds the ends, and malformed plans are refused with the reason; and the controller
// that follows it switches plans without carrying anything over a reset.
#include <gtest/gtest.h>

#include "momentum/common/install_paths.hpp"
#include "momentum/controller/controller_config.hpp"
#include "momentum/controller/plan_reference.hpp"
#include "momentum/controller/tracking_controller.hpp"
#include "support/random_state.hpp"

namespace momentum::controller {
namespace {

plan::Plan randomPlan(int knots, std::mt19937& rng) {
  const Model& model = test::ballbot();
  plan::Plan p;
  for (int k = 0; k < knots; ++k) {
    const auto s = test::randomState(model, rng);
    auto* knot = p.add_knots();
    knot->set_t(0.1 * k);
    for (int i = 0; i < model.nq(); ++i) {
      knot->add_q(s.q[i]);
      knot->add_qd(s.qd[i]);
    }
    for (int i = 0; i < model.nu(); ++i) knot->add_actuator_inputs(s.qdd[i % model.nq()]);
  }
  return p;
}

// The same plan with a Hermite–Simpson plan's midpoint accelerations on every interval.
plan::Plan withMidpoints(plan::Plan p, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-2.0, 2.0);
  for (int k = 1; k < p.knots_size(); ++k) {
    for (int i = 0; i < p.knots(k).q_size(); ++i) p.mutable_knots(k)->add_qdd_mid(unit(rng));
  }
  return p;
}

TEST(PlanReference, AHermiteSimpsonPlansQuarticPassesThroughItsKnotsAndMidpointAccelerations) {
  const Model& model = test::ballbot();
  std::mt19937 rng(9);
  const plan::Plan p = withMidpoints(randomPlan(6, rng), rng);
  const PlanReference ref(p, model.nq(), model.nu());
  VectorX q(model.nq()), qd(model.nq()), u(model.nu()), qa(model.nq()), qb(model.nq());
  for (int k = 0; k < 5; ++k) {
    ref.sample(p.knots(k).t(), q, qd, u);
    for (int i = 0; i < model.nq(); ++i) {
      ASSERT_NEAR(q[i], p.knots(k).q(i), 1e-12);
      ASSERT_NEAR(qd[i], p.knots(k).qd(i), 1e-12);
    }
    // q̈ at the interval's midpoint, from q̇'s central difference, is the plan's midpoint q̈.
    const double mid = p.knots(k).t() + 0.05, h = 1e-6;
    ref.sample(mid - h, q, qa, u);
    ref.sample(mid + h, q, qb, u);
    for (int i = 0; i < model.nq(); ++i) ASSERT_NEAR((qb[i] - qa[i]) / (2 * h), p.knots(k + 1).qdd_mid(i), 1e-5);
    ref.sample(mid - h, qa, qd, u);
    ref.sample(mid + h, qb, qd, u);
    ref.sample(mid, q, qd, u);
    ASSERT_LE(test::relativeError((qb - qa) / (2 * h), qd), 1e-6) << "q̇ is q's derivative";
  }
  plan::Plan partial = p;
  partial.mutable_knots(3)->clear_qdd_mid();
  EXPECT_THROW(PlanReference(partial, model.nq(), model.nu()), std::invalid_argument);
}

TEST(PlanReference, PassesThroughTheKnots) {
  const Model& model = test::ballbot();
  std::mt19937 rng(5);
  const plan::Plan p = randomPlan(6, rng);
  const PlanReference ref(p, model.nq(), model.nu());
  VectorX q(model.nq()), qd(model.nq()), u(model.nu());
  for (int k = 0; k < 5; ++k) {  // the last knot is held at rest, checked below
    ref.sample(p.knots(k).t(), q, qd, u);
    for (int i = 0; i < model.nq(); ++i) {
      ASSERT_NEAR(q[i], p.knots(k).q(i), 1e-12);
      ASSERT_NEAR(qd[i], p.knots(k).qd(i), 1e-12);
    }
    for (int i = 0; i < model.nu(); ++i) ASSERT_NEAR(u[i], p.knots(k).actuator_inputs(i), 1e-12);
  }
}

TEST(PlanReference, VelocityIsTheDerivativeOfPosition) {
  const Model& model = test::ballbot();
  std::mt19937 rng(6);
  const PlanReference ref(randomPlan(6, rng), model.nq(), model.nu());
  VectorX qa(model.nq()), qb(model.nq()), q(model.nq()), qd(model.nq()), u(model.nu());
  for (double t = 0.013; t < 0.49; t += 0.037) {
    const double h = 1e-6;
    ref.sample(t - h, qa, qd, u);
    ref.sample(t + h, qb, qd, u);
    ref.sample(t, q, qd, u);
    ASSERT_LE(test::relativeError((qb - qa) / (2 * h), qd), 1e-6) << "t = " << t;
  }
}

TEST(PlanReference, HoldsTheEnds) {
  const Model& model = test::ballbot();
  std::mt19937 rng(7);
  const plan::Plan p = randomPlan(4, rng);
  const PlanReference ref(p, model.nq(), model.nu());
  VectorX q(model.nq()), qd(model.nq()), u(model.nu());
  ref.sample(10.0, q, qd, u);
  EXPECT_EQ(q, ref.finalPose());
  EXPECT_EQ(qd, VectorX::Zero(model.nq()));
  ref.sample(-1.0, q, qd, u);
  EXPECT_NEAR(q[0], p.knots(0).q(0), 0.0);
  EXPECT_DOUBLE_EQ(ref.duration(), 0.3);
}

TEST(PlanReference, RefusesMalformedPlans) {
  const Model& model = test::ballbot();
  std::mt19937 rng(8);
  auto expectRefused = [&](const plan::Plan& p, const std::string& fragment) {
    try {
      PlanReference ref(p, model.nq(), model.nu());
      FAIL() << "accepted; expected '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectRefused(plan::Plan(), "fewer than 2 knots");
  plan::Plan p = randomPlan(3, rng);
  p.mutable_knots(1)->mutable_q()->RemoveLast();
  expectRefused(p, "knot 1 q has 18 values, expected 19");
  p = randomPlan(3, rng);
  p.mutable_knots(2)->set_t(0.05);
  expectRefused(p, "knot 2: times must increase");
  p = randomPlan(3, rng);
  p.mutable_knots(0)->set_qd(3, std::nan(""));
  expectRefused(p, "knot 0 qd is not finite");
}

// momentum-controller serve --reset-each-plan resets the controller between plans: the next plan
// is then followed exactly as by a fresh controller, with nothing of the last switch's shift left.
TEST(TrackingController, AfterAResetAPlanIsFollowedAsByAFreshController) {
  const Model& model = test::ballbot();
  const ControllerConfig config = readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  std::mt19937 rng(8);
  const PlanReference first(randomPlan(6, rng), model.nq(), model.nu());
  const PlanReference second(randomPlan(6, rng), model.nq(), model.nu());
  const auto s = test::randomState(model, rng);
  VectorX u(model.nu());
  VectorX q0(model.nq()), qd0(model.nq()), u0(model.nu());
  second.sample(0.0, q0, qd0, u0);

  TrackingController fresh(model, config);
  fresh.hold(q0);
  fresh.follow(&second, 0.0);

  TrackingController used(model, config);
  used.follow(&first, 0.0);
  for (int k = 0; k < 400; ++k) used.compute(0.002 * k, s.q, s.qd, u);  // into the first plan
  used.hold(first.finalPose());                                         // its end: the switch to the hold takes a shift
  used.compute(0.802, s.q, s.qd, u);
  used.reset();
  used.hold(q0);
  used.follow(&second, 0.0);
  VectorX u_fresh(model.nu());
  for (int k = 0; k < 100; ++k) {
    fresh.compute(0.002 * k, s.q, s.qd, u_fresh);
    used.compute(0.002 * k, s.q, s.qd, u);
    ASSERT_LE((used.referencePosition() - fresh.referencePosition()).cwiseAbs().maxCoeff(), 1e-12) << "tick " << k;
    ASSERT_LE((u - u_fresh).cwiseAbs().maxCoeff(), 1e-9) << "tick " << k;
  }
}

// A re-plan from the robot's own state takes over without the blend: its reference at once, at
// its own clock. A blended switch (a plan from elsewhere) still starts at the last set-points.
TEST(TrackingController, AJumpSwitchFollowsTheNewPlanAtOnceABlendedOneStartsFromTheLastSetPoints) {
  const Model& model = test::ballbot();
  const ControllerConfig config = readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  std::mt19937 rng(9);
  const PlanReference first(randomPlan(6, rng), model.nq(), model.nu());
  const PlanReference second(randomPlan(6, rng), model.nq(), model.nu());
  const auto s = test::randomState(model, rng);
  VectorX u(model.nu()), q(model.nq()), qd(model.nq()), uq(model.nu());
  for (const auto how : {TrackingController::Switch::kJump, TrackingController::Switch::kBlend}) {
    TrackingController c(model, config);
    c.follow(&first, 0.0);
    for (int k = 0; k < 100; ++k) c.compute(0.002 * k, s.q, s.qd, u);
    const VectorX before = c.referencePosition();
    c.follow(&second, 0.15, how);  // its t = 0 is 0.15 s: 0.05 s into it at the next tick
    c.compute(0.2, s.q, s.qd, u);
    second.sample(0.05, q, qd, uq);
    const double from_new = (c.referencePosition() - q).cwiseAbs().maxCoeff();
    const double from_old = (c.referencePosition() - before).cwiseAbs().maxCoeff();
    if (how == TrackingController::Switch::kJump) {
      EXPECT_LE(from_new, 1e-12) << "a jump switch samples the new plan at its own clock";
    } else {
      EXPECT_GT(from_new, 1e-3) << "the blend starts from the last set-points";
      EXPECT_LT(from_old, 0.2 * from_new) << "0.05 s into a 0.3 s blend, still near the last set-points";
    }
  }
}

}  // namespace
}  // namespace momentum::controller
