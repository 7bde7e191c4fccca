#pragma once
// momentumd's core: takes PlanRequests from DDS, plans them on a pool of warm-started workers,
// and replies to the requesting client only (related_sample_identity), with a heartbeat, progress
// of the running jobs, cancellation, and each plan also as a ROS 2 JointTrajectory.
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "client_result_writers.hpp"
#include "job_board.hpp"
#include "momentum/daemon_config.pb.h"
#include "momentum/model/model.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/nlp/solve_progress.hpp"
#include "momentum/transport/convert.hpp"
#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/latched_writer.hpp"
#include "momentum/transport/ros_markers.hpp"
#include "momentum/transport/ros_trajectories.hpp"
#include "plan_action.hpp"
#include "std_msgs.h"

namespace momentum::server {

struct DaemonOptions {
  std::string daemon_id;
  int domain = 0;
  std::string fastdds_profile;
  int workers = 2;
  int queue_limit = 16;
  double default_time_budget = TaskDefaults::time_budget;  // for tasks that give none
  double max_time_budget = 60.0;                           // a task may ask for no more
  int result_cache_size = 64;
  bool arm_trajectory_effort = false;
  std::string model_hash, model_name;  // momentum::modelIdentity of the model served
  std::string robot_description;       // the model's URDF, published on rt/robot_description ("" = not)
};

// Reads config/momentumd.pbtxt-style files; throws with a message naming the bad field.
DaemonOptions readDaemonConfig(const std::string& path, std::string* model_config_path);

class Daemon : public eprosima::fastdds::dds::DataReaderListener {
 public:
  Daemon(const Model& model, DaemonOptions options);
  ~Daemon() override;

  // Publishes heartbeats until stop is set, then shuts down in order: stop accepting, cancel the
  // running jobs, answer the queued ones SHUTTING_DOWN, publish a last heartbeat. Also returns,
  // with duplicateOf() set, when an older daemon on the domain has this daemon's id.
  void run(const std::atomic<bool>& stop);
  // Why this daemon stopped as a duplicate ("" if it did not).
  std::string duplicateOf() const;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  // A requester that is gone (its request writer unmatched: it closed, or its participant's lease
  // expired; or its client-liveliness writer not alive: its process died): its jobs are cancelled.
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;

 private:
  // Where a job's answer goes: a PlanResult to the request's sample identity (on the result topic,
  // or as the GetPlan service's reply), or, for a goal of the Plan action, to the action server.
  struct ReplyTo {
    eprosima::fastrtps::rtps::SampleIdentity identity;
    std::optional<GoalId> goal;
    bool service = false;  // a GetPlan call: the reply goes to its client (identity) on the service
  };
  // Who asked, and where the answer goes.
  struct Requester {
    std::string client_id, request_id, task_name;
    ReplyTo to;
  };
  // A request to plan, from rt/momentum/plan_request or the Plan action.
  struct Submission {
    const std::string& client_id;
    const std::string& request_id;
    const std::string& target_daemon_id;
    const std::string& model_hash;
    const transport::wire::TaskSpec_& task;
    ReplyTo to;
    std::string owner;  // the requester's participant (participantOf)
  };
  using Board = JobBoard<ReplyTo, transport::wire::PlanResult_>;
  using DaemonJob = Board::JobT;
  // The identity that owns a job (JobBoard's Job::owner): the DDS participant of the writer of
  // `sample` (the GUID prefix its request writer and cancel writer share).
  static std::string participantOf(const eprosima::fastrtps::rtps::GUID_t& writer) {
    const auto& prefix = writer.guidPrefix.value;
    return {reinterpret_cast<const char*>(prefix), sizeof(prefix)};
  }
  static Requester requesterOf(const DaemonJob& job) {
    return {job.client_id, job.request_id, job.task.name(), job.reply};
  }

