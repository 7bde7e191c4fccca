#include "momentum/transport/dds_node.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <sstream>

#include "momentum_msgsPubSubTypes.h"

namespace momentum::transport {

using namespace eprosima::fastdds::dds;

namespace {

void reliable(DataWriterQos& q, bool transient, int depth) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = transient ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
}

void reliable(DataReaderQos& q, bool transient, int depth) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = transient ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
}

}  // namespace

DdsNode::DdsNode(int domain, const std::string& profile_file) {
  auto* factory = DomainParticipantFactory::get_instance();
  if (!profile_file.empty() && factory->load_XML_profiles_file(profile_file) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("cannot load the Fast DDS profile '" + profile_file + "'");
  }
  DomainParticipantQos qos;
  factory->get_default_participant_qos(qos);
  qos.name("momentum");
  participant_ = factory->create_participant(static_cast<DomainId_t>(domain), qos);
  if (participant_ == nullptr)
    throw TransportError("cannot create a DDS participant on domain " + std::to_string(domain));
  TypeSupport request(new momentum_msgs::msg::dds_::PlanRequest_PubSubType());
  TypeSupport result(new momentum_msgs::msg::dds_::PlanResult_PubSubType());
  TypeSupport status(new momentum_msgs::msg::dds_::PlannerStatus_PubSubType());
  request.register_type(participant_);
  result.register_type(participant_);
  status.register_type(participant_);
  request_topic_ = participant_->create_topic(kRequestTopic, request.get_type_name(), TOPIC_QOS_DEFAULT);
  result_topic_ = participant_->create_topic(kResultTopic, result.get_type_name(), TOPIC_QOS_DEFAULT);
  status_topic_ = participant_->create_topic(kStatusTopic, status.get_type_name(), TOPIC_QOS_DEFAULT);
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!request_topic_ || !result_topic_ || !status_topic_ || !publisher_ || !subscriber_) {
    throw TransportError("cannot create the DDS topics");
  }
}

DdsNode::~DdsNode() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

Topic* DdsNode::topic(Channel channel) const {
  switch (channel) {
    case Channel::kRequest:
      return request_topic_;
    case Channel::kResult:
      return result_topic_;
    case Channel::kStatus:
      return status_topic_;
  }
  return nullptr;
}

DataWriter* DdsNode::writer(Channel channel) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  reliable(qos, channel == Channel::kStatus, channel == Channel::kStatus ? 1 : 256);
  DataWriter* w = publisher_->create_datawriter(topic(channel), qos);
  if (w == nullptr) throw TransportError("cannot create a DDS writer");
  return w;
}

DataReader* DdsNode::reader(Channel channel, DataReaderListener* listener) {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  reliable(qos, channel == Channel::kStatus, channel == Channel::kStatus ? 16 : 256);
  DataReader* r = subscriber_->create_datareader(topic(channel), qos, listener);
  if (r == nullptr) throw TransportError("cannot create a DDS reader");
  return r;
}

std::string DdsNode::guid() const {
  std::ostringstream s;
  s << participant_->guid();
  return s.str();
}

}  // namespace momentum::transport
