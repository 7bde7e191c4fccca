// The ROS 2 node names our participants announce: any daemon id becomes a name ROS 2 accepts
// ([A-Za-z_][A-Za-z0-9_]*, at most 255 characters), and a valid one is kept as it is.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "momentum/transport/ros_graph.hpp"

namespace momentum::transport {
namespace {

TEST(RosNodeName, AnyTextBecomesAValidNodeName) {
  const std::regex valid("[A-Za-z_][A-Za-z0-9_]{0,254}");
  for (const std::string& text :
       std::vector<std::string>{"momentumd-42", "9lives", "", "a b\nc", std::string(300, '7'), "ünïcode", "/ns/node"}) {
    const std::string name = rosNodeName(text);
    EXPECT_TRUE(std::regex_match(name, valid)) << "'" << text << "' gave '" << name << "'";
  }
  EXPECT_EQ(rosNodeName("momentum_controller"), "momentum_controller");
  EXPECT_EQ(rosNodeName("momentumd-42"), "momentumd_42");
  EXPECT_EQ(rosNodeName("9lives"), "_9lives");
  EXPECT_EQ(rosNodeName(""), "momentum");
}

}  // namespace
}  // namespace momentum::transport
