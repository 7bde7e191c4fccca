#pragma once
// momentumd's ROS 2 action server: momentum_msgs/action/Plan on /momentum/plan, on the wire as
// rmw_fastrtps lays out an action (its three services as request and reply topics, each reply
// written with the request's sample identity; feedback and status topics), so that
// `ros2 action send_goal /momentum/plan momentum_msgs/action/Plan ...`, rclcpp/rclpy action clients
// and MoveIt-style callers drive the daemon. Each goal is a job on the daemon's queue: the daemon
// plans it as a PlanRequest (PlanActionHandlers::submit) and gives its last word back (finished());
// this class keeps the goals' states, answers get_result and cancel_goal, and publishes the status
// array and the feedback.
//
// Several daemons on one domain serve the same action name: a goal is answered by the daemon the
// daemons elect for it (as an untargeted PlanRequest); a get_result or cancel for a goal a daemon
// does not hold is left to the one that does, and answered "unknown" only by a daemon that hears no
// other.
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "action_msgs.h"
#include "momentum/transport/dds_node.hpp"
#include "momentum_msgs.h"
#include "service_reply_writer.hpp"

namespace momentum::server {

using GoalId = std::array<uint8_t, 16>;

// The client id under which an action goal is a job (its request id is the goal id in hex).
// Reserved: a PlanRequest may not use it.
inline constexpr const char* kActionClientId = "ros2_action";
// The same for a call of the GetPlan service (its request id: the call's writer GUID and sequence number).
inline constexpr const char* kServiceClientId = "ros2_service";

// The goal id as 32 lowercase hex digits, and back (nullopt if `hex` is not one).
std::string goalHex(const GoalId& id);
std::optional<GoalId> goalFromHex(const std::string& hex);

// What the daemon did with a goal: another daemon's to plan (no answer), accepted (planned, or
// answered at once, e.g. INVALID_REQUEST, which ends it ABORTED with the reason in its result), or
// rejected (BUSY, SHUTTING_DOWN: nothing was done, try again).
enum class GoalOutcome { kIgnored, kAccepted, kRejected };

struct PlanActionHandlers {
  // Plans the goal as a job of `owner` (the requester's participant).
  std::function<GoalOutcome(const GoalId&, const momentum_msgs::action::dds_::Plan_Goal_&, const std::string& owner)>
      submit;
  // Asks the goal's job to stop; its answer comes through finished().
  std::function<void(const GoalId&, const std::string& owner)> cancel;
  // A send_goal writer is gone (its participant left): its jobs are cancelled.
  std::function<void(const eprosima::fastrtps::rtps::GUID_t& writer)> requester_gone;
  // Whether this daemon hears other daemons (a goal it does not know may be theirs).
  std::function<bool()> has_peers;
};

class PlanActionServer : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // Creates the action's readers and writers on `node`; throws transport::TransportError when it
  // cannot (DDS-Security permissions that do not grant them).
  PlanActionServer(transport::DdsNode& node, PlanActionHandlers handlers);
  ~PlanActionServer() override = default;
  // Stops taking requests (before the daemon's workers stop and its participant goes).
  void detach();
  PlanActionServer(const PlanActionServer&) = delete;
  PlanActionServer& operator=(const PlanActionServer&) = delete;

  // From the daemon: a worker started the goal's job; the job's last word (OK → SUCCEEDED,
  // CANCELLED → CANCELED, anything else ABORTED); its progress (as feedback).
  void executing(const GoalId& id);
  void finished(const GoalId& id, const momentum_msgs::msg::dds_::PlanResult_& result);
  void feedback(const GoalId& id, const momentum_msgs::msg::dds_::Progress_& progress);
  // From the daemon's loop: sends the replies whose client reader has matched since, drops those
  // that waited too long, forgets finished goals past their retention.
  void poll();

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;

  // How long a finished goal's result is kept for get_result (rcl_action's default result_timeout),
  // and how many at most (the oldest go first).
  static constexpr auto kResultRetention = std::chrono::minutes(15);
  static constexpr size_t kMaxFinishedGoals = 256;

 private:
  struct Goal {
    int8_t status = 0;  // action_msgs/GoalStatus
    bool accepted = false;
    std::string owner;
    builtin_interfaces::msg::dds_::Time_ stamp;  // when accepted (the cancel service's "before")
    std::optional<momentum_msgs::msg::dds_::PlanResult_> result;
    std::vector<eprosima::fastrtps::rtps::SampleIdentity> waiting;  // get_result requests
    std::chrono::steady_clock::time_point finished_at;
  };
  void onSendGoal(eprosima::fastdds::dds::DataReader* reader);
  void onGetResult(eprosima::fastdds::dds::DataReader* reader);
  void onCancelGoal(eprosima::fastdds::dds::DataReader* reader);
  void answerResult(const Goal& goal, const eprosima::fastrtps::rtps::SampleIdentity& to);  // under mutex_
  void publishStatus();                                                                     // under mutex_
  void forgetOldest();                                                                      // under mutex_

  PlanActionHandlers handlers_;
  ServiceReplyWriter send_goal_replies_, get_result_replies_, cancel_replies_;
  eprosima::fastdds::dds::DataReader* send_goal_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* get_result_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* cancel_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* feedback_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;

  std::mutex mutex_;  // goals_ and the feedback and status writes
  std::map<GoalId, Goal> goals_;
};

}  // namespace momentum::server
