// The controller keeps the simulated robot up: balancing in place, against a push, with noisy
// sensors; and its config file's mistakes are named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "dart_plant.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller/controller_config.hpp"
#include "support/random_state.hpp"

namespace momentum::controller {
namespace {

ControllerConfig shippedConfig() { return readControllerConfig(momentum::configDir() + "/controller.pbtxt"); }

struct BalanceRun {
  double max_lean = 0.0;  // |lean| over both axes
  double final_ball_offset = 0.0;
  double final_speed = 0.0;
};

BalanceRun balance(const ControllerConfig& config, double seconds) {
  const Model& model = test::ballbot();
  DartPlant plant(model, momentum::configDir() + "/ballbot/ballbot.urdf", config.simulation());
  TrackingController controller(model, config);
  controller.hold(model.neutral_pose);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  ClosedLoopOptions options;
  options.rate = config.rate();
  options.fall_lean = M_PI;  // this test judges the lean itself
  ClosedLoop loop(plant, controller, monitor, options);
  BalanceRun r;
  while (plant.time() < seconds) {
    loop.tick();
    const VectorX q = plant.trueQ();
    r.max_lean = std::max({r.max_lean, std::abs(q[kLeanX] - model.neutral_pose[kLeanX]), std::abs(q[kLeanY])});
    if (r.max_lean > 0.6) break;  // down: DART's integration is not meant for a robot lying on the floor
  }
  const VectorX q = plant.trueQ();
  r.final_ball_offset = std::hypot(q[kBallX], q[kBallY]);
  r.final_speed = std::hypot(plant.trueQd()[kBallX], plant.trueQd()[kBallY]);
  return r;
}

TEST(Balance, StandsStillInPlace) {
  const BalanceRun r = balance(shippedConfig(), 5.0);
  EXPECT_LT(r.max_lean, 1e-3);
  EXPECT_LT(r.final_ball_offset, 1e-3);
}

TEST(Balance, RecoversFromAPush) {
  ControllerConfig config = shippedConfig();
  auto* push = config.mutable_simulation()->add_pushes();  // 60 N for 0.2 s at the torso, sideways and forward
  push->set_start(0.5);
  push->set_duration(0.2);
  push->set_link("Link_Body");
  push->set_x(40.0);
  push->set_y(45.0);
  push->set_offset_z(0.6);
  const BalanceRun r = balance(config, 6.0);
  EXPECT_GT(r.max_lean, 0.005) << "the push must have moved the robot";
  EXPECT_LT(r.max_lean, 15.0 * M_PI / 180.0);
  EXPECT_LT(r.final_ball_offset, 0.05) << "the ball comes back to where it was";
  EXPECT_LT(r.final_speed, 0.02);
}

TEST(Balance, HoldsWithNoisySensors) {
  ControllerConfig config = shippedConfig();
  config.mutable_simulation()->set_position_noise(2e-4);
  config.mutable_simulation()->set_velocity_noise(2e-3);
  const BalanceRun r = balance(config, 5.0);
  EXPECT_LT(r.max_lean, 2.0 * M_PI / 180.0);
  EXPECT_LT(r.final_ball_offset, 0.05);
}

TEST(Balance, WithoutTheLeanLoopItFalls) {
  // The test would pass for any controller if the plant could not fall: zero the inner loop's
  // gains (the config check refuses 0, so nearly 0) and the robot must go down.
  ControllerConfig config = shippedConfig();
  for (auto* axis : {config.mutable_balance()->mutable_x(), config.mutable_balance()->mutable_y()}) {
    axis->set_inner_kp(axis->inner_kp() * 1e-6);
    axis->set_inner_kd(0.0);
    axis->set_inner_ki(0.0);
  }
  auto* push = config.mutable_simulation()->add_pushes();
  push->set_start(0.1);
  push->set_duration(0.1);
  push->set_link("Link_Body");
  push->set_x(20.0);
  EXPECT_GT(balance(config, 3.0).max_lean, 0.3);
}

// A plan from a JointTrajectory names no end effector; the summary still names each of its rows
// (momentum demo --execute indexed the names by the rows and crashed on an empty list).
TEST(TrackingMonitor, NamesItsEndEffectorsWhenThePlanDoesNot) {
  const Model& model = test::ballbot();
  const TrackingMonitor monitor(model, endEffectorLinks(model));
  const TrackingSummary s = monitor.summary({});
  ASSERT_EQ(s.end_effector_names.size(), model.end_effectors.size());
  ASSERT_EQ(s.rms_error.size(), model.end_effectors.size());
  for (size_t i = 0; i < model.end_effectors.size(); ++i)
    EXPECT_EQ(s.end_effector_names[i], model.end_effectors[i].name);
}

TEST(ControllerConfig, MistakesAreNamed) {
  auto expectRefused = [](const std::string& text, const std::string& fragment) {
    const std::string path = ::testing::TempDir() + "/controller_bad.pbtxt";
    { std::ofstream(path) << text; }
    try {
      readControllerConfig(path);
      FAIL() << "accepted; expected '" << fragment << "'";
    } catch (const FileFormatError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string model = "model: \"" + momentum::configDir() + "/ballbot/model.pbtxt\"\n";
  const std::string gains = "balance { x { inner_kp: 1 } y { inner_kp: 1 } }\narms { bandwidth: 60 }\n";
  expectRefused(gains, "model is not set");
  expectRefused(model + gains + "rate: 10\n", "rate must be in [50, 5000] Hz");
  expectRefused(model + "balance { x { inner_kp: 1 } y { } }\narms { bandwidth: 60 }\n",
                "balance.y.inner_kp must not be 0");
  expectRefused(model + gains + "simulation { step: 0.01 }\n", "simulation.step must be in (0, 1/rate] s");
  expectRefused(model + gains + "simulation { pushes { start: 1 } }\n", "simulation.pushes[0] needs");
  expectRefused(model + gains + "gains: 3\n", "gains");
  expectRefused(model + "balance { x { inner_kp: 1 } y { inner_kp: 1 } }\n", "arms: set bandwidth or kp and kd");
}

}  // namespace
}  // namespace momentum::controller
