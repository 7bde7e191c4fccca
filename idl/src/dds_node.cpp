#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/request_checks.hpp"

#include <tinyxml2.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "action_msgsPubSubTypes.h"
#include "momentum/transport/ros_graph.hpp"
#include "momentum_msgsPubSubTypes.h"
#include "sensor_msgsPubSubTypes.h"
#include "std_msgsPubSubTypes.h"
#include "tf2_msgsPubSubTypes.h"
#include "trajectory_msgsPubSubTypes.h"
#include "visualization_msgsPubSubTypes.h"

namespace momentum::transport {

using namespace eprosima::fastdds::dds;

namespace {

struct ChannelSpec {
  const char* topic;
  // Durability. A transient-local writer keeps its last writer_depth samples for readers that join
  // later, and serves volatile readers too; a transient-local reader asks for them.
  bool writer_transient_local, reader_transient_local;
  int writer_depth, reader_depth;
  // > 0: manual-by-topic liveliness with this lease on both ends (a reader learns of a writer
  // whose process is gone within it); 0: automatic and infinite, DDS's default.
  int liveliness_ms = 0;
};

ChannelSpec spec(Channel channel) {
  switch (channel) {
    case Channel::kRequest:
      return {"rt/momentum/plan_request", false, false, 256, 256};
    case Channel::kResult:
      // The writer keeps its last 32 results for re-delivery (each tens of kB): one lost past
      // that is asked again by the client and answered from the daemon's result cache.
      return {"rt/momentum/plan_result", false, false, 32, 256};
    case Channel::kStatus:
      return {"rt/momentum/planner_status", true, true, 1, 16};
    case Channel::kCancel:
      return {"rt/momentum/cancel", false, false, 64, 64};
    case Channel::kProgress:
      return {"rt/momentum/progress", false, false, 16, 64};
    case Channel::kJointTrajectory:
      // The last plan and the last joint state wait for late joiners (RViz, rosbag2, a
      // @foxglove/ros2 node, whose readers ask transient-local and match no volatile writer);
      // our own readers stay volatile: a controller that starts must not execute a plan made
      // before it.
      return {"rt/momentum/joint_trajectory", true, false, 1, 16};
    case Channel::kArmTrajectory:
      // Where a joint_trajectory_controller named arm_controller listens (its ~/joint_trajectory).
      return {"rt/arm_controller/joint_trajectory", true, false, 1, 16};
    case Channel::kBaseTrajectory:
      return {"rt/momentum/base_trajectory", true, false, 1, 16};
    case Channel::kJointStates:
      return {"rt/joint_states", true, false, 1, 1};
    case Channel::kTrackingReport:
      return {"rt/momentum/tracking_report", false, false, 16, 16};
    case Channel::kTrackingSummary:
      return {"rt/momentum/tracking_summary", false, false, 16, 16};
    // tf2's broadcasters write rt/tf volatile, which Foxglove's readers (transient-local) do not
    // match; transient-local depth 1 serves both, as for the joint states. tf_static and the robot
    // description as robot_state_publisher: transient-local, last sample only (each carries all).
    case Channel::kTf:
      return {"rt/tf", true, false, 1, 100};
    case Channel::kTfStatic:
      return {"rt/tf_static", true, true, 1, 1};
    case Channel::kRobotDescription:
      return {"rt/robot_description", true, true, 1, 1};
    case Channel::kLoopGoal:
      return {"rt/momentum/loop_goal", false, false, 16, 16};
    case Channel::kRobotState:
      // As the joint states: the newest one only (planned from, never replayed).
      return {"rt/momentum/robot_state", true, false, 1, 1};
    case Channel::kPlanMarkers:
      // The newest plan's, for a viewer that opens later (RViz's and Foxglove's readers are
      // transient-local).
      return {"rt/momentum/plan_markers", true, true, 1, 1};
    // The Plan action with rcl_action's QoS: its services reliable and volatile (ROS 2's services
    // default, depth 10; our request readers hold more), feedback as a topic's default, status
    // transient-local with the newest array only (a client that joins learns every goal's state).
    case Channel::kActionSendGoal:
      return {"rq/momentum/plan/_action/send_goalRequest", false, false, 10, 64};
    case Channel::kActionSendGoalReply:
      return {"rr/momentum/plan/_action/send_goalReply", false, false, 16, 10};
    case Channel::kActionGetResult:
      return {"rq/momentum/plan/_action/get_resultRequest", false, false, 10, 64};
    case Channel::kActionGetResultReply:
      return {"rr/momentum/plan/_action/get_resultReply", false, false, 16, 10};
    case Channel::kActionCancelGoal:
      return {"rq/momentum/plan/_action/cancel_goalRequest", false, false, 10, 64};
    case Channel::kActionCancelGoalReply:
      return {"rr/momentum/plan/_action/cancel_goalReply", false, false, 16, 10};
    case Channel::kActionFeedback:
      return {"rt/momentum/plan/_action/feedback", false, false, 10, 10};
    case Channel::kActionStatus:
      return {"rt/momentum/plan/_action/status", true, true, 1, 1};
    case Channel::kPlanService:
      return {"rq/momentum/get_planRequest", false, false, 10, 64};
    case Channel::kPlanServiceReply:
      return {"rr/momentum/get_planReply", false, false, 16, 10};
    case Channel::kClientLiveliness:
      return {"rt/momentum/client_liveliness", false, false, 1, 1, 1000};
  }
  throw TransportError("unknown channel");
}

// A generated type whose deserialization failures are counted, not thrown into DDS's threads:
// garbage and truncated samples on our topics are dropped and show up in the count.
template <class Generated>
class CheckedType : public Generated {
 public:
  explicit CheckedType(std::atomic<uint64_t>* dropped) : dropped_(dropped) {}
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = Generated::deserialize(payload, data);
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) dropped_->fetch_add(1, std::memory_order_relaxed);
    return ok;
  }

