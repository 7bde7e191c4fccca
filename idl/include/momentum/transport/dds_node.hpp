#pragma once
// One DDS participant with Momentum's topics registered, and readers and writers with the QoS
// each topic needs. Requests, results, cancels, progress and joint trajectories: reliable, volatile
// (replies are correlated with related_sample_identity and the request id). Planner status:
// reliable, transient-local, last sample only, so that a new client learns the daemons at once.
// Joint states: reliable, last sample only (a reader wants the newest state, not a backlog).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace momentum::transport {

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Channel {
  kRequest,
  kResult,
  kStatus,
  kCancel,
  kProgress,
  kJointTrajectory,  // the whole-body reference momentum-controller tracks (19 coordinates)
  kArmTrajectory,    // the arms, for a ros2_control joint_trajectory_controller named arm_controller
  kBaseTrajectory,   // the body's pose, twist and acceleration (MultiDOFJointTrajectory)
  kJointStates,      // the arms' URDF joints from the controller (sensor_msgs/JointState on rt/joint_states)
  kTrackingReport,
  kTrackingSummary,
  kTf,                // tf2_msgs/TFMessage: the robot's moving transforms (ros_tf.hpp)
  kTfStatic,          // tf2_msgs/TFMessage: the transforms across fixed joints, once
  kRobotDescription,  // std_msgs/String: the URDF the planner's model was built from
  kLoopGoal,          // new goals or a cancel for a running re-planning loop (LoopGoal.msg)
  kRobotState,        // all 19 planner coordinates from the controller (sensor_msgs/JointState), for momentumd
  kPlanMarkers,       // visualization_msgs/MarkerArray: each plan's paths and goals (ros_markers.hpp)
  // The ROS 2 action momentum_msgs/action/Plan on /momentum/plan, as rmw_fastrtps lays an action
  // out: three services (a request and a reply topic each) and two topics.
  kActionSendGoal,         // rq/momentum/plan/_action/send_goalRequest
  kActionSendGoalReply,    // rr/momentum/plan/_action/send_goalReply
  kActionGetResult,        // rq/momentum/plan/_action/get_resultRequest
  kActionGetResultReply,   // rr/momentum/plan/_action/get_resultReply
  kActionCancelGoal,       // rq/momentum/plan/_action/cancel_goalRequest (action_msgs/srv/CancelGoal)
  kActionCancelGoalReply,  // rr/momentum/plan/_action/cancel_goalReply
  kActionFeedback,         // rt/momentum/plan/_action/feedback
  kActionStatus,           // rt/momentum/plan/_action/status (action_msgs/msg/GoalStatusArray)
  // The ROS 2 service momentum_msgs/srv/GetPlan on /momentum/get_plan.
  kPlanService,       // rq/momentum/get_planRequest
  kPlanServiceReply,  // rr/momentum/get_planReply
  // A client's presence, for the daemons: a writer that never writes and that its process asserts
  // ten times a second, with a 1 s liveliness lease (std_msgs/String). A client killed with -9 is
  // known gone within the lease, where its participant's lease (Fast DDS's default 20 s) is long.
  kClientLiveliness,  // rt/momentum/client_liveliness
};
inline constexpr size_t kChannelCount = 28;

// The DDS topic name of a channel ("rt/momentum/plan_request", ...).
const char* topicName(Channel channel);

// Whether `reader` reads `channel`'s topic. A listener shared by several readers dispatches on this,
// not on the reader pointers it keeps: Fast DDS calls a reader's listener as soon as it matches,
// before create_datareader has returned the pointer (a transient-local heartbeat was taken as a
// plan result by the one reader not yet assigned: an ASan SEGV in dds.daemon_end_to_end).
bool readsChannel(const eprosima::fastdds::dds::DataReader* reader, Channel channel);

// A duration as DDS takes it (seconds and nanoseconds).
eprosima::fastrtps::Duration_t ddsDuration(std::chrono::milliseconds ms);

