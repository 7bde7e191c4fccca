// A raw DDS participant for the end-to-end tests, outside the client library:
//   dds_probe trajectory DOMAIN PROFILE TIMEOUT_S [late]  waits for one JointTrajectory and prints
//                                                  it (late: as a reader that joins after it was
//                                                  sent, transient-local like RViz's)
//   dds_probe ros_trajectories DOMAIN PROFILE TIMEOUT_S   as a late transient-local reader (as ROS 2
//                                                  tools are): the last arm trajectory and base
//                                                  trajectory, printed
//   dds_probe ros_graph DOMAIN PROFILE TIMEOUT_S [tf]     likewise rt/robot_description (from the
//                                                  daemon); with tf, rt/tf_static and one rt/tf
//                                                  (from the controller) instead
//   dds_probe ros_nodes DOMAIN PROFILE N TIMEOUT_S  the ROS 2 nodes of N participants (probe_ros_nodes.hpp)
//   dds_probe garbage DOMAIN PROFILE                writes random and truncated samples, and ones
//                                                  whose lengths lie, on the request topic
//   dds_probe oversized DOMAIN PROFILE              writes a well-formed request of 4 MB
//   dds_probe summaries DOMAIN PROFILE N TIMEOUT_S  prints N tracking summaries of the controller
//   dds_probe cancel_all DOMAIN PROFILE SECONDS     cancels every job it sees on the progress topic
//                                                  (from a participant that requested none of them)
//   dds_probe fake_daemons DOMAIN PROFILE N SECONDS MODEL_HASH ID [reads]
//                                                  heartbeats of N made-up daemons (idle, accepting,
//                                                  up 1,000 s, serving MODEL_HASH) that never plan,
//                                                  ids ID0, ID1, ... (N = 1: ID); with reads, the
//                                                  participant also reads the request topic
//   dds_probe untargeted DOMAIN PROFILE N SECONDS [TARGET]
//                                                  N requests that name no daemon (or TARGET);
//                                                  counts the answers per request
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "momentum/transport/dds_node.hpp"
#include "momentum_msgsPubSubTypes.h"
#include "probe_ros_nodes.hpp"
#include "std_msgsPubSubTypes.h"
#include "tf2_msgsPubSubTypes.h"
#include "trajectory_msgsPubSubTypes.h"
#include "visualization_msgsPubSubTypes.h"

using namespace eprosima::fastdds::dds;
namespace m = momentum_msgs::msg::dds_;