 private:
  std::atomic<uint64_t>* dropped_;
};

TopicDataType* newType(Channel channel, std::atomic<uint64_t>* dropped) {
  namespace m = momentum_msgs::msg::dds_;
  namespace a = momentum_msgs::action::dds_;
  switch (channel) {
    case Channel::kRequest:
      return new CheckedType<m::PlanRequest_PubSubType>(dropped);
    case Channel::kResult:
      return new CheckedType<m::PlanResult_PubSubType>(dropped);
    case Channel::kStatus:
      return new CheckedType<m::PlannerStatus_PubSubType>(dropped);
    case Channel::kCancel:
      return new CheckedType<m::Cancel_PubSubType>(dropped);
    case Channel::kProgress:
      return new CheckedType<m::Progress_PubSubType>(dropped);
    case Channel::kJointTrajectory:
      return new CheckedType<trajectory_msgs::msg::dds_::JointTrajectory_PubSubType>(dropped);
    case Channel::kArmTrajectory:
      return new CheckedType<trajectory_msgs::msg::dds_::JointTrajectory_PubSubType>(dropped);
    case Channel::kBaseTrajectory:
      return new CheckedType<trajectory_msgs::msg::dds_::MultiDOFJointTrajectory_PubSubType>(dropped);
    case Channel::kJointStates:
      return new CheckedType<sensor_msgs::msg::dds_::JointState_PubSubType>(dropped);
    case Channel::kTrackingReport:
      return new CheckedType<m::TrackingReport_PubSubType>(dropped);
    case Channel::kTrackingSummary:
      return new CheckedType<m::TrackingSummary_PubSubType>(dropped);
    case Channel::kTf:
    case Channel::kTfStatic:
      return new CheckedType<tf2_msgs::msg::dds_::TFMessage_PubSubType>(dropped);
    case Channel::kRobotDescription:
      return new CheckedType<std_msgs::msg::dds_::String_PubSubType>(dropped);
    case Channel::kLoopGoal:
      return new CheckedType<m::LoopGoal_PubSubType>(dropped);
    case Channel::kRobotState:
      return new CheckedType<sensor_msgs::msg::dds_::JointState_PubSubType>(dropped);
    case Channel::kPlanMarkers:
      return new CheckedType<visualization_msgs::msg::dds_::MarkerArray_PubSubType>(dropped);
    case Channel::kActionSendGoal:
      return new CheckedType<a::Plan_SendGoal_Request_PubSubType>(dropped);
    case Channel::kActionSendGoalReply:
      return new CheckedType<a::Plan_SendGoal_Response_PubSubType>(dropped);
    case Channel::kActionGetResult:
      return new CheckedType<a::Plan_GetResult_Request_PubSubType>(dropped);
    case Channel::kActionGetResultReply:
      return new CheckedType<a::Plan_GetResult_Response_PubSubType>(dropped);
    case Channel::kActionCancelGoal:
      return new CheckedType<action_msgs::srv::dds_::CancelGoal_Request_PubSubType>(dropped);
    case Channel::kActionCancelGoalReply:
      return new CheckedType<action_msgs::srv::dds_::CancelGoal_Response_PubSubType>(dropped);
    case Channel::kActionFeedback:
      return new CheckedType<a::Plan_FeedbackMessage_PubSubType>(dropped);
    case Channel::kActionStatus:
      return new CheckedType<action_msgs::msg::dds_::GoalStatusArray_PubSubType>(dropped);
    case Channel::kPlanService:
      return new CheckedType<momentum_msgs::srv::dds_::GetPlan_Request_PubSubType>(dropped);
    case Channel::kPlanServiceReply:
      return new CheckedType<momentum_msgs::srv::dds_::GetPlan_Response_PubSubType>(dropped);
    case Channel::kClientLiveliness:
      return new CheckedType<std_msgs::msg::dds_::String_PubSubType>(dropped);
  }
  throw TransportError("unknown channel");
}

