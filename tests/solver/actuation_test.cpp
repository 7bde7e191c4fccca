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

}  // namespace
}  // namespace momentum
