// The self-collision geometry (algorithms/collision.hpp) on its own: closest points of segments
// against sampling, distance derivatives against finite differences, the ballbot's checked pairs.
// dart_crosscheck_test compares the distances with DART's on the URDF's own shapes.
#include <gtest/gtest.h>

#include <random>

#include "momentum/algorithms/collision.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

TEST(Collision, ClosestPointsOfSegmentsAreTheClosestSampledOnes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto point = [&] { return Vector3(unit(rng), unit(rng), unit(rng)); };
  constexpr int kSamples = 300;
  for (int trial = 0; trial < 60; ++trial) {
    Vector3 p1 = point(), q1 = point(), p2 = point(), q2 = point();
    if (trial % 6 == 1) q1 = p1;                             // a point and a segment
    if (trial % 6 == 2) q2 = p2;                             // a segment and a point
    if (trial % 6 == 3) q1 = p1, q2 = p2;                    // two points
    if (trial % 6 == 4) q2 = p2 + 0.7 * (q1 - p1);           // parallel
    if (trial % 6 == 5) p2 = p1 + 0.3 * (q1 - p1), q2 = q1;  // overlapping, on one line
    Vector3 c1, c2;
    closestPointsOfSegments(p1, q1, p2, q2, c1, c2);
    const double found = (c1 - c2).norm();
    double sampled = kInfinity;
    for (int i = 0; i <= kSamples; ++i) {
      const Vector3 a = p1 + (q1 - p1) * (static_cast<double>(i) / kSamples);
      for (int j = 0; j <= kSamples; ++j) {
        sampled = std::min(sampled, (a - (p2 + (q2 - p2) * (static_cast<double>(j) / kSamples))).norm());
      }
    }
    // The points lie on their segments, none of the samples is closer, and the samples get within
    // their spacing of them.
    EXPECT_LE(((c1 - p1).cross(q1 - p1)).norm(), 1e-12) << trial;
    EXPECT_LE(((c2 - p2).cross(q2 - p2)).norm(), 1e-12) << trial;
    EXPECT_LE(found, sampled + 1e-12) << trial;
    EXPECT_LE(sampled - found, 2.0 * 3.5 / kSamples) << trial;
  }
}

TEST(Collision, DistanceDerivativesMatchFiniteDifferences) {
  const Model& model = test::ballbot();
  Data data(model);
  std::mt19937 rng(11);
  constexpr double kStep = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX q = test::randomState(model, rng).q;
    forwardKinematics(model, data, q);
    for (const CollisionPair& pair : model.collision_pairs) {
      CollisionWitness witness;
      collisionDistance(model, data, pair, &witness);
      for (int j = 0; j < model.nq(); ++j) {
        const double analytic = collisionDistanceDerivative(model, data, pair, witness, j);
        VectorX moved = q;
        moved[j] += kStep;
        forwardKinematics(model, data, moved);
        const double plus = collisionDistance(model, data, pair);
        moved[j] -= 2 * kStep;
        forwardKinematics(model, data, moved);
        const double minus = collisionDistance(model, data, pair);
        forwardKinematics(model, data, q);
        EXPECT_NEAR(analytic, (plus - minus) / (2 * kStep), 1e-6) << "pair " << pair.first << "/" << pair.second;
        if (!movesPair(model, pair, j)) {
          EXPECT_EQ(analytic, 0.0);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(Collision, TheBallbotChecksItsArmsAgainstTheBodyTheBallAndEachOther) {
  const Model& model = test::ballbot();
  EXPECT_EQ(model.collision_margin, 0.02);  // the config's default
  // Every URDF <collision> is a shape: the body's cylinder, the ball, the sensor box, the links.
  EXPECT_EQ(model.collision_shapes.size(), 21u);
  ASSERT_FALSE(model.collision_pairs.empty());
  Data data(model);
  forwardKinematics(model, data, model.neutral_pose);
  bool arm_against_body = false, arm_against_ball = false, arm_against_arm = false;
  for (const CollisionPair& pair : model.collision_pairs) {
    const CollisionShape& a = model.collision_shapes[static_cast<size_t>(pair.first)];
    const CollisionShape& b = model.collision_shapes[static_cast<size_t>(pair.second)];
    EXPECT_GE(a.chain, 0) << a.link << ": the first of a pair is on an arm";
    EXPECT_NE(a.chain, b.chain) << a.link << " / " << b.link;
    EXPECT_NE(model.joints[static_cast<size_t>(a.body)].parent, b.body) << "adjacent " << a.link << " / " << b.link;
    EXPECT_GE(collisionDistance(model, data, pair), model.collision_margin) << a.link << " / " << b.link;
    arm_against_body |= b.link == "Link_Body";
    arm_against_ball |= b.link == "Link_Ball";
    arm_against_arm |= b.chain >= 0;
  }
  EXPECT_TRUE(arm_against_body);
  EXPECT_TRUE(arm_against_ball);
  EXPECT_TRUE(arm_against_arm);
}

}  // namespace
}  // namespace momentum