template <class Qos>
void configure(Qos& q, bool transient_local, int depth, int liveliness_ms) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  if (liveliness_ms > 0) {
    // Manual by topic: the writer's own process asserts it (DataWriter::assert_liveliness), and the
    // reader tracks each writer on its own. Fast DDS 2.9 asserts every AUTOMATIC writer it tracks
    // when any participant's automatic assertion arrives: a killed client's writer stayed alive
    // for as long as another client ran (seen in dds.client_vanished).
    q.liveliness().kind = MANUAL_BY_TOPIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = ddsDuration(std::chrono::milliseconds(liveliness_ms));
  }
  q.durability().kind = transient_local ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  // Payloads sized per sample and freed with it: Fast DDS's default (preallocated, grown on demand)
  // keeps each history slot at the largest sample it ever held, so one 1,000-knot plan left its
  // size in every slot of the result and trajectory writers for the daemon's life.
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

}  // namespace

const char* topicName(Channel channel) { return spec(channel).topic; }

bool readsChannel(const DataReader* reader, Channel channel) {
  return reader->get_topicdescription()->get_name() == spec(channel).topic;
}

namespace {

// The participant profile a Fast DDS XML file means for us: its default one, or its only one.
// Fast DDS 2.9 does not apply the default profile of a file loaded at run time, so we look it up.
std::string participantProfileName(const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    throw TransportError("cannot read the Fast DDS profile '" + file + "': " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) throw TransportError("the Fast DDS profile '" + file + "' is empty");
  const tinyxml2::XMLElement* profiles =
      root->Name() == std::string("profiles") ? root : root->FirstChildElement("profiles");
  std::vector<std::string> names;
  for (auto* p = profiles ? profiles->FirstChildElement("participant") : nullptr; p;
       p = p->NextSiblingElement("participant")) {
    const char* name = p->Attribute("profile_name");
    if (name == nullptr) continue;
    if (p->BoolAttribute("is_default_profile", false)) return name;
    names.emplace_back(name);
  }
  if (names.size() != 1) {
    throw TransportError("the Fast DDS profile '" + file +
                         "' needs one participant profile, or one marked is_default_profile=\"true\"");
  }
  return names.front();
}

}  // namespace

eprosima::fastdds::dds::DomainParticipantQos participantQos(const std::string& profile_file) {
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  if (profile_file.empty()) {
    factory->get_default_participant_qos(qos);
    return qos;
  }
  // Once per process: loading a file again redefines its transports, which Fast DDS refuses.
  static std::mutex mutex;
  static std::map<std::string, DomainParticipantQos> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(profile_file);
  if (it == loaded.end()) {
    const std::string name = participantProfileName(profile_file);
    if (factory->load_XML_profiles_file(profile_file) != ReturnCode_t::RETCODE_OK ||
        factory->get_participant_qos_from_profile(name, qos) != ReturnCode_t::RETCODE_OK) {
      throw TransportError("cannot load the Fast DDS profile '" + profile_file + "'");
    }
    it = loaded.emplace(profile_file, qos).first;
  }
  return it->second;
}

