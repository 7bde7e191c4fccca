// The actuation map (Model::coordinateOf / inputOf) against the model's own names and the
// actuation matrix S(q) of the full dynamics: input i drives coordinate coordinateOf(i) with unit
// gain, and the lean angles have no input.
#include <gtest/gtest.h>

#include <random>

#include "momentum/algorithms/dynamics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

TEST(Actuation, EveryInputDrivesOneCoordinateAndTheLeanHasNone) {
  const Model& model = test::ballbot();
  const auto names = model.jointNames();
  EXPECT_EQ(names[static_cast<size_t>(Model::coordinateOf(0))], "ball_x");
  EXPECT_EQ(names[static_cast<size_t>(Model::coordinateOf(1))], "ball_y");
  EXPECT_EQ(names[static_cast<size_t>(Model::coordinateOf(2))], "yaw");
  EXPECT_EQ(Model::inputOf(kLeanX), -1);
  EXPECT_EQ(Model::inputOf(kLeanY), -1);
  int actuated = 0;
  for (int k = 0; k < model.nq(); ++k) {
    const int i = Model::inputOf(k);
    if (i < 0) continue;
    ++actuated;
    EXPECT_EQ(Model::coordinateOf(i), k) << names[static_cast<size_t>(k)];
  }
  EXPECT_EQ(actuated, model.nu());
}

TEST(Actuation, TheActuationMatrixDrivesEachInputsCoordinate) {
  const Model& model = test::ballbot();
  std::mt19937 rng(9);
  const auto s = test::randomState(model, rng);
  MatrixX a(model.nq(), model.nu());
  actuationMatrix(model, s.q, a);
  for (int i = 0; i < model.nu(); ++i) {
    const int k = Model::coordinateOf(i);
    EXPECT_EQ(a(k, i), 1.0) << "input " << i;
    for (int j = 0; j < model.nq(); ++j) {
      // Only the ball drive's reaction acts on other coordinates (the body's angles).
      if (j != k && j != kLeanX && j != kLeanY && j != kYaw) {
        EXPECT_EQ(a(j, i), 0.0) << "input " << i << " row " << j;
      }
    }
  }
}

// actuatorInputs inverts S(q) on the actuated rows: the inputs it finds for τ = S(q) u are u,
// whatever the lean (which turns the drive's reaction onto the yaw coordinate).
TEST(Actuation, ActuatorInputsRecoverTheInputsFromTheirGeneralizedForces) {
  const Model& model = test::ballbot();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  MatrixX a(model.nq(), model.nu());
  VectorX u(model.nu()), found(model.nu());
  for (int trial = 0; trial < 50; ++trial) {
    auto s = test::randomState(model, rng);
    s.q[kLeanX] = 0.4 * unit(rng);
    s.q[kLeanY] = 0.4 * unit(rng);
    for (int i = 0; i < model.nu(); ++i) u[i] = 50.0 * unit(rng);
    actuationMatrix(model, s.q, a);
    actuatorInputs(model, s.q, a * u, found);
    EXPECT_LE((found - u).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
}

}  // namespace
}  // namespace momentum
