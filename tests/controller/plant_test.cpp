// The simulated plant is DART's dynamics, independent of ours: its accelerations under any input
// must match M(q)⁻¹ (S(q) u − C q̇ − G) from our model; unactuated, the robot must fall; the torque
// limits must hold; a model error on the plant acts where it is.
#include <gtest/gtest.h>

#include "dart_plant.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/common/install_paths.hpp"
#include "support/random_state.hpp"

namespace momentum::controller {
namespace {

std::string urdf() { return momentum::configDir() + "/ballbot/ballbot.urdf"; }

TEST(DartPlant, AccelerationsUnderInputsMatchOurDynamics) {
  const Model& model = test::ballbot();
  SimulationConfig sim;
  sim.set_step(1e-7);
  DartPlant plant(model, urdf(), sim);
  Data data(model);
  MatrixX s(model.nq(), model.nu());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const auto state = test::randomState(model, rng);
    VectorX u(model.nu());
    for (int i = 0; i < u.size(); ++i) u[i] = (i < 2 ? 200.0 : 20.0) * unit(rng);
    plant.reset(state.q, state.qd);
    plant.apply(u, 1e-7);  // one semi-implicit Euler step: q̇ advances by q̈ dt
    const VectorX dart_qdd = (plant.trueQd() - state.qd) / 1e-7;
    crba(model, data, state.q);
    const MatrixX mass = data.mass_matrix;
    rnea(model, data, state.q, state.qd, VectorX::Zero(model.nq()));
    actuationMatrix(model, state.q, s);
    const VectorX ours = mass.ldlt().solve(s * u - data.tau);
    ASSERT_LE(test::relativeError(dart_qdd, ours), 1e-6) << "trial " << trial;
  }
}

TEST(DartPlant, UnactuatedTheRobotFalls) {
  const Model& model = test::ballbot();
  SimulationConfig sim;
  sim.set_step(0.001);
  DartPlant plant(model, urdf(), sim);
  VectorX q = model.neutral_pose;
  q[kLeanY] += 0.01;  // a slight tip forward
  plant.reset(q, VectorX::Zero(model.nq()));
  const VectorX u = VectorX::Zero(model.nu());
  for (int i = 0; i < 1000 && std::abs(plant.q()[kLeanY]) < 0.5; ++i) plant.apply(u, 0.002);
  EXPECT_GT(std::abs(plant.q()[kLeanY]), 0.5) << "an inverted pendulum on a ball must not stand by itself";
  EXPECT_LT(plant.time(), 2.0);
}

TEST(DartPlant, TorqueLimitsClampTheInputs) {
  const Model& model = test::ballbot();
  SimulationConfig sim;
  sim.set_step(0.001);
  sim.set_torque_limits(true);
  DartPlant plant(model, urdf(), sim);
  VectorX u = VectorX::Constant(model.nu(), 1e4);
  plant.apply(u, 0.002);
  EXPECT_DOUBLE_EQ(plant.appliedInputs()[0], model.limits.effort_max[kBallX]);
  EXPECT_DOUBLE_EQ(plant.appliedInputs()[2], model.limits.effort_max[kYaw]);
  EXPECT_DOUBLE_EQ(plant.appliedInputs()[model.nu() - 1], model.limits.effort_max[model.nq() - 1]);
}

TEST(DartPlant, NoiseIsOnTheMeasurementOnly) {
  const Model& model = test::ballbot();
  SimulationConfig sim;
  sim.set_step(0.001);
  sim.set_position_noise(0.01);
  DartPlant plant(model, urdf(), sim);
  EXPECT_GT((plant.q() - plant.trueQ()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(plant.trueQ(), model.neutral_pose);
}

// Model error on the plant only (simulation.mass_errors), from rest at the neutral pose with no
// input: the body's COM 2 cm toward +x tips the body toward +x faster (a positive lean about y);
// 3 kg in the right hand changes the right arm's accelerations, and the left arm's far less.
TEST(DartPlant, MassErrorsChangeThePlantWhereTheyAre) {
  const Model& model = test::ballbot();
  const auto accelerations = [&](const SimulationConfig& sim) {
    DartPlant plant(model, urdf(), sim);
    plant.reset(model.neutral_pose, VectorX::Zero(model.nq()));
    plant.apply(VectorX::Zero(model.nu()), 1e-4);
    return VectorX(plant.trueQd() / 1e-4);
  };
  SimulationConfig sim;
  sim.set_step(1e-4);
  const VectorX nominal = accelerations(sim);
  SimulationConfig com = sim;
  auto* offset = com.add_mass_errors();
  offset->set_link("Link_Body");
  offset->set_x(0.02);
  const VectorX shifted = accelerations(com);
  EXPECT_GT(shifted[kLeanY] - nominal[kLeanY], 0.05) << "the body tips toward its COM";
  EXPECT_LT(std::abs(shifted[kLeanX] - nominal[kLeanX]), 0.1 * std::abs(shifted[kLeanY] - nominal[kLeanY]));
  SimulationConfig payload = sim;
  auto* hand = payload.add_mass_errors();
  hand->set_link("toolR");
  hand->set_added_mass(3.0);
  const VectorX loaded = accelerations(payload);
  const int left = kBaseDofs, right = kBaseDofs + 7;  // the left arm's 7 joints, then the right arm's
  const double right_change = (loaded - nominal).segment(right, 7).cwiseAbs().maxCoeff();
  const double left_change = (loaded - nominal).segment(left, 7).cwiseAbs().maxCoeff();
  EXPECT_GT(right_change, 0.5) << "rad/s^2";
  EXPECT_LT(left_change, 0.1 * right_change);
}

}  // namespace
}  // namespace momentum::controller