// Under DDS-Security a remote participant is discovered first and authenticated after. A failed
// handshake is reported only to the side that saw it fail, so a participant that never becomes
// authorized is refused too: when it leaves, or when it has been pending for too long.
class DdsNode::ParticipantWatch : public DomainParticipantListener {
 public:
  explicit ParticipantWatch(DdsNode* node) : node_(node) {}

  void on_participant_discovery(DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (!node_->secure_) return;
    const std::string guid = toString(info.info.m_guid);
    bool refuse = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (info.status == Status::DISCOVERED_PARTICIPANT) {
        pending_.emplace(guid, std::chrono::steady_clock::now());
      } else if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
        refuse = pending_.erase(guid) > 0;
      }
    }
    if (refuse) node_->refused(guid);
  }

  void onParticipantAuthentication(DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    const std::string guid = toString(info.guid);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_.erase(guid);
    }
    if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) {
      node_->refused(guid);
    }
  }

  void refuseOlderThan(std::chrono::steady_clock::duration age) {
    std::vector<std::string> refused;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      for (auto it = pending_.begin(); it != pending_.end();) {
        if (now - it->second < age) {
          ++it;
          continue;
        }
        refused.push_back(it->first);
        it = pending_.erase(it);
      }
    }
    for (const auto& guid : refused) node_->refused(guid);
  }

 private:
  template <class Guid>
  static std::string toString(const Guid& guid) {
    std::ostringstream s;
    s << guid;
    return s.str();
  }

  DdsNode* node_;
  std::mutex mutex_;
  std::map<std::string, std::chrono::steady_clock::time_point> pending_;  // discovered, not yet authorized
};

void DdsNode::refuseUnauthenticated(std::chrono::steady_clock::duration older_than) {
  watch_->refuseOlderThan(older_than);
}

DdsNode::DdsNode(int domain, const std::string& profile_file, const std::string& ros_node_name,
                 std::chrono::milliseconds lease)
    : watch_(std::make_unique<ParticipantWatch>(this)) {
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos = participantQos(profile_file);
  if (lease > std::chrono::milliseconds::zero()) {
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.leaseDuration = ddsDuration(lease);
    discovery.leaseDuration_announcementperiod = ddsDuration(lease / 4);
  }
  qos.name(rosNodeName(ros_node_name));
  if (qos.user_data().empty()) {
    const std::string enclave = kRosParticipantUserData;
    qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));
  }
  for (const auto& property : qos.properties().properties()) {
    if (property.name() == "dds.sec.auth.plugin") secure_ = true;
  }
  // No status in the mask: the readers' and writers' own listeners keep their events; the
  // authentication callback is not a status and comes regardless.
  participant_ = factory->create_participant(static_cast<DomainId_t>(domain), qos, watch_.get(), StatusMask::none());
  if (participant_ == nullptr)
    throw TransportError("cannot create a DDS participant on domain " + std::to_string(domain));
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw TransportError("cannot create the DDS publisher and subscriber");
  ros_graph_ =
      std::make_unique<RosGraph>(participant_, publisher_, ros_node_name, rosGidLayout(std::getenv("ROS_DISTRO")));
}

bool DdsNode::inRosGraph() const { return ros_graph_->present(); }

void DdsNode::onRefusedParticipant(std::function<void(const std::string& guid)> handler) {
  std::lock_guard<std::mutex> lock(refused_mutex_);
  refused_handler_ = std::move(handler);
  if (!refused_handler_) return;
  for (const auto& guid : unreported_) refused_handler_(guid);
  unreported_.clear();
}

void DdsNode::refused(const std::string& guid) {
  std::lock_guard<std::mutex> lock(refused_mutex_);
  // Once per participant: one that keeps knocking is re-discovered and refused again and again.
  if (refused_guids_.size() >= 4096) refused_guids_.clear();
  if (!refused_guids_.insert(guid).second) return;
  if (refused_handler_) {
    refused_handler_(guid);
  } else if (unreported_.size() < 256) {
    unreported_.push_back(guid);
  }
}

