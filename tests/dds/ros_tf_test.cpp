// The tf tree the controller publishes: every URDF link once, under its URDF parent (world for the
// root), the fixed joints' part apart from the moving part, and the transforms composed from world
// equal to the link poses of forward kinematics (itself checked against DART in
// dart_crosscheck_test).
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <map>
#include <sstream>

#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/transport/ros_tf.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

Eigen::Isometry3d toIsometry(const geometry_msgs::msg::dds_::Transform_& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() << t.translation().x(), t.translation().y(), t.translation().z();
  out.linear() =
      Eigen::Quaterniond(t.rotation().w(), t.rotation().x(), t.rotation().y(), t.rotation().z()).toRotationMatrix();
  return out;
}

TEST(TfTree, EveryUrdfLinkUnderItsParentAtItsPose) {
  const Model& model = test::ballbot();
  std::ifstream file(momentum::configDir() + "/ballbot/ballbot.urdf");
  std::stringstream xml;
  xml << file.rdbuf();
  const auto urdf = urdf::parseURDF(xml.str());

  Data data(model);
  std::mt19937 rng(11);
  tf2_msgs::msg::dds_::TFMessage_ fixed, moving;
  for (int trial = 0; trial < 10; ++trial) {
    const test::State s = test::randomState(model, rng);
    forwardKinematics(model, data, s.q);
    transport::fillTransforms(model, data, true, {12, 34}, &fixed);
    transport::fillTransforms(model, data, false, {12, 34}, &moving);

    std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parent_of;
    for (const auto* part : {&fixed, &moving}) {
      for (const auto& t : part->transforms()) {
        EXPECT_EQ(t.header().stamp().sec(), 12);
        EXPECT_TRUE(
            parent_of.emplace(t.child_frame_id(), std::pair{t.header().frame_id(), toIsometry(t.transform())}).second)
            << t.child_frame_id() << " has two parents";
      }
    }
    // Every URDF link, with the URDF's parent (urdfdom's, not our model's).
    std::vector<urdf::LinkSharedPtr> links;
    urdf->getLinks(links);
    ASSERT_EQ(parent_of.size(), links.size());
    for (const auto& link : links) {
      const auto it = parent_of.find(link->name);
      ASSERT_NE(it, parent_of.end()) << link->name;
      EXPECT_EQ(it->second.first, link->parent_joint ? link->parent_joint->parent_link_name : "world") << link->name;
      // Fixed joints in tf_static, the rest in tf.
      const bool is_fixed = link->parent_joint && link->parent_joint->type == urdf::Joint::FIXED;
      bool in_fixed = false;
      for (const auto& t : fixed.transforms()) in_fixed |= t.child_frame_id() == link->name;
      EXPECT_EQ(in_fixed, is_fixed) << link->name;
    }
    // Composed from world, each link where forward kinematics puts it.
    for (size_t f = 0; f < model.frames.size(); ++f) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      std::string name = model.frames[f].name;
      for (int depth = 0; name != "world" && depth < 100; ++depth) {
        const auto& [parent, relative] = parent_of.at(name);
        pose = relative * pose;
        name = parent;
      }
      EXPECT_LE((pose.matrix() - data.frame_pose[f].matrix()).cwiseAbs().maxCoeff(), 1e-9) << model.frames[f].name;
    }
  }
}

}  // namespace
}  // namespace momentum
