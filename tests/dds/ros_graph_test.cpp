// The ROS 2 node names our participants announce: any daemon id becomes a name ROS 2 accepts
// ([A-Za-z_][A-Za-z0-9_]*, at most 255 characters), and a valid one is kept as it is.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "momentum/transport/ros_graph.hpp"

namespace momentum::transport {
namespace {

// ROS 2's rule for a node name (rmw_validate_node_name), restated.
bool isValidNodeName(const std::string& name) {
  if (name.empty() || name.size() > 255 || std::isdigit(static_cast<unsigned char>(name.front())) != 0) return false;
  for (const char c : name) {
    const bool ascii_alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!ascii_alnum && c != '_') return false;
  }
  return true;
}

TEST(RosNodeName, AnyTextBecomesAValidNodeName) {
  for (const std::string& text :
       std::vector<std::string>{"momentumd-42", "9lives", "", "a b\nc", std::string(300, '7'), "ünïcode", "/ns/node"}) {
    const std::string name = rosNodeName(text);
    EXPECT_TRUE(isValidNodeName(name)) << "'" << text << "' gave '" << name << "'";
  }
  EXPECT_EQ(rosNodeName("momentum_controller"), "momentum_controller");
  EXPECT_EQ(rosNodeName("momentumd-42"), "momentumd_42");
  EXPECT_EQ(rosNodeName("9lives"), "_9lives");
  EXPECT_EQ(rosNodeName(""), "momentum");
}

}  // namespace
}  // namespace momentum::transport
