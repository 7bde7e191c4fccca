#pragma once
// A participant's presence in the ROS 2 graph, as rmw_fastrtps makes it: one ROS node whose
// readers and writers are listed, by GUID, on ros_discovery_info (reliable, transient-local, last
// sample only), rewritten whenever the node gains one. ROS 2 tools (ros2 node list, ros2 node info)
// read it to map DDS endpoints to nodes; without it they see topics but no node.
// The announcement is also written again, from a thread of its own, whenever a reader has matched
// since the last look and every 2 s: a late reader does not always get the transient-local sample
// (seen with Fast DDS 2.9 in about one run in four of controller_end_to_end, even with the rewrite
// on match; @foxglove/rtps never gets it, see latched_writer.hpp).
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rmw_dds_common.h"

namespace momentum::transport {

// The topic and the participant user data of rmw_fastrtps (the ROS 2 security enclave, "/").
inline constexpr const char* kRosDiscoveryTopic = "ros_discovery_info";
inline constexpr const char* kRosParticipantUserData = "enclave=/;";

// How ROS 2 distributions lay out ros_discovery_info's gids: 16 bytes (the DDS GUID) from Iron on,
// 24 in Humble and before. Which one a process speaks follows ROS_DISTRO, as in a sourced ROS 2
// environment (rosGidLayout(std::getenv("ROS_DISTRO"))): "humble", "galactic" or "foxy" → 24 bytes;
// anything else, or unset → 16.
enum class RosGidLayout { k16Bytes, k24Bytes };
RosGidLayout rosGidLayout(const char* ros_distro);

// A valid ROS node name from any text: characters other than [A-Za-z0-9_] become '_', a leading
// digit gets a '_' before it, at most 255 characters; "" gives "momentum".
std::string rosNodeName(const std::string& text);

class RosGraph {
 public:
  // Creates the ros_discovery_info writer. When it cannot be created (DDS-Security permissions
  // issued before the topic was granted) the node stays out of the ROS graph: present() is false.
  RosGraph(eprosima::fastdds::dds::DomainParticipant* participant, eprosima::fastdds::dds::Publisher* publisher,
           const std::string& node_name, RosGidLayout layout = RosGidLayout::k16Bytes);
  ~RosGraph();
  RosGraph(const RosGraph&) = delete;
  RosGraph& operator=(const RosGraph&) = delete;
  bool present() const { return writer_ != nullptr; }
  void addWriter(const eprosima::fastrtps::rtps::GUID_t& guid);
  void removeWriter(const eprosima::fastrtps::rtps::GUID_t& guid);
  void addReader(const eprosima::fastrtps::rtps::GUID_t& guid);

 private:
  void publish();
  void rewriteForNewReaders();

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  int32_t matched_total_ = 0;
  std::thread thread_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  RosGidLayout layout_;
  rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_ info_;  // in the 16-byte layout; converted to write
};

}  // namespace momentum::transport
