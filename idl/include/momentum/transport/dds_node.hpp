#pragma once
// One DDS participant with Momentum's three topics registered, and readers and writers with the
// QoS each topic needs. Requests and results: reliable, volatile (replies are correlated with
// related_sample_identity). Planner status: reliable, transient-local, last sample only.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <stdexcept>
#include <string>

namespace momentum::transport {

inline constexpr const char* kRequestTopic = "rt/momentum/plan_request";
inline constexpr const char* kResultTopic = "rt/momentum/plan_result";
inline constexpr const char* kStatusTopic = "rt/momentum/planner_status";

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Channel { kRequest, kResult, kStatus };

class DdsNode {
 public:
  // profile_file: a Fast DDS XML profile whose default participant profile is used ("" = Fast DDS
  // defaults). Throws TransportError when the participant cannot be created.
  DdsNode(int domain, const std::string& profile_file);
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  eprosima::fastdds::dds::DataWriter* writer(Channel channel);
  eprosima::fastdds::dds::DataReader* reader(Channel channel, eprosima::fastdds::dds::DataReaderListener* listener);
  std::string guid() const;

 private:
  eprosima::fastdds::dds::Topic* topic(Channel channel) const;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* request_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* result_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* status_topic_ = nullptr;
};

}  // namespace momentum::transport
