// The mass estimator finds, from the simulated robot's motion alone (DART's dynamics, not ours),
// a payload in a hand and the body's moved COM that the plant has and the model does not; it finds
// nothing where there is nothing; and it does not take a push for a mass change.
#include <gtest/gtest.h>

#include "dart_plant.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller/controller_config.hpp"
#include "momentum/controller/mass_estimator.hpp"
#include "support/random_state.hpp"

namespace momentum::controller {
namespace {

struct Estimate {
  VectorX parameters;  // toolL kg, toolR kg, body COM x, y m
  int left_out = 0;    // as disturbed or too fast
};

// The robot balancing in place for `seconds` on a plant with `config`'s model errors and pushes,
// the estimator observing every tick.
Estimate estimate(SimulationConfig simulation, double seconds) {
  const Model& model = test::ballbot();
  const ControllerConfig config = readControllerConfig(momentum::configDir() + "/controller.pbtxt");
  simulation.set_torque_limits(true);
  DartPlant plant(model, momentum::configDir() + "/ballbot/ballbot.urdf", simulation);
  TrackingController controller(model, config);
  controller.hold(model.neutral_pose);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  ClosedLoopOptions options;
  options.rate = config.rate();
  ClosedLoop loop(plant, controller, monitor, options);
  MassEstimatorOptions estimator_options;
  estimator_options.payload_links = {"toolL", "toolR"};
  estimator_options.body_link = "Link_Body";
  MassEstimator estimator(model, estimator_options);
  VectorX q(model.nq()), qd(model.nq());
  while (plant.time() < seconds) {
    const double t = plant.time();
    q = plant.q();
    qd = plant.qd();
    EXPECT_TRUE(loop.tick()) << "fell at " << t << " s";
    estimator.observe(q, qd, plant.appliedInputs(), plant.time() - t);
  }
  return {estimator.parameters(), estimator.leftOut() + estimator.tooFast()};
}

TEST(MassEstimator, FindsAPayloadAndAMovedComTheModelDoesNotHave) {
  SimulationConfig simulation;
  simulation.set_step(0.001);
  auto* payload = simulation.add_mass_errors();
  payload->set_link("toolR");
  payload->set_added_mass(3.0);
  auto* com = simulation.add_mass_errors();
  com->set_link("Link_Body");
  com->set_x(0.02);
  com->set_y(-0.01);
  const Estimate e = estimate(simulation, 3.0);
  EXPECT_NEAR(e.parameters[0], 0.0, 0.05);   // toolL, kg
  EXPECT_NEAR(e.parameters[1], 3.0, 0.1);    // toolR
  EXPECT_NEAR(e.parameters[2], 0.02, 1e-3);  // m
  EXPECT_NEAR(e.parameters[3], -0.01, 1e-3);
}

TEST(MassEstimator, FindsNothingWhereThereIsNothing) {
  SimulationConfig simulation;
  simulation.set_step(0.001);
  const Estimate e = estimate(simulation, 3.0);
  EXPECT_LT(e.parameters.head<2>().cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT(e.parameters.tail<2>().cwiseAbs().maxCoeff(), 5e-4);
}

// 150 N for 0.2 s on the body, then 1.8 s on: the push's ticks are left out, and what stays is
// below what the re-planning loop would plan with (0.25 kg, 2 mm).
TEST(MassEstimator, DoesNotTakeAPushForAMassChange) {
  SimulationConfig simulation;
  simulation.set_step(0.001);
  auto* push = simulation.add_pushes();
  push->set_link("Link_Body");
  push->set_start(1.0);
  push->set_duration(0.2);
  push->set_x(150.0);
  const Estimate e = estimate(simulation, 3.0);
  EXPECT_GE(e.left_out, 50);
  EXPECT_LT(e.parameters.head<2>().cwiseAbs().maxCoeff(), 0.25);
  EXPECT_LT(e.parameters.tail<2>().cwiseAbs().maxCoeff(), 2e-3);
}

}  // namespace
}  // namespace momentum::controller
