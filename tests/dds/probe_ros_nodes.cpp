#include "probe_ros_nodes.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "momentum/transport/dds_node.hpp"
#include "rmw_dds_commonPubSubTypes.h"

using namespace eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

using Gid = std::array<uint8_t, 16>;

Gid gidOf(const rtps::GUID_t& guid) {
  Gid gid{};
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), gid.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value), gid.begin() + 12);
  return gid;
}

// What builtin discovery tells: each participant's user data, each endpoint's topic.
class Discovered : public DomainParticipantListener {
 public:
  void on_participant_discovery(DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    const auto& data = info.info.m_userData;
    user_data[gidOf(info.info.m_guid)] = std::string(data.begin(), data.end());
  }
  void on_publisher_discovery(DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    topics[gidOf(info.info.guid())] = info.info.topicName().to_string();
  }
  void on_subscriber_discovery(DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    topics[gidOf(info.info.guid())] = info.info.topicName().to_string();
  }
  std::mutex mutex;
  std::map<Gid, std::string> user_data, topics;
};

}  // namespace

int rosNodes(int domain, const std::string& profile, int participants, double timeout) {
  Discovered discovered;
  DomainParticipant* p = DomainParticipantFactory::get_instance()->create_participant(
      static_cast<DomainId_t>(domain), momentum::transport::participantQos(profile), &discovered);
  TypeSupport type(new rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("ros_discovery_info", type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  DataReader* reader = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);

  // The last announcement of each participant (by its gid), with the GUID of the writer that sent it.
  std::map<Gid, std::pair<rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_, rtps::GUID_t>> latest;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
  const auto resolved = [&] {
    if (static_cast<int>(latest.size()) < participants) return false;
    std::lock_guard<std::mutex> lock(discovered.mutex);
    for (const auto& [gid, entry] : latest) {
      for (const auto& node : entry.first.node_entities_info_seq()) {
        for (const auto* list : {&node.writer_gid_seq(), &node.reader_gid_seq()}) {
          for (const auto& g : *list) {
            if (!discovered.topics.count(g.data())) return false;
          }
        }
      }
    }
    return true;
  };
  bool complete = false;
  while (!complete && std::chrono::steady_clock::now() < deadline) {
    rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_ info;
    SampleInfo sample;
    while (reader->take_next_sample(&info, &sample) == ReturnCode_t::RETCODE_OK) {
      if (sample.valid_data) latest[info.gid().data()] = {info, sample.sample_identity.writer_guid()};
    }
    complete = resolved();
    if (!complete) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  {
    std::lock_guard<std::mutex> lock(discovered.mutex);
    for (const auto& [gid, entry] : latest) {
      const auto& [info, writer] = entry;
      // The announcing writer belongs to the participant the gid names.
      Gid writer_participant = gidOf(writer);
      std::fill(writer_participant.begin() + 12, writer_participant.end(), 0);
      Gid announced_participant = gid;
      std::fill(announced_participant.begin() + 12, announced_participant.end(), 0);
      const bool gid_ok = writer_participant == announced_participant && gid[15] == 0xc1;  // ENTITYID_RTPSParticipant
      const auto user_data = discovered.user_data.find(gid);
      for (const auto& node : info.node_entities_info_seq()) {
        const auto topics_of = [&](const auto& list) {
          std::set<std::string> names;
          for (const auto& g : list) {
            const auto t = discovered.topics.find(g.data());
            names.insert(t == discovered.topics.end() ? "(unknown)" : t->second);
          }
          std::ostringstream out;
          for (const auto& n : names) out << " " << n;
          return out.str();
        };
        std::cout << "ros node " << (node.node_namespace() == "/" ? "" : node.node_namespace()) << "/"
                  << node.node_name() << ": participant gid " << (gid_ok ? "ok" : "wrong") << ", user data "
                  << (user_data == discovered.user_data.end() ? "(none)" : user_data->second) << ", writers"
                  << topics_of(node.writer_gid_seq()) << ", readers" << topics_of(node.reader_gid_seq()) << "\n";
      }
    }
  }
  if (!complete) {
    std::lock_guard<std::mutex> lock(discovered.mutex);
    std::cout << "not every participant's ROS nodes and endpoints within " << timeout << " s (" << latest.size()
              << " announcements, " << discovered.user_data.size() << " participants and " << discovered.topics.size()
              << " endpoints discovered; ros_discovery_info writers:";
    for (const auto& [gid, name] : discovered.topics) {
      if (name == "ros_discovery_info") {
        std::cout << " ";
        for (int i = 0; i < 12; ++i) std::cout << std::hex << static_cast<int>(gid[i]) << std::dec;
      }
    }
    std::cout << ")\n";
  }
  p->set_listener(nullptr);
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return complete ? 0 : 1;
}