namespace {

// Any bytes, published under the PlanRequest_ type name: what a buggy or hostile writer sends.
class RawBytesType : public TopicDataType {
 public:
  RawBytesType() {
    setName("momentum_msgs::msg::dds_::PlanRequest_");
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<std::vector<unsigned char>*>(data);
    if (bytes.size() > payload->max_size) return false;
    if (!bytes.empty()) std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<uint32_t>(static_cast<std::vector<unsigned char>*>(data)->size()); };
  }
  void* createData() override { return new std::vector<unsigned char>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<unsigned char>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

DomainParticipant* participant(int domain, const std::string& profile) {
  return DomainParticipantFactory::get_instance()->create_participant(static_cast<DomainId_t>(domain),
                                                                      momentum::transport::participantQos(profile));
}

// Until the writer has matched a reader, plus a second: a volatile reader drops what a writer
// sends before the reader's side of the match is made.
bool waitMatched(DataWriter* writer, int seconds) {
  for (int i = 0; i < seconds * 50; ++i) {
    PublicationMatchedStatus s;
    writer->get_publication_matched_status(s);
    if (s.current_count > 0) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

DataReaderQos reliableReader() {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  return q;
}

DataWriterQos reliableWriter() {
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_ALL_HISTORY_QOS;
  return q;
}

// What a hostile participant can do with the job keys on the progress topic: cancel every job it
// sees there (once each), for `seconds`.
int cancelAll(int domain, const std::string& profile, double seconds) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport cancel_type(new m::Cancel_PubSubType());
  TypeSupport progress_type(new m::Progress_PubSubType());
  cancel_type.register_type(p);
  progress_type.register_type(p);
  DataWriter* writer =
      p->create_publisher(PUBLISHER_QOS_DEFAULT)
          ->create_datawriter(p->create_topic("rt/momentum/cancel", cancel_type.get_type_name(), TOPIC_QOS_DEFAULT),
                              reliableWriter());
  DataReaderQos reliable = reliableReader();
  DataReader* reader =
      p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)
          ->create_datareader(p->create_topic("rt/momentum/progress", progress_type.get_type_name(), TOPIC_QOS_DEFAULT),
                              reliable);
  std::set<std::pair<std::string, std::string>> cancelled;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  m::Progress_ progress;
  SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    while (reader->take_next_sample(&progress, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !cancelled.insert({progress.client_id(), progress.request_id()}).second) continue;
      m::Cancel_ c;
      c.client_id(progress.client_id());
      c.request_id(progress.request_id());
      // Reported when written, not when acknowledged: a reliable writer's acknowledgement can wait
      // for the next heartbeat (3 s), and the test reads this file as soon as its jobs are done
      // (one line of two was missing in CI on 2026-12-24). That the daemon got each cancel, its log says.
      const bool sent = writer->write(&c);
      std::cout << std::string(sent ? "cancel sent: " : "cancel not sent: ") + progress.client_id() + " " +
                       progress.request_id() + "\n"
                << std::flush;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

int garbage(int domain, const std::string& profile) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport raw(new RawBytesType());
  raw.register_type(p);
  Topic* topic = p->create_topic("rt/momentum/plan_request", raw.get_type_name(), TOPIC_QOS_DEFAULT);
  DataWriter* writer = p->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(topic, reliableWriter());
  if (!waitMatched(writer, 10)) {
    std::cerr << "dds_probe: no daemon matched the raw request writer\n";
    return 2;
  }
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  int sent = 0;
  // A real request, truncated at every few bytes.
  m::PlanRequest_ request;
  request.request_id("garbage-1");
  request.client_id("dds_probe");
  request.task().name("truncated");
  request.task().intervals(40);
  request.task().dt(0.1);
  request.task().q0(std::vector<double>(19, 0.0));
  m::PlanRequest_PubSubType typed;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(typed.getSerializedSizeProvider(&request)());
  typed.serialize(&request, &payload);
  for (uint32_t cut = 1; cut < payload.length; cut += 7) {
    std::vector<unsigned char> bytes(payload.data, payload.data + cut);
    sent += writer->write(&bytes) ? 1 : 0;
  }
  // Length fields that claim far more than the sample holds.
  std::vector<unsigned char> liar(payload.data, payload.data + payload.length);
  for (size_t i = 4; i + 4 <= liar.size(); i += 4) {
    auto copy = liar;
    const uint32_t huge = 0x7fffffffu;
    std::memcpy(copy.data() + i, &huge, 4);
    sent += writer->write(&copy) ? 1 : 0;
  }
  // Last: a reliable reader never acknowledges a sample too short to carry an encapsulation, and
  // so takes nothing more from this writer after it.
  // Random payloads of many sizes.
  for (int n : {0, 1, 3, 4, 7, 16, 64, 200, 1000, 5000, 60000}) {
    std::vector<unsigned char> bytes(static_cast<size_t>(n));
    for (auto& b : bytes) b = static_cast<unsigned char>(byte(rng));
    sent += writer->write(&bytes) ? 1 : 0;
  }
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  std::cout << "garbage samples sent: " << sent << "\n";
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return 0;
}

// A well-formed request far past the size limits (3 MB of initial state, a 1 MB name).
int oversized(int domain, const std::string& profile) {
  DomainParticipant* q = participant(domain, profile);
  TypeSupport request_type(new m::PlanRequest_PubSubType());
  request_type.register_type(q);
  Topic* t = q->create_topic("rt/momentum/plan_request", request_type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataWriter* big_writer = q->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(t, reliableWriter());
  if (!waitMatched(big_writer, 10)) return 2;
  m::PlanRequest_ big;
  big.request_id("oversized-1");
  big.client_id("dds_probe");
  big.task().name(std::string(1 << 20, 'n'));
  big.task().intervals(40);
  big.task().dt(0.1);
  big.task().q0(std::vector<double>(400000, 0.0));
  const bool big_sent = big_writer->write(&big);
  big_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(20, 0));
  std::cout << "oversized request sent: " << (big_sent ? "yes" : "no") << "\n";
  q->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(q);
  return 0;
}

int trajectory(int domain, const std::string& profile, double timeout, bool late) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport type(new trajectory_msgs::msg::dds_::JointTrajectory_PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("rt/momentum/joint_trajectory", type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  if (late) qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  DataReader* reader = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
  std::cout << "listening\n" << std::flush;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
  trajectory_msgs::msg::dds_::JointTrajectory_ t;
  SampleInfo info;
  int rc = 1;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      const auto& last = t.points().back();
      std::cout << "joint_trajectory: " << t.joint_names().size() << " joints, " << t.points().size()
                << " points, frame " << t.header().frame_id() << ", first joint " << t.joint_names().front()
                << ", last point at " << last.time_from_start().sec() << " s " << last.time_from_start().nanosec()
                << " ns, " << last.positions().size() << " positions, " << last.effort().size() << " efforts\n";
      rc = 0;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  if (rc != 0) std::cout << "no joint_trajectory within " << timeout << " s\n";
  return rc;
}

// One sample of a transient-local topic, as a late-joining ROS 2 tool reads it; false at the deadline.
template <class PubSubType, class Message>
bool lastSample(DomainParticipant* p, const char* topic_name, double timeout, Message* out,
                bool transient_local = true) {
  TypeSupport type(new PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic(topic_name, type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  // Volatile for rt/tf, as tf2's listeners read it (a transient-local reader matches no volatile writer).
  qos.durability().kind = transient_local ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  DataReader* reader = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
  SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader->take_next_sample(out, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int rosTrajectories(int domain, const std::string& profile, double timeout) {
  DomainParticipant* p = participant(domain, profile);
  namespace tm = trajectory_msgs::msg::dds_;
  tm::JointTrajectory_ arms;
  tm::MultiDOFJointTrajectory_ base;
  int rc = 0;
  if (lastSample<tm::JointTrajectory_PubSubType>(p, "rt/arm_controller/joint_trajectory", timeout, &arms)) {
    const auto& last = arms.points().back();
    std::cout << "arm_trajectory: " << arms.joint_names().size() << " joints, " << arms.points().size()
              << " points, first joint " << arms.joint_names().front() << ", last joint " << arms.joint_names().back()
              << ", " << last.positions().size() << " positions, " << last.velocities().size() << " velocities, "
              << last.accelerations().size() << " accelerations, " << last.effort().size() << " efforts\n";
  } else {
    std::cout << "no arm trajectory within " << timeout << " s\n";
    rc = 1;
  }
  visualization_msgs::msg::dds_::MarkerArray_ markers;
  if (lastSample<visualization_msgs::msg::dds_::MarkerArray_PubSubType>(p, "rt/momentum/plan_markers", timeout,
                                                                        &markers)) {
    std::cout << "plan_markers: " << markers.markers().size() << " markers, frame "
              << markers.markers().back().header().frame_id() << ", first action " << markers.markers().front().action()
              << ", path of " << markers.markers()[1].points().size() << " points\n";
  } else {
    std::cout << "no plan markers within " << timeout << " s\n";
    rc = 1;
  }
  if (lastSample<tm::MultiDOFJointTrajectory_PubSubType>(p, "rt/momentum/base_trajectory", timeout, &base)) {
    const auto& last = base.points().back();
    const auto& r = last.transforms().front().rotation();
    std::cout << "base_trajectory: joint " << base.joint_names().front() << ", " << base.points().size()
              << " points, frame " << base.header().frame_id() << ", last z "
              << last.transforms().front().translation().z() << " m, last rotation norm "
              << std::sqrt(r.x() * r.x() + r.y() * r.y() + r.z() * r.z() + r.w() * r.w()) << "\n";
  } else {
    std::cout << "no base trajectory within " << timeout << " s\n";
    rc = 1;
  }
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return rc;
}

int rosGraph(int domain, const std::string& profile, double timeout, bool tf) {
  DomainParticipant* p = participant(domain, profile);
  int rc = 0;
  if (!tf) {
    std_msgs::msg::dds_::String_ description;
    if (lastSample<std_msgs::msg::dds_::String_PubSubType>(p, "rt/robot_description", timeout, &description)) {
      const std::string& urdf = description.data();
      std::cout << "robot_description: " << urdf.size() << " bytes, "
                << (urdf.find("<robot") != std::string::npos ? "a URDF" : "not a URDF") << "\n";
    } else {
      std::cout << "no robot_description within " << timeout << " s\n";
      rc = 1;
    }
  } else {
    tf2_msgs::msg::dds_::TFMessage_ fixed, moving;
    const auto print = [](const char* what, const tf2_msgs::msg::dds_::TFMessage_& m) {
      std::cout << what << ": " << m.transforms().size() << " transforms";
      for (const auto& t : m.transforms()) {
        if (t.header().frame_id() == "world") std::cout << ", world -> " << t.child_frame_id();
      }
      std::cout << "\n";
    };
    if (lastSample<tf2_msgs::msg::dds_::TFMessage_PubSubType>(p, "rt/tf_static", timeout, &fixed)) {
      print("tf_static", fixed);
    } else {
      std::cout << "no tf_static within " << timeout << " s\n";
      rc = 1;
    }
    if (lastSample<tf2_msgs::msg::dds_::TFMessage_PubSubType>(p, "rt/tf", timeout, &moving, false)) {
      print("tf", moving);
    } else {
      std::cout << "no tf within " << timeout << " s\n";
      rc = 1;
    }
  }
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return rc;
}

// A participant that should not be let in (no certificate, a certificate from another CA, or
// one whose permissions deny it): tries to publish a plan request and to read everyone's plans for
// `seconds`, and prints what it managed. Under DDS-Security all of it should come to nothing.
// partition: the DDS partition it reads in ("" the default one; "*" any).
int eavesdrop(int domain, const std::string& profile, double seconds, const std::string& partition) {
  DomainParticipant* p = participant(domain, profile);
  if (p == nullptr) {
    std::cout << "participant: refused\n";
    return 0;
  }
  TypeSupport request_type(new m::PlanRequest_PubSubType());
  TypeSupport result_type(new m::PlanResult_PubSubType());
  TypeSupport trajectory_type(new trajectory_msgs::msg::dds_::JointTrajectory_PubSubType());
  for (TypeSupport* t : {&request_type, &result_type, &trajectory_type}) t->register_type(p);
  auto* publisher = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  SubscriberQos subscriber_qos = SUBSCRIBER_QOS_DEFAULT;
  if (!partition.empty()) subscriber_qos.partition().push_back(partition.c_str());
  auto* subscriber = p->create_subscriber(subscriber_qos);
  DataReaderQos reliable = reliableReader();
  auto open_reader = [&](const char* topic, TypeSupport& type) -> DataReader* {
    DataReader* r =
        subscriber->create_datareader(p->create_topic(topic, type.get_type_name(), TOPIC_QOS_DEFAULT), reliable);
    // One write per line: Fast DDS's logging thread writes to std::cout too, between our inserts.
    std::cout << std::string(topic) + " reader: " + (r ? "created" : "refused") + "\n" << std::flush;
    return r;
  };
  DataReader* results = open_reader("rt/momentum/plan_result", result_type);
  DataReader* trajectories = open_reader("rt/momentum/joint_trajectory", trajectory_type);
  DataWriter* requests = publisher->create_datawriter(
      p->create_topic("rt/momentum/plan_request", request_type.get_type_name(), TOPIC_QOS_DEFAULT), reliableWriter());
  std::cout << std::string("rt/momentum/plan_request writer: ") + (requests ? "created" : "refused") + "\n"
            << std::flush;
  int result_samples = 0, trajectory_samples = 0, sent = 0, matched = 0;
  m::PlanRequest_ request;
  request.request_id("eavesdrop-1");
  // A reader in a partition is a permitted client's probe (tests/security): told apart in the log.
  request.client_id(partition.empty() ? "eavesdrop" : "partition-reader");
  request.task().name("eavesdrop");
  request.task().intervals(40);
  request.task().dt(0.1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  auto next_send = std::chrono::steady_clock::now();
  m::PlanResult_ result;
  trajectory_msgs::msg::dds_::JointTrajectory_ trajectory;
  SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    if (requests != nullptr && std::chrono::steady_clock::now() >= next_send) {
      PublicationMatchedStatus status;
      requests->get_publication_matched_status(status);
      matched = std::max(matched, status.current_count);
      sent += requests->write(&request) ? 1 : 0;
      next_send += std::chrono::seconds(1);
    }
    while (results && results->take_next_sample(&result, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++result_samples;
      std::cout << "plan result read: task " + result.task_name() + "\n" << std::flush;  // as it comes
    }
    while (trajectories && trajectories->take_next_sample(&trajectory, &info) == ReturnCode_t::RETCODE_OK) {
      trajectory_samples += info.valid_data;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::cout << "requests written: " << sent << ", matched by a daemon: " << matched << "\n";
  std::cout << "plan results read: " << result_samples << "\njoint trajectories read: " << trajectory_samples << "\n";
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return 0;
}

}  // namespace

// Prints each TrackingSummary_ the controller publishes until `count` have arrived.
int summaries(int domain, const std::string& profile, int count, double timeout) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport type(new m::TrackingSummary_PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("rt/momentum/tracking_summary", type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.history().depth = 16;
  DataReader* reader = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
  std::cout << "listening\n" << std::flush;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
  m::TrackingSummary_ s;
  SampleInfo info;
  int seen = 0;
  while (seen < count && std::chrono::steady_clock::now() < deadline) {
    if (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      ++seen;
      std::cout << "tracking_summary: " << (s.fallen() ? "fallen" : "balanced") << (s.preempted() ? " preempted" : "")
                << ", max lean " << s.max_lean() * 180.0 / M_PI << " deg, ball " << s.final_ball_x() << " "
                << s.final_ball_y() << ", final errors";
      for (double e : s.final_errors()) std::cout << " " << e * 100 << " cm";
      std::cout << "\n" << std::flush;
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return seen == count ? 0 : 1;
}

// Made-up daemons: what any participant can publish on the heartbeat topic.
int fakeDaemons(int domain, const std::string& profile, int count, double seconds, const std::string& model_hash,
                const std::string& id, bool reads) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport status_type(new m::PlannerStatus_PubSubType());
  TypeSupport request_type(new m::PlanRequest_PubSubType());
  status_type.register_type(p);
  request_type.register_type(p);
  DataWriterQos qos = reliableWriter();
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = count;
  DataWriter* writer =
      p->create_publisher(PUBLISHER_QOS_DEFAULT)
          ->create_datawriter(
              p->create_topic("rt/momentum/planner_status", status_type.get_type_name(), TOPIC_QOS_DEFAULT), qos);
  DataReader* requests = nullptr;
  if (reads) {
    DataReaderQos reliable = reliableReader();
    requests =
        p->create_subscriber(SUBSCRIBER_QOS_DEFAULT)
            ->create_datareader(
                p->create_topic("rt/momentum/plan_request", request_type.get_type_name(), TOPIC_QOS_DEFAULT), reliable);
  }
  std::cout << "publishing " << count << " fake daemons" << (reads ? " that read requests" : "") << "\n" << std::flush;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  int taken = 0;
  m::PlanRequest_ request;
  SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    for (int i = 0; i < count; ++i) {
      m::PlannerStatus_ s;
      s.daemon_id(count == 1 ? id : id + std::to_string(i));
      s.version("0.1.0");
      s.model_hash(model_hash);
      s.model_name("cmu_ballbot");
      s.workers(4);
      s.queue_limit(16);
      s.accepting(true);
      s.uptime(1000.0 + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      writer->write(&s);
    }
    while (requests && requests->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK)
      taken += info.valid_data;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::cout << "requests read and ignored: " << taken << "\n";
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return 0;
}

// Requests that name no daemon, as a client that has heard no heartbeat sends them: each should be
// planned by one daemon and answered once.
int untargeted(int domain, const std::string& profile, int count, double seconds, const std::string& target) {
  DomainParticipant* p = participant(domain, profile);
  TypeSupport request_type(new m::PlanRequest_PubSubType());
  TypeSupport result_type(new m::PlanResult_PubSubType());
  request_type.register_type(p);
  result_type.register_type(p);
  DataWriter* writer = p->create_publisher(PUBLISHER_QOS_DEFAULT)
                           ->create_datawriter(p->create_topic("rt/momentum/plan_request", request_type.get_type_name(),
                                                               TOPIC_QOS_DEFAULT),
                                               reliableWriter());
  DataReaderQos reliable = reliableReader();
  reliable.history().kind = KEEP_ALL_HISTORY_QOS;
  SubscriberQos in_partition = SUBSCRIBER_QOS_DEFAULT;
  in_partition.partition().push_back(momentum::transport::clientPartition("untargeted").c_str());
  DataReader* results =
      p->create_subscriber(in_partition)
          ->create_datareader(
              p->create_topic("rt/momentum/plan_result", result_type.get_type_name(), TOPIC_QOS_DEFAULT), reliable);
  if (!waitMatched(writer, 30)) {
    std::cout << "no daemon matched\n";
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // every daemon has heard the others' heartbeats
  for (int i = 1; i <= count; ++i) {
    m::PlanRequest_ request;
    request.client_id("untargeted");
    request.target_daemon_id(target);
    request.request_id("u-" + std::to_string(i));
    request.task().name("hold");
    request.task().intervals(10);
    request.task().dt(0.1);
    request.task().actuator_limits(2);  // IGNORE_LIMITS: a cheap solve
    request.task().self_collision(2);   // ALLOW_COLLISION
    writer->write(&request);
  }
  std::map<std::string, int> answers;
  std::set<std::string> daemons;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  m::PlanResult_ result;
  SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    while (results->take_next_sample(&result, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || result.client_id() != "untargeted") continue;
      ++answers[result.request_id()];
      daemons.insert(result.daemon_id());
      std::cout << "answer: " + result.request_id() + " from " + result.daemon_id() + " status " +
                       std::to_string(result.status()) + "\n"
                << std::flush;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int most = 0, total = 0;
  for (const auto& [id, n] : answers) {
    most = std::max(most, n);
    total += n;
  }
  std::cout << "requests: " << count << ", answered: " << answers.size() << ", answers: " << total
            << ", most for one request: " << most << ", daemons that answered: " << daemons.size() << "\n";
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return 0;
}

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() >= 3 && args[0] == "garbage") return garbage(std::stoi(args[1]), args[2]);
  if (args.size() >= 4 && args[0] == "cancel_all") return cancelAll(std::stoi(args[1]), args[2], std::stod(args[3]));
  if (args.size() >= 3 && args[0] == "oversized") return oversized(std::stoi(args[1]), args[2]);
  if (args.size() >= 5 && args[0] == "summaries") {
    return summaries(std::stoi(args[1]), args[2], std::stoi(args[3]), std::stod(args[4]));
  }
  if (args.size() >= 7 && args[0] == "fake_daemons") {
    return fakeDaemons(std::stoi(args[1]), args[2], std::stoi(args[3]), std::stod(args[4]), args[5], args[6],
                       args.size() >= 8 && args[7] == "reads");
  }
  if (args.size() >= 5 && args[0] == "untargeted") {
    return untargeted(std::stoi(args[1]), args[2], std::stoi(args[3]), std::stod(args[4]),
                      args.size() >= 6 ? args[5] : "");
  }
  if (args.size() >= 4 && args[0] == "eavesdrop")
    return eavesdrop(std::stoi(args[1]), args[2], std::stod(args[3]), args.size() >= 5 ? args[4] : "");
  if (args.size() >= 4 && args[0] == "ros_graph") {
    return rosGraph(std::stoi(args[1]), args[2], std::stod(args[3]), args.size() >= 5 && args[4] == "tf");
  }
  if (args.size() >= 5 && args[0] == "ros_nodes") {
    return rosNodes(std::stoi(args[1]), args[2], std::stoi(args[3]), std::stod(args[4]));
  }
  if (args.size() >= 4 && args[0] == "ros_trajectories") {
    return rosTrajectories(std::stoi(args[1]), args[2], std::stod(args[3]));
  }
  if (args.size() >= 4 && args[0] == "trajectory") {
    return trajectory(std::stoi(args[1]), args[2], std::stod(args[3]), args.size() >= 5 && args[4] == "late");
  }
  std::cerr << "usage: dds_probe garbage|oversized DOMAIN PROFILE | "
               "trajectory|ros_trajectories|ros_graph|ros_nodes|eavesdrop DOMAIN "
               "PROFILE SECONDS | cancel_all DOMAIN PROFILE SECONDS\n";
  return 2;
}
