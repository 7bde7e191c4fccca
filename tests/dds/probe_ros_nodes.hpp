#pragma once
#include <string>

// dds_probe ros_nodes DOMAIN PROFILE N TIMEOUT_S: the ROS 2 graph as ROS 2 tools build it (ros2
// node list / node info): waits until N participants have announced their ROS nodes on
// ros_discovery_info and every endpoint they list has been discovered, then prints one line per
// node: whether the announced gid is the announcing participant's GUID, its participant user
// data, and the topics of its writers and readers. Exit 1 at the timeout.
int rosNodes(int domain, const std::string& profile, int participants, double timeout);
