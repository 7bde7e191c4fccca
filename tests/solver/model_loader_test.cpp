// Loading models: the ballbot's structure, and a clear error for each kind of bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

std::string ballbotUrdf() { return readFile(momentum::configDir() + "/ballbot/ballbot.urdf"); }
config::ModelConfig ballbotConfig() { return readModelConfig(defaultModelConfigPath()); }

void expectError(const config::ModelConfig& config, const std::string& urdf, const std::string& fragment) {
  try {
    buildModel(config, urdf);
    FAIL() << "expected an error mentioning '" << fragment << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ModelLoader, BallbotHasThePapersCoordinates) {
  const Model& model = test::ballbot();
  ASSERT_EQ(model.nq(), 19);
  EXPECT_EQ(model.nu(), 17);
  const std::vector<std::string> expected = {"ball_x", "ball_y", "lean_x", "lean_y", "yaw",  "JLA1", "JLA2",
                                             "JLA3",   "JLA4",   "JLA5",   "JLA6",   "JLA7", "JRA1", "JRA2",
                                             "JRA3",   "JRA4",   "JRA5",   "JRA6",   "JRA7"};
  EXPECT_EQ(model.jointNames(), expected);
  ASSERT_EQ(model.end_effectors.size(), 2u);
  EXPECT_EQ(model.end_effectors[0].name, "left");
  EXPECT_EQ(model.frames[static_cast<size_t>(model.end_effectors[0].frame)].name, "toolL");
  EXPECT_DOUBLE_EQ(model.ball_radius, 0.105838);
  EXPECT_DOUBLE_EQ(model.ball_mass, 2.72);
  EXPECT_DOUBLE_EQ(model.ball_inertia, 0.0122);
  EXPECT_DOUBLE_EQ(model.limits.q_upper[model.jointIndex("JRA2")], 1.57079632679);
  EXPECT_DOUBLE_EQ(model.limits.qd_max[model.jointIndex("JLA5")], 3.0);
  EXPECT_DOUBLE_EQ(model.limits.effort_max[model.jointIndex("JLA5")], 30.0);
  // Fixed links are merged: the shoulders, hands and sensor mount add no coordinates.
  EXPECT_EQ(model.frames[static_cast<size_t>(model.frameIndex("RArm0"))].body, model.body_index);
  EXPECT_EQ(model.frames[static_cast<size_t>(model.frameIndex("R_bh_base_link"))].body, model.jointIndex("JRA7"));
}

TEST(ModelLoader, UnknownLinksAreNamed) {
  auto config = ballbotConfig();
  config.set_ball_link("Link_Wheel");
  expectError(config, ballbotUrdf(), "ball_link 'Link_Wheel'");
  config = ballbotConfig();
  config.set_body_link("Torso");
  expectError(config, ballbotUrdf(), "body_link 'Torso'");
  config = ballbotConfig();
  config.mutable_end_effectors(1)->set_frame("toolX");
  expectError(config, ballbotUrdf(), "frame 'toolX'");
}

TEST(ModelLoader, BadNumbersInTheConfigAreNamed) {
  auto config = ballbotConfig();
  config.set_ball_radius(-1.0);
  expectError(config, ballbotUrdf(), "ball_radius");
  config = ballbotConfig();
  config.mutable_base_limits()->set_lean_angle(std::nan(""));
  expectError(config, ballbotUrdf(), "base_limits.lean_angle");
}

TEST(ModelLoader, MalformedUrdf) {
  expectError(ballbotConfig(), "<robot name='x'><link name='a'>", "malformed URDF");
  std::string urdf = ballbotUrdf();
  const auto at = urdf.find("<mass value=\"2.72\"/>");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, 20, "<mass value=\"nan\"/>");
  EXPECT_THROW(buildModel(ballbotConfig(), urdf), ModelError);
}

TEST(ModelLoader, MalformedConfigNamesTheLine) {
  const std::string path = ::testing::TempDir() + "/bad_model.pbtxt";
  std::ofstream(path) << "urdf: \"ballbot.urdf\"\nball_radius: 0.1\nwheel_count: 3\n";
  try {
    loadModel(path);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wheel_count"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadModel("/nonexistent/model.pbtxt"), ModelError);
}

}  // namespace
}  // namespace momentum