DdsNode::~DdsNode() {
  ros_graph_.reset();  // its thread writes on the participant's writer
  if (participant_ != nullptr) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

Topic* DdsNode::topic(Channel channel) {
  Topic*& t = topics_[static_cast<size_t>(channel)];
  if (t == nullptr) {
    TypeSupport type(newType(channel, &dropped_[static_cast<size_t>(channel)]));
    type.register_type(participant_);
    t = participant_->create_topic(spec(channel).topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw TransportError(std::string("cannot create the DDS topic ") + spec(channel).topic);
  }
  return t;
}

eprosima::fastrtps::Duration_t ddsDuration(std::chrono::milliseconds ms) {
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ms.count() / 1000),
                                        static_cast<uint32_t>((ms.count() % 1000) * 1000000));
}

std::string clientPartition(const std::string& client_id) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  if (!idProblem(client_id, "client_id").empty()) return "momentum_client_invalid_id";
  std::string partition = "momentum_client_";
  for (const char c : client_id) {
    if (c == '*' || c == '?' || c == '[' || c == ']' || c == '%' || c == '\\') {
      partition += '%';
      partition += kHex[static_cast<unsigned char>(c) >> 4];
      partition += kHex[static_cast<unsigned char>(c) & 15];
    } else {
      partition += c;
    }
  }
  return partition;
}

DataWriter* DdsNode::writer(Channel channel, DataWriterListener* listener) {
  return createWriter(publisher_, channel, listener);
}

DataWriter* DdsNode::writer(Channel channel, DataWriterListener* listener, const std::string& partition) {
  PublisherQos qos = PUBLISHER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  Publisher* publisher = participant_->create_publisher(qos);
  if (publisher == nullptr) throw TransportError("cannot create a DDS publisher for partition " + partition);
  try {
    return createWriter(publisher, channel, listener);
  } catch (const TransportError&) {
    participant_->delete_publisher(publisher);
    throw;
  }
}

void DdsNode::deleteWriter(DataWriter* writer) {
  Publisher* publisher = const_cast<Publisher*>(writer->get_publisher());
  ros_graph_->removeWriter(writer->guid());
  publisher->delete_datawriter(writer);
  if (publisher != publisher_) participant_->delete_publisher(publisher);
}

DataReader* DdsNode::reader(Channel channel, DataReaderListener* listener, const std::string& partition) {
  SubscriberQos qos = SUBSCRIBER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  Subscriber* subscriber = participant_->create_subscriber(qos);
  if (subscriber == nullptr) throw TransportError("cannot create a DDS subscriber for partition " + partition);
  try {
    return createReader(subscriber, channel, listener);
  } catch (const TransportError&) {
    participant_->delete_subscriber(subscriber);
    throw;
  }
}

DataWriter* DdsNode::createWriter(Publisher* publisher, Channel channel, DataWriterListener* listener) {
  const ChannelSpec s = spec(channel);
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  configure(qos, s.writer_transient_local, s.writer_depth, s.liveliness_ms);
  DataWriter* w = publisher->create_datawriter(topic(channel), qos, listener);
  if (w == nullptr) {
    throw TransportError(std::string("cannot create a DDS writer on ") + s.topic +
                         (secure_ ? " (does this identity's DDS-Security permissions allow publishing it?)" : ""));
  }
  ros_graph_->addWriter(w->guid());
  return w;
}

DataReader* DdsNode::reader(Channel channel, DataReaderListener* listener) {
  return createReader(subscriber_, channel, listener);
}

DataReader* DdsNode::createReader(Subscriber* subscriber, Channel channel, DataReaderListener* listener) {
  const ChannelSpec s = spec(channel);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  configure(qos, s.reader_transient_local, s.reader_depth, s.liveliness_ms);
  DataReader* r = subscriber->create_datareader(topic(channel), qos, listener);
  if (r == nullptr) {
    throw TransportError(std::string("cannot create a DDS reader on ") + s.topic +
                         (secure_ ? " (does this identity's DDS-Security permissions allow subscribing to it?)" : ""));
  }
  ros_graph_->addReader(r->guid());
  return r;
}

uint64_t DdsNode::malformedSamples(Channel channel) const {
  return dropped_[static_cast<size_t>(channel)].load(std::memory_order_relaxed);
}

std::string DdsNode::property(const std::string& name) const {
  for (const auto& p : participant_->get_qos().properties().properties()) {
    if (p.name() == name) return p.value();
  }
  return "";
}

std::string DdsNode::guid() const {
  std::ostringstream s;
  s << participant_->guid();
  return s.str();
}

}  // namespace momentum::transport
