// The ROS 2 node names our participants announce: any daemon id becomes a name ROS 2 accepts
// ([A-Za-z_][A-Za-z0-9_]*, at most 255 characters), and a valid one is kept as it is. And the
// announcement in Humble's layout (24-byte gids), read back as a Humble tool reads it.
#include <gtest/gtest.h>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "momentum/transport/ros_graph.hpp"
#include "rmw_dds_common_humblePubSubTypes.h"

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

TEST(RosGidLayout, FollowsRosDistro) {
  EXPECT_EQ(rosGidLayout("humble"), RosGidLayout::k24Bytes);
  EXPECT_EQ(rosGidLayout("foxy"), RosGidLayout::k24Bytes);
  EXPECT_EQ(rosGidLayout("jazzy"), RosGidLayout::k16Bytes);
  EXPECT_EQ(rosGidLayout("rolling"), RosGidLayout::k16Bytes);
  EXPECT_EQ(rosGidLayout(nullptr), RosGidLayout::k16Bytes);
}

namespace humble = rmw_dds_common_humble::msg::dds_;
using namespace eprosima::fastdds::dds;

// A ROS 2 Humble tool's view: ros_discovery_info decoded with 24-byte gids, under ROS 2's type name.
class HumbleInfoType : public humble::ParticipantEntitiesInfo_PubSubType {
 public:
  HumbleInfoType() { setName("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"); }
};

bool isGidOf(const humble::Gid_& gid, const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::array<uint8_t, 24> expected{};
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), expected.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value), expected.begin() + 12);
  return gid.data() == expected;  // the GUID, then 8 zeros
}

TEST(RosGraph, HumbleLayoutIsReadByAHumbleReader) {
  constexpr int kDomain = 91;
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* announcer = factory->create_participant(kDomain, PARTICIPANT_QOS_DEFAULT);
  DomainParticipant* tool = factory->create_participant(kDomain, PARTICIPANT_QOS_DEFAULT);
  ASSERT_NE(announcer, nullptr);
  ASSERT_NE(tool, nullptr);
  Publisher* publisher = announcer->create_publisher(PUBLISHER_QOS_DEFAULT);
  eprosima::fastrtps::rtps::GUID_t endpoint = announcer->guid();
  endpoint.entityId.value[3] = 0x03;  // a made-up writer of this participant
  {
    RosGraph graph(announcer, publisher, "humble_node", RosGidLayout::k24Bytes);
    ASSERT_TRUE(graph.present());
    graph.addWriter(endpoint);

    TypeSupport type(new HumbleInfoType());
    type.register_type(tool);
    Topic* topic = tool->create_topic(kRosDiscoveryTopic, type.get_type_name(), TOPIC_QOS_DEFAULT);
    DataReaderQos qos = DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
    DataReader* reader = tool->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
    ASSERT_NE(reader, nullptr);
    // Other tests' participants may announce on this domain too: ours is the one with its gid.
    bool found = false;
    for (int i = 0; i < 600 && !found; ++i) {  // up to 60 s: discovery under ASan on a loaded machine
      humble::ParticipantEntitiesInfo_ info;
      SampleInfo sample;
      while (reader->take_next_sample(&info, &sample) == ReturnCode_t::RETCODE_OK) {
        if (!sample.valid_data || !isGidOf(info.gid(), announcer->guid())) continue;
        ASSERT_EQ(info.node_entities_info_seq().size(), 1u);
        const auto& node = info.node_entities_info_seq().front();
        EXPECT_EQ(node.node_name(), "humble_node");
        EXPECT_EQ(node.node_namespace(), "/");
        ASSERT_EQ(node.writer_gid_seq().size(), 1u);
        EXPECT_TRUE(isGidOf(node.writer_gid_seq().front(), endpoint));
        found = true;
      }
      if (!found) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_TRUE(found) << "no ros_discovery_info in Humble's layout from the announcing participant";
  }
  tool->delete_contained_entities();
  announcer->delete_contained_entities();
  factory->delete_participant(tool);
  factory->delete_participant(announcer);
}

}  // namespace
}  // namespace momentum::transport