  void onRequests(eprosima::fastdds::dds::DataReader* reader);
  // One request, on loan from the reader (transport::takeEach).
  void onRequest(const transport::wire::PlanRequest_& request, const eprosima::fastdds::dds::SampleInfo& info);
  // Plans it, or answers why not, or leaves it to another daemon.
  GoalOutcome submit(const Submission& s);
  // Cancels a job for its owner (a cancel message, or the Plan action's cancel service).
  void cancelJob(const std::string& key, const std::string& owner, const std::string& client_id,
                 const std::string& request_id);
  // The requester that wrote with `writer` is gone: its jobs are cancelled.
  void requesterGone(const eprosima::fastrtps::rtps::GUID_t& writer);
  void onJointStates(eprosima::fastdds::dds::DataReader* reader);
  // Calls of the GetPlan service: each a job, answered on the service.
  void onPlanService(eprosima::fastdds::dds::DataReader* reader);
  // The ROS 2 action and service, when DDS-Security permissions grant them.
  void serveRosInterfaces();
  std::string busyReason() const;  // what a BUSY answer says
  // For a request that starts from the robot: its initial state from the newest joint state.
  // Returns the reason when there is none to use.
  std::string fillRobotState(task::Task& task);
  void onCancels(eprosima::fastdds::dds::DataReader* reader);
  // Heartbeats of the other daemons (and of one that claims this daemon's id).
  void onStatus(eprosima::fastdds::dds::DataReader* reader);
  // Whether this daemon plans a request that names no daemon: each daemon computes the same
  // winner among the live, accepting daemons (those serving model_hash, when given) from their
  // heartbeats, by rendezvous hashing of the job key, so that one of them plans it.
  // min_uptime: only daemons up that long take part (this one included).
  bool electedFor(const std::string& key, const std::string& model_hash, double min_uptime = 0.0);
  // Whether no daemon with this id has been heard since this daemon started, with its table of
  // peers not full: a request for it would go unanswered.
  bool neverHeard(const std::string& daemon_id) const;
  void workerLoop(int index);
  void releaseFreedMemory();  // after a big job and the next ones (trims_after_big_job_)
  // Publishes a cached result again, to a new requester.
  void answerFromCache(transport::wire::PlanResult_ cached, const ReplyTo& to);
  // Sends `plan` to the requester; returns what was sent (the result a retry is answered with).
  transport::wire::PlanResult_ reply(const Requester& to, const plan::Plan& plan);
  transport::wire::PlanResult_ replyStatus(const Requester& to, plan::Status status, const std::string& message);
  // A status reply that is the job's last word (INVALID_REQUEST, CANCELLED): cached, so that a
  // retry of the request gets it again. BUSY and SHUTTING_DOWN are not: they may be retried.
  void answerFinally(const std::string& key, size_t fingerprint, const Requester& to, plan::Status status,
                     const std::string& message);
  void publishProgress(const HeldJob& job);
  void publishRunningProgress();
  void publishStatus(bool accepting);
  void logMalformedSamples();  // once a second at most, from the main loop

  const Model& model_;
  DaemonOptions options_;
  std::unique_ptr<transport::DdsNode> node_;      // torn down first in the destructor
  std::unique_ptr<ClientResultWriters> results_;  // plan results, each client's in its partition
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* progress_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* trajectory_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* arm_trajectory_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* base_trajectory_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* plan_markers_writer_ = nullptr;
  std::unique_ptr<transport::LatchedWriter<std_msgs::msg::dds_::String_>> robot_description_;
  eprosima::fastdds::dds::DataReader* request_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* cancel_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* joint_state_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* client_liveliness_reader_ = nullptr;  // nullptr: not granted
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  std::unique_ptr<PlanActionServer> action_;                  // null when DDS-Security permissions do not grant it
  std::unique_ptr<ServiceReplyWriter> plan_service_replies_;  // the same
  eprosima::fastdds::dds::DataReader* plan_service_reader_ = nullptr;

  // The other daemons on the domain, by id, from their heartbeats. Bounded: made-up heartbeats
  // cannot grow it (the stale are dropped first, then new ids are not taken).
  struct Peer {
    std::string model_hash;
    bool accepting = false;
    std::chrono::steady_clock::time_point last_seen;
    double uptime = 0.0;  // s, as its last heartbeat said
  };
  static constexpr size_t kMaxPeers = 256;
  // A daemon not heard from for this long is gone (ClientOptions::daemon_timeout, the clients').
  static constexpr auto kPeerAlive = std::chrono::seconds(3);
  mutable std::mutex peers_mutex_;
  std::unordered_map<std::string, Peer> peers_;
  std::string duplicate_of_;  // under peers_mutex_
  std::atomic<bool> duplicate_{false};
  std::chrono::steady_clock::time_point duplicate_warned_;

  // The robot's newest state from the controller, in the model's coordinate order.
  std::mutex robot_mutex_;
  std::vector<double> robot_q_, robot_qd_;
  std::chrono::steady_clock::time_point robot_seen_;
  std::mutex write_mutex_;

  Board board_;
  std::vector<std::thread> workers_;
  std::vector<std::unique_ptr<SolveProgress>> progress_;
  std::atomic<uint64_t> done_{0}, failed_{0};
  std::atomic<int> trims_after_big_job_{0};  // jobs still to end with releaseFreedMemory
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  uint64_t malformed_logged_[2] = {0, 0};  // requests, cancels
};

}  // namespace momentum::server
