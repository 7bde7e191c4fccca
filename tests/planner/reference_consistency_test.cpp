// The physics check of plans (planner/plan_report.hpp), checked against physics: on a motion that
// DART's own dynamics produced (the unactuated robot tipping over from a lean, with its arms
// swinging: smooth, as no controller switches inputs), sampled at knots and joined by the cubic
// Hermite the controller tracks, the horizontal angular-momentum balance about the contact is met
// to a small fraction of gravity's moment, and its error shrinks as the knots get closer; on the
// same knots with the velocities off it is not.
#include <gtest/gtest.h>

#include <cmath>

#include "dart_plant.hpp"
#include "momentum/algorithms/centroidal.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/controller/controller_config.hpp"
#include "momentum/planner/plan_report.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

struct Recorded {
  VariableLayout layout;
  std::vector<double> x;
  double dt;
  double gravity_moment = 0.0;  // largest m g |r_xy − c_xy| along the motion, N m
};

// The plant's true (q, q̇) every `dt` for `seconds`, in the NLP's variable layout.
Recorded record(double dt, double seconds) {
  const Model& model = test::ballbot();
  auto config = controller::readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  config.mutable_simulation()->set_step(1e-4);
  controller::DartPlant plant(model, momentum::configDir() + "/ballbot/ballbot.urdf", config.simulation());
  VectorX q0 = model.neutral_pose, qd0 = VectorX::Zero(model.nq());
  q0[kLeanX] += 0.03;
  q0[kLeanY] -= 0.02;
  for (int j = kBaseDofs; j < model.nq(); ++j) qd0[j] = 0.3 * std::sin(j);  // the arms swinging
  plant.reset(q0, qd0);
  const VectorX no_inputs = VectorX::Zero(model.nu());
  const int intervals = static_cast<int>(std::lround(seconds / dt));
  Recorded r{VariableLayout(model.nq(), intervals + 1), {}, dt};
  r.x.assign(static_cast<size_t>(r.layout.size()), 0.0);
  Data data(model);
  const double step = config.simulation().step();
  const int steps_per_knot = static_cast<int>(std::lround(dt / step));
  for (int k = 0; k <= intervals; ++k) {
    // DART's semi-implicit Euler advances q with the step's new q̇: q̇ before and after a step are
    // the velocities half a step before and after q, so their mean is the one at q (a Hermite turns
    // a half-step offset into a q̈ error of 3 step / dt relative).
    const VectorX q = plant.trueQ(), qd_before = plant.trueQd();
    plant.apply(no_inputs, step);
    const VectorX qd = 0.5 * (qd_before + plant.trueQd());
    for (int i = 1; i < steps_per_knot; ++i) plant.apply(no_inputs, step);
    Eigen::Map<VectorX>(r.x.data() + r.layout.q(k), model.nq()) = q;
    Eigen::Map<VectorX>(r.x.data() + r.layout.qd(k), model.nq()) = qd;
    computeCentroidal(model, data, q, qd);
    r.gravity_moment =
        std::max(r.gravity_moment, model.total_mass * model.gravity * (data.com.head<2>() - q.head<2>()).norm());
  }
  return r;
}

TEST(ReferenceConsistency, DartsOwnMotionMeetsTheBalanceOnItsHermiteReference) {
  const Model& model = test::ballbot();
  const Recorded coarse = record(0.02, 0.4), fine = record(0.01, 0.4);
  ASSERT_GT(coarse.gravity_moment, 20.0) << "the motion must lean enough for the check to mean something";
  const double at_coarse = referenceDynamicConsistency(model, coarse.layout, coarse.x.data(), coarse.dt);
  const double at_fine = referenceDynamicConsistency(model, fine.layout, fine.x.data(), fine.dt);
  RecordProperty("residual_dt_0_02", std::to_string(at_coarse));
  RecordProperty("residual_dt_0_01", std::to_string(at_fine));
  EXPECT_LT(at_fine, 0.05 * fine.gravity_moment) << "gravity moment " << coarse.gravity_moment << " N m";
  EXPECT_LT(at_fine, 0.6 * at_coarse) << "the error of the interpolation shrinks with the knot spacing";

  // The same knots with every velocity 20 % off: the reference no longer obeys the dynamics.
  Recorded wrong = coarse;
  for (int k = 0; k < wrong.layout.knots(); ++k) {
    for (int j = 0; j < model.nq(); ++j) wrong.x[static_cast<size_t>(wrong.layout.qd(k) + j)] *= 1.2;
  }
  EXPECT_GT(referenceDynamicConsistency(model, wrong.layout, wrong.x.data(), wrong.dt), 4.0 * at_coarse);
}

}  // namespace
}  // namespace momentum
