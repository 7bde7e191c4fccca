// The algorithms refuse arguments of the wrong size or an unknown frame with a message naming the
// argument, instead of reading past the end of a vector.
#include <gtest/gtest.h>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

void expectRefused(const std::function<void()>& call, const std::string& says) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected an error saying " << says;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(ArgumentChecks, WrongSizesAndIndicesAreNamed) {
  const Model& model = test::ballbot();
  Data data(model);
  const VectorX q = model.neutral_pose, short_q = VectorX::Zero(model.nq() - 1), qd = VectorX::Zero(model.nq());
  Matrix6X jacobian(6, model.nq()), narrow(6, model.nq() - 2);
  MatrixX s(model.nq(), model.nu());
  expectRefused([&] { forwardKinematics(model, data, short_q); }, "forwardKinematics: q has size 18, expected 19");
  expectRefused([&] { computeCentroidal(model, data, q, short_q); }, "qd has size 18");
  expectRefused([&] { computeCentroidalDerivatives(model, data, short_q, qd); }, "q has size 18");
  expectRefused([&] { rnea(model, data, q, qd, short_q); }, "rnea: qdd has size 18");
  expectRefused([&] { crba(model, data, short_q); }, "crba: q has size 18");
  expectRefused([&] { gravityVector(model, data, short_q); }, "q has size 18");
  forwardKinematics(model, data, q);
  expectRefused([&] { frameJacobian(model, data, static_cast<int>(model.frames.size()), jacobian); }, "frame");
  expectRefused([&] { frameJacobian(model, data, -1, jacobian); }, "frame -1 is not in");
  expectRefused([&] { frameJacobian(model, data, 0, narrow); }, "jacobian's columns has size 17, expected 19");
  expectRefused([&] { actuationMatrix(model, q, s.leftCols(model.nu() - 1)); }, "s's columns");
  EXPECT_NO_THROW(actuationMatrix(model, q, s));
  EXPECT_NO_THROW(rnea(model, data, q, qd, qd));
}

}  // namespace
}  // namespace momentum
