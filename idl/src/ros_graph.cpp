#include "momentum/transport/ros_graph.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>

#include "momentum/transport/latched_writer.hpp"
#include "rmw_dds_commonPubSubTypes.h"
#include "rmw_dds_common_humblePubSubTypes.h"

namespace momentum::transport {

using namespace eprosima::fastdds::dds;

namespace {

// rmw_fastrtps's gid: the 12-byte GUID prefix, then the 4-byte entity id.
rmw_dds_common::msg::dds_::Gid_ gidOf(const eprosima::fastrtps::rtps::GUID_t& guid) {
  rmw_dds_common::msg::dds_::Gid_ gid;
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), gid.data().begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value),
            gid.data().begin() + eprosima::fastrtps::rtps::GuidPrefix_t::size);
  return gid;
}

namespace humble = rmw_dds_common_humble::msg::dds_;

humble::Gid_ humbleGid(const rmw_dds_common::msg::dds_::Gid_& gid) {
  humble::Gid_ out;  // zeros after the GUID, as rmw_fastrtps fills rmw_gid_t in Humble
  std::copy(gid.data().begin(), gid.data().end(), out.data().begin());
  return out;
}

humble::ParticipantEntitiesInfo_ humbleInfo(const rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_& info) {
  humble::ParticipantEntitiesInfo_ out;
  out.gid(humbleGid(info.gid()));
  for (const auto& node : info.node_entities_info_seq()) {
    humble::NodeEntitiesInfo_ n;
    n.node_namespace(node.node_namespace());
    n.node_name(node.node_name());
    for (const auto& g : node.reader_gid_seq()) n.reader_gid_seq().push_back(humbleGid(g));
    for (const auto& g : node.writer_gid_seq()) n.writer_gid_seq().push_back(humbleGid(g));
    out.node_entities_info_seq().push_back(std::move(n));
  }
  return out;
}

// The Humble layout under ROS 2's type name: a reader of either distribution matches by name.
class HumbleEntitiesInfoType : public humble::ParticipantEntitiesInfo_PubSubType {
 public:
  HumbleEntitiesInfoType() { setName("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"); }
};

}  // namespace

RosGidLayout rosGidLayout(const char* ros_distro) {
  if (ros_distro == nullptr) return RosGidLayout::k16Bytes;
  const std::string distro = ros_distro;
  return distro == "humble" || distro == "galactic" || distro == "foxy" ? RosGidLayout::k24Bytes
                                                                        : RosGidLayout::k16Bytes;
}

std::string rosNodeName(const std::string& text) {
  std::string name;
  for (const char c : text.substr(0, 255)) {
    name += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' ? c : '_';
  }
  if (name.empty()) return "momentum";
  if (std::isdigit(static_cast<unsigned char>(name.front())) != 0) {
    name.insert(name.begin(), '_');
    name.resize(std::min<size_t>(name.size(), 255));
  }
  return name;
}

RosGraph::RosGraph(DomainParticipant* participant, Publisher* publisher, const std::string& node_name,
                   RosGidLayout layout)
    : layout_(layout) {
  info_.gid(gidOf(participant->guid()));
  info_.node_entities_info_seq().emplace_back();
  info_.node_entities_info_seq().back().node_namespace("/");
  info_.node_entities_info_seq().back().node_name(rosNodeName(node_name));
  TypeSupport type(
      layout == RosGidLayout::k24Bytes
          ? static_cast<TopicDataType*>(new HumbleEntitiesInfoType())
          : static_cast<TopicDataType*>(new rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType()));
  type.register_type(participant);
  Topic* topic = participant->create_topic(kRosDiscoveryTopic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return;
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  writer_ = publisher->create_datawriter(topic, qos);
  if (writer_ == nullptr) {
    participant->delete_topic(topic);
    return;
  }
  publish();
  thread_ = std::thread([this] { rewriteForNewReaders(); });
}

RosGraph::~RosGraph() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RosGraph::rewriteForNewReaders() {
  std::unique_lock<std::mutex> lock(mutex_);
  auto next_refresh = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; })) {
    const bool refresh = std::chrono::steady_clock::now() >= next_refresh;
    if (readerMatchedSince(writer_, &matched_total_) || refresh) publish();
    if (refresh) next_refresh += std::chrono::seconds(2);
  }
}

void RosGraph::addWriter(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::lock_guard<std::mutex> lock(mutex_);
  info_.node_entities_info_seq().front().writer_gid_seq().push_back(gidOf(guid));
  publish();
}

void RosGraph::removeWriter(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& writers = info_.node_entities_info_seq().front().writer_gid_seq();
  const auto gid = gidOf(guid);
  writers.erase(std::remove_if(writers.begin(), writers.end(), [&](const auto& g) { return g.data() == gid.data(); }),
                writers.end());
  publish();
}

void RosGraph::addReader(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::lock_guard<std::mutex> lock(mutex_);
  info_.node_entities_info_seq().front().reader_gid_seq().push_back(gidOf(guid));
  publish();
}

void RosGraph::publish() {
  if (writer_ == nullptr) return;
  if (layout_ == RosGidLayout::k24Bytes) {
    auto humble = humbleInfo(info_);
    writer_->write(&humble);
  } else {
    writer_->write(&info_);
  }
}

}  // namespace momentum::transport