// The DDS partition of one client's plan results: the daemon writes each client's results in its
// own partition and the client reads only that one, so no other participant receives them unless
// it joins that partition (which DDS-Security permissions can forbid: deploy/security). The client
// id with DDS's partition wildcards (* ? [ ]) and % percent-encoded: an id cannot match another's.
// A client id that is not a valid id (idProblem: empty, too long, not printable) has the one
// partition "momentum_client_invalid_id", where the daemon tells it why it was refused.
std::string clientPartition(const std::string& client_id);

// The participant QoS of a Fast DDS XML profile file: its participant profile marked
// is_default_profile, or its only one ("" → Fast DDS's defaults). Throws TransportError naming the
// file when it is missing, malformed or ambiguous.
eprosima::fastdds::dds::DomainParticipantQos participantQos(const std::string& profile_file);

class RosGraph;

class DdsNode {
 public:
  // profile_file: a Fast DDS XML profile whose default participant profile is used ("" = Fast DDS
  // defaults). ros_node_name: the ROS 2 node the participant appears as (ros2 node list), made a
  // valid node name. lease: how long the others wait for this participant's announcements before
  // they take it as gone (Fast DDS's default is 20 s; zero keeps the profile's), announced four
  // times a lease. Throws TransportError when the participant cannot be created.
  DdsNode(int domain, const std::string& profile_file, const std::string& ros_node_name = "momentum",
          std::chrono::milliseconds lease = std::chrono::milliseconds::zero());
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  // listener (optional): told of the readers that match and unmatch the writer.
  eprosima::fastdds::dds::DataWriter* writer(Channel channel,
                                             eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* reader(Channel channel, eprosima::fastdds::dds::DataReaderListener* listener);
  // A writer or reader in a DDS partition of its own (a publisher or subscriber made for it); it
  // matches only endpoints in that partition. deleteWriter removes such a writer and its publisher.
  eprosima::fastdds::dds::DataWriter* writer(Channel channel, eprosima::fastdds::dds::DataWriterListener* listener,
                                             const std::string& partition);
  eprosima::fastdds::dds::DataReader* reader(Channel channel, eprosima::fastdds::dds::DataReaderListener* listener,
                                             const std::string& partition);
  void deleteWriter(eprosima::fastdds::dds::DataWriter* writer);
  std::string guid() const;
  // The value of a property of the participant's profile ("" if it has none).
  std::string property(const std::string& name) const;
  // Samples on this channel that could not be deserialized (garbage, truncated) and were dropped.
  uint64_t malformedSamples(Channel channel) const;
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  // Whether ros_discovery_info is published (false when DDS-Security permissions do not grant it).
  bool inRosGraph() const;

  // Under DDS-Security: remote participants that failed authentication or access control (no or a
  // bad or revoked certificate, permissions not signed by our CA) are passed to the
  // handler, once each, from a DDS thread or the caller of refuseUnauthenticated, with their GUID.
  // Those refused before a handler was set (discovery starts with the participant) are passed to it
  // when it is set.
  void onRefusedParticipant(std::function<void(const std::string& guid)> handler);
  // Refuses (as above) the participants discovered longer ago than this and still not authorized.
  void refuseUnauthenticated(std::chrono::steady_clock::duration older_than);

 private:
  class ParticipantWatch;
  std::unique_ptr<RosGraph> ros_graph_;
  eprosima::fastdds::dds::Topic* topic(Channel channel);
  eprosima::fastdds::dds::DataWriter* createWriter(eprosima::fastdds::dds::Publisher* publisher, Channel channel,
                                                   eprosima::fastdds::dds::DataWriterListener* listener);
  eprosima::fastdds::dds::DataReader* createReader(eprosima::fastdds::dds::Subscriber* subscriber, Channel channel,
                                                   eprosima::fastdds::dds::DataReaderListener* listener);
  void refused(const std::string& guid);

  std::unique_ptr<ParticipantWatch> watch_;
  std::mutex refused_mutex_;
  std::function<void(const std::string&)> refused_handler_;
  std::set<std::string> refused_guids_;
  std::vector<std::string> unreported_;  // refused while no handler was set; bounded
  bool secure_ = false;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::array<eprosima::fastdds::dds::Topic*, kChannelCount> topics_{};  // created on first use
  std::array<std::atomic<uint64_t>, kChannelCount> dropped_{};
};

}  // namespace momentum::transport
