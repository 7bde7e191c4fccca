#include "daemon.hpp"

#include <fastdds/rtps/common/WriteParams.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <malloc.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include "momentum/common/stable_hash.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/planner/task_validation.hpp"
#include "momentum/transport/request_checks.hpp"
#include "momentum/transport/take_each.hpp"
#include "sensor_msgs.h"
#include "std_msgs.h"

namespace momentum::server {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::rtps::SampleIdentity;
using eprosima::fastrtps::rtps::WriteParams;
namespace wire = transport::wire;
using transport::idProblem;
using transport::kMaxIdLength;
using transport::logSafe;

namespace {

// The task as the client sent it, so that a reused request id can be told from a retry.
size_t fingerprintOf(const task::Task& task) {
  std::string bytes;
  google::protobuf::io::StringOutputStream stream(&bytes);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.SetSerializationDeterministic(true);
  task.SerializeToCodedStream(&coded);
  coded.Trim();
  return std::hash<std::string>{}(bytes);
}

// A job beyond this many intervals (the shipped tasks have 40) leaves its worker's planner empty
// after it: its NLP and Ipopt's factors for 1,000 intervals held 530 MB until the next job.
constexpr int kLargeJobIntervals = 200;

double millisecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

DaemonOptions readDaemonConfig(const std::string& path, std::string* model_config_path) {
  config::DaemonConfig c;
  readMessage(path, &c);  // names the line and field of a parse error
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return p.empty() || std::filesystem::path(p).is_absolute() ? p : (dir / p).string();
  };
  if (c.model().empty()) throw FileFormatError(path + ": model is not set");
  *model_config_path = resolve(c.model());
  DaemonOptions o;
  if (c.domain() < 0 || c.domain() > 232) throw FileFormatError(path + ": domain must be in [0, 232]");
  o.domain = c.domain();
  o.fastdds_profile = resolve(c.fastdds_profile());
  if (c.workers() < 0 || c.workers() > 64) throw FileFormatError(path + ": workers must be in [0, 64]");
  o.workers = c.workers() == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : c.workers();
  if (c.queue_limit() < 1) throw FileFormatError(path + ": queue_limit must be >= 1");
  o.queue_limit = c.queue_limit();
  if (!(c.default_time_budget() > 0.0)) throw FileFormatError(path + ": default_time_budget must be > 0");
  o.default_time_budget = c.default_time_budget();
  if (c.max_time_budget() < 0.0 || !std::isfinite(c.max_time_budget())) {
    throw FileFormatError(path + ": max_time_budget must be >= 0 (0 = " + std::to_string(o.max_time_budget) + " s)");
  }
  if (c.max_time_budget() > 0.0) o.max_time_budget = c.max_time_budget();
  if (o.max_time_budget < o.default_time_budget) {
    throw FileFormatError(path + ": max_time_budget (" + std::to_string(o.max_time_budget) +
                          " s) is below default_time_budget (" + std::to_string(o.default_time_budget) + " s)");
  }
  if (!c.log_level().empty()) {
    const auto level = spdlog::level::from_str(c.log_level());
    if (level == spdlog::level::off && c.log_level() != "off") {
      throw FileFormatError(path + ": log_level '" + c.log_level() + "' is not one of trace, debug, info, warn, error");
    }
    spdlog::set_level(level);
  }
  o.daemon_id = c.daemon_id();
  o.result_cache_size = c.result_cache_size() > 0 ? c.result_cache_size() : 64;
  o.arm_trajectory_effort = c.arm_trajectory_effort();
  return o;
}

Daemon::Daemon(const Model& model, DaemonOptions options)
    : model_(model),
      options_(std::move(options)),
      node_(std::make_unique<transport::DdsNode>(options_.domain, options_.fastdds_profile, options_.daemon_id)),
      board_(options_.workers, static_cast<size_t>(options_.queue_limit),
             static_cast<size_t>(options_.result_cache_size)) {
  node_->onRefusedParticipant([](const std::string& guid) {
    spdlog::warn("refused participant {}: DDS-Security authentication or permissions check failed", guid);
  });
  if (!node_->inRosGraph()) {
    spdlog::warn("not in the ROS 2 graph: cannot write ros_discovery_info (do the DDS-Security permissions grant it?)");
  }
  results_ = std::make_unique<ClientResultWriters>(*node_);
  status_writer_ = node_->writer(transport::Channel::kStatus);
  progress_writer_ = node_->writer(transport::Channel::kProgress);
  trajectory_writer_ = node_->writer(transport::Channel::kJointTrajectory);
  arm_trajectory_writer_ = node_->writer(transport::Channel::kArmTrajectory);
  base_trajectory_writer_ = node_->writer(transport::Channel::kBaseTrajectory);
  plan_markers_writer_ = node_->writer(transport::Channel::kPlanMarkers);
  if (!options_.robot_description.empty()) {
    // The writer keeps it for every reader that joins later (transient-local), as
    // robot_state_publisher does; rewritten for new readers from the heartbeat loop.
    std_msgs::msg::dds_::String_ description;
    description.data(options_.robot_description);
    robot_description_ = std::make_unique<transport::LatchedWriter<std_msgs::msg::dds_::String_>>(
        node_->writer(transport::Channel::kRobotDescription), std::move(description));
  }
  for (int i = 0; i < options_.workers; ++i) progress_.push_back(std::make_unique<SolveProgress>());
  for (int i = 0; i < options_.workers; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
  cancel_reader_ = node_->reader(transport::Channel::kCancel, this);
  joint_state_reader_ = node_->reader(transport::Channel::kRobotState, this);
  try {
    status_reader_ = node_->reader(transport::Channel::kStatus, this);
  } catch (const transport::TransportError& e) {
    // Permissions written before the daemon read heartbeats: it still plans, alone.
    spdlog::warn(
        "{}: other daemons unseen, so a duplicate of this daemon's id goes unnoticed and every daemon plans "
        "a request that names none",
        e.what());
  }
  try {
    client_liveliness_reader_ = node_->reader(transport::Channel::kClientLiveliness, this);
  } catch (const transport::TransportError& e) {
    spdlog::warn("{}: a killed client's jobs run until its DDS lease expires", e.what());
  }
  request_reader_ = node_->reader(transport::Channel::kRequest, this);
  serveRosInterfaces();
  publishStatus(true);
  spdlog::info("momentumd {} ready: domain {}, {} workers, queue limit {}", options_.daemon_id, options_.domain,
               options_.workers, options_.queue_limit);
}

void Daemon::serveRosInterfaces() {
  try {
    PlanActionHandlers handlers;
    handlers.submit = [this](const GoalId& id, const momentum_msgs::action::dds_::Plan_Goal_& goal,
                             const std::string& owner) {
      const std::string request_id = goalHex(id);
      const std::string client_id = kActionClientId, no_model;
      return submit({client_id, request_id, goal.target_daemon_id(), no_model, goal.task(),
                     ReplyTo{SampleIdentity::unknown(), id}, owner});
    };
    handlers.cancel = [this](const GoalId& id, const std::string& owner) {
      cancelJob(jobKey(kActionClientId, goalHex(id)), owner, kActionClientId, goalHex(id));
    };
    handlers.requester_gone = [this](const eprosima::fastrtps::rtps::GUID_t& writer) { requesterGone(writer); };
    handlers.has_peers = [this] {
      const auto now = std::chrono::steady_clock::now();
      std::lock_guard<std::mutex> lock(peers_mutex_);
      return std::any_of(peers_.begin(), peers_.end(),
                         [&](const auto& peer) { return now - peer.second.last_seen <= kPeerAlive; });
    };
    action_ = std::make_unique<PlanActionServer>(*node_, std::move(handlers));
  } catch (const transport::TransportError& e) {
    spdlog::warn("{}: the ROS 2 action /momentum/plan is not served (plan requests on topics still are)", e.what());
  }
  try {
    plan_service_replies_ = std::make_unique<ServiceReplyWriter>(*node_, transport::Channel::kPlanServiceReply);
    plan_service_reader_ = node_->reader(transport::Channel::kPlanService, this);
  } catch (const transport::TransportError& e) {
    plan_service_replies_.reset();
    spdlog::warn("{}: the ROS 2 service /momentum/get_plan is not served (plan requests on topics still are)",
                 e.what());
  }
}

Daemon::~Daemon() {
  request_reader_->set_listener(nullptr);
  if (status_reader_ != nullptr) status_reader_->set_listener(nullptr);
  cancel_reader_->set_listener(nullptr);
  joint_state_reader_->set_listener(nullptr);
  if (client_liveliness_reader_ != nullptr) client_liveliness_reader_->set_listener(nullptr);
  if (plan_service_reader_ != nullptr) plan_service_reader_->set_listener(nullptr);
  if (action_) action_->detach();
  board_.shutdown();
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  action_.reset();
  plan_service_replies_.reset();
  results_.reset();
  node_.reset();
}

void Daemon::run(const std::atomic<bool>& stop) {
  auto next_heartbeat = std::chrono::steady_clock::now();
  auto next_progress = next_heartbeat;
  while (!stop.load() && !duplicate_.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_heartbeat) {
      publishStatus(true);
      logMalformedSamples();
      node_->refuseUnauthenticated(std::chrono::seconds(10));
      if (robot_description_) robot_description_->poll();
      next_heartbeat += std::chrono::seconds(1);
    }
    if (action_) action_->poll();
    if (const size_t dropped = results_->poll(); dropped > 0) {
      spdlog::warn("dropped {} plan result(s) whose client's reader never matched", dropped);
    }
    if (plan_service_replies_) {
      if (const size_t dropped = plan_service_replies_->poll(); dropped > 0) {
        spdlog::warn("GetPlan service: dropped {} repl(ies) whose client reader never matched", dropped);
      }
    }
    if (now >= next_progress) {
      publishRunningProgress();
      next_progress = now + std::chrono::milliseconds(100);  // ≤ 10 Hz per job
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  spdlog::info("momentumd {} shutting down", options_.daemon_id);
  for (auto& job : board_.shutdown()) {
    spdlog::info("job id={} client={} status=SHUTTING_DOWN (queued, handed back)", job.request_id, job.client_id);
    replyStatus(requesterOf(job), plan::SHUTTING_DOWN, "the daemon is stopping");
  }
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  // A duplicate says nothing more under the id it shares: a last "not accepting" heartbeat would
  // tell the clients that the other daemon, the one that keeps the id, stops.
  if (!duplicate_.load()) publishStatus(false);
  // Let the last replies and the final heartbeat reach their readers before the participant goes.
  // The last answers (SHUTTING_DOWN, CANCELLED) of clients whose writer is new or not matched yet
  // wait for that match: one poll left them held, and a job stopped 0.1 s after it started was
  // answered by nobody (dds.daemon_end_to_end under ASan: its client ended TIMEOUT). Up to 2 s.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  results_->poll();
  while (results_->holding() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    results_->poll();
  }
  results_->flush(std::chrono::seconds(2));
  status_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  spdlog::info("momentumd {} stopped: {} jobs done, {} failed", options_.daemon_id, done_.load(), failed_.load());
}

std::string Daemon::duplicateOf() const {
  std::lock_guard<std::mutex> lock(peers_mutex_);
  return duplicate_of_;
}

void Daemon::on_data_available(DataReader* reader) {
  // By topic, not by the reader members: a reader's first samples may come before its member is set.
  using transport::Channel;
  if (transport::readsChannel(reader, Channel::kStatus)) {
    onStatus(reader);
  } else if (transport::readsChannel(reader, Channel::kCancel)) {
    onCancels(reader);
  } else if (transport::readsChannel(reader, Channel::kRobotState)) {
    onJointStates(reader);
  } else if (transport::readsChannel(reader, Channel::kPlanService)) {
    onPlanService(reader);
  } else if (transport::readsChannel(reader, Channel::kClientLiveliness)) {
    // Nothing is written there by a client; what someone else writes is dropped.
    transport::takeEach<std_msgs::msg::dds_::String_>(reader, [](const std_msgs::msg::dds_::String_&) {});
  } else if (transport::readsChannel(reader, Channel::kRequest)) {
    onRequests(reader);
  }
}

void Daemon::on_subscription_matched(DataReader* reader,
                                     const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) {
  using transport::Channel;
  const bool requests =
      transport::readsChannel(reader, Channel::kRequest) || transport::readsChannel(reader, Channel::kPlanService);
  if (!requests || info.current_count_change >= 0) return;
  eprosima::fastrtps::rtps::GUID_t writer;
  eprosima::fastrtps::rtps::iHandle2GUID(writer, info.last_publication_handle);
  requesterGone(writer);
}

void Daemon::on_liveliness_changed(DataReader* reader, const eprosima::fastdds::dds::LivelinessChangedStatus& status) {
  // A client's liveliness writer not asserted within its lease: its process is gone (kill -9, its
  // machine lost), long before its participant's lease expires.
  if (!transport::readsChannel(reader, transport::Channel::kClientLiveliness) || status.not_alive_count_change <= 0) {
    return;
  }
  eprosima::fastrtps::rtps::GUID_t writer;
  eprosima::fastrtps::rtps::iHandle2GUID(writer, status.last_publication_handle);
  std::ostringstream guid;
  guid << writer.guidPrefix;
  spdlog::info("requester {} lost its liveliness: it is gone", guid.str());
  requesterGone(writer);
}

void Daemon::requesterGone(const eprosima::fastrtps::rtps::GUID_t& writer) {
  std::vector<DaemonJob> removed;
  const int running = board_.cancelOwnedBy(participantOf(writer), &removed);
  for (const auto& job : removed) {
    spdlog::info("job id={} client={} status=CANCELLED while queued: its requester is gone", job.request_id,
                 job.client_id);
    answerFinally(job.key, job.fingerprint, requesterOf(job), plan::CANCELLED, "its requester is gone");
  }
  if (running > 0) spdlog::info("requester gone: cancelling its {} running job(s)", running);
}

void Daemon::onRequests(DataReader* reader) {
  transport::takeEach<wire::PlanRequest_>(
      reader, [&](const wire::PlanRequest_& request, const SampleInfo& info) { onRequest(request, info); });
}

void Daemon::onStatus(DataReader* reader) {
  const auto& own = status_writer_->guid();
  transport::takeEach<wire::PlannerStatus_>(reader, [&](const wire::PlannerStatus_& s, const SampleInfo& info) {
    if (info.sample_identity.writer_guid() == own) return;  // this daemon's own heartbeat
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(peers_mutex_);
    if (s.daemon_id() == options_.daemon_id) {
      // Two daemons with one id would both plan the jobs sent to it. The younger one goes, while
      // it is starting: any participant can publish a heartbeat, and one with a running daemon's
      // id must not stop it (it is logged).
      constexpr double kStartingFor = 5.0;  // s
      const double own_uptime = millisecondsSince(started_) / 1e3;
      if (s.uptime() > own_uptime && own_uptime < kStartingFor) {
        duplicate_of_ = "daemon id '" + logSafe(s.daemon_id()) + "' is already used by another momentumd on domain " +
                        std::to_string(options_.domain) + " (up " + std::to_string(s.uptime()) +
                        " s): give each daemon its own --daemon-id";
        duplicate_ = true;
      } else if (now - duplicate_warned_ > std::chrono::seconds(10)) {
        duplicate_warned_ = now;
        spdlog::error(
            "another participant sends heartbeats under this daemon's id '{}' (says up {:.1f} s): jobs sent to the "
            "id may be planned twice",
            logSafe(s.daemon_id()), s.uptime());
      }
      return;
    }
    if (idProblem(s.daemon_id(), "daemon_id").size() > 0) return;
    auto it = peers_.find(s.daemon_id());
    if (it == peers_.end()) {
      for (auto p = peers_.begin(); peers_.size() >= kMaxPeers && p != peers_.end();) {
        p = now - p->second.last_seen > kPeerAlive ? peers_.erase(p) : std::next(p);
      }
      if (peers_.size() >= kMaxPeers) return;
      it = peers_.emplace(s.daemon_id(), Peer{}).first;
    }
    it->second = {s.model_hash(), s.accepting(), now, s.uptime()};
  });
}

bool Daemon::electedFor(const std::string& key, const std::string& model_hash, double min_uptime) {
  if (millisecondsSince(started_) / 1e3 < min_uptime) return false;
  auto score = [&](const std::string& id) { return stableHash(key, stableHash(id + '\n')); };
  const std::uint64_t own = score(options_.daemon_id);
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(peers_mutex_);
  for (const auto& [id, peer] : peers_) {
    if (!peer.accepting || now - peer.last_seen > kPeerAlive) continue;
    const double uptime = peer.uptime + std::chrono::duration<double>(now - peer.last_seen).count();
    if (uptime < min_uptime) continue;
    if (!model_hash.empty() && peer.model_hash != model_hash) continue;
    const std::uint64_t theirs = score(id);
    if (theirs > own || (theirs == own && id < options_.daemon_id)) return false;
  }
  return true;
}

bool Daemon::neverHeard(const std::string& daemon_id) const {
  std::lock_guard<std::mutex> lock(peers_mutex_);
  return peers_.size() < kMaxPeers && peers_.count(daemon_id) == 0;
}

void Daemon::onRequest(const wire::PlanRequest_& request, const SampleInfo& info) {
  const ReplyTo to{info.sample_identity, std::nullopt};
  if (request.client_id() == kActionClientId || request.client_id() == kServiceClientId) {
    const std::string reason =
        "client_id '" + request.client_id() + "' is reserved for the jobs of the ROS 2 action and service";
    replyStatus({request.client_id(), request.request_id(), request.task().name(), to}, plan::INVALID_REQUEST, reason);
    return;
  }
  submit({request.client_id(), request.request_id(), request.target_daemon_id(), request.model_hash(), request.task(),
          to, participantOf(info.sample_identity.writer_guid())});
}

void Daemon::onPlanService(DataReader* reader) {
  transport::takeEach<momentum_msgs::srv::dds_::GetPlan_Request_>(
      reader, [&](const momentum_msgs::srv::dds_::GetPlan_Request_& call, const SampleInfo& info) {
        // Each call a job of its own: its request id is the call's sample identity (writer GUID and
        // sequence number), unique per call.
        const auto& writer = info.sample_identity.writer_guid();
        GoalId guid{};
        std::copy(std::begin(writer.guidPrefix.value), std::end(writer.guidPrefix.value), guid.begin());
        std::copy(std::begin(writer.entityId.value), std::end(writer.entityId.value), guid.begin() + 12);
        const std::string request_id =
            goalHex(guid) + "-" + std::to_string(info.sample_identity.sequence_number().to64long());
        const std::string client_id = kServiceClientId, no_model;
        submit({client_id, request_id, call.target_daemon_id(), no_model, call.task(),
                ReplyTo{server::replyIdentity(info), std::nullopt, true}, participantOf(writer)});
      });
}

GoalOutcome Daemon::submit(const Submission& request) {
  // A daemon knows its peers once it has heard a few heartbeats (one a second): only daemons up
  // this long answer for a target nobody has heard.
  constexpr double kKnowsPeersAfter = 5.0;  // s
  const bool untargeted = request.target_daemon_id.empty();
  const Requester from{request.client_id, request.request_id, request.task.name(), request.to};
  if (!untargeted && request.target_daemon_id != options_.daemon_id) {
    // For another daemon; but if none with that id has been heard, one daemon says so (the request
    // would go unanswered). Not cached: sent to a daemon that exists, the same id is planned. Not a
    // stopping daemon: the clients it hands its jobs back to move them to daemons that may have
    // started a moment ago, before it heard them (dds.daemon_end_to_end's rolling restart under
    // ASan: the stopping daemon refused all four moved jobs as "names no daemon heard").
    const std::string key = jobKey(request.client_id, request.request_id);
    if (!board_.accepting() || !neverHeard(request.target_daemon_id) ||
        !electedFor(key, request.model_hash, kKnowsPeersAfter))
      return GoalOutcome::kIgnored;
    const std::string reason =
        "target_daemon_id '" + logSafe(request.target_daemon_id) + "' names no daemon heard on this domain";
    spdlog::info("request from client '{}' id '{}' status=INVALID_REQUEST reason=\"{}\"", logSafe(request.client_id),
                 logSafe(request.request_id), reason);
    replyStatus(from, plan::INVALID_REQUEST, reason);
    return GoalOutcome::kAccepted;
  }
  if (!request.model_hash.empty() && request.model_hash != options_.model_hash) {
    if (untargeted) return GoalOutcome::kIgnored;  // for a daemon of another model
    const std::string reason = "this daemon serves the model '" + options_.model_name + "' (hash " +
                               options_.model_hash + "), not the requested hash '" + logSafe(request.model_hash) + "'";
    spdlog::info("request from client '{}' id '{}' status=INVALID_REQUEST reason=\"{}\"", logSafe(request.client_id),
                 logSafe(request.request_id), reason);
    replyStatus(from, plan::INVALID_REQUEST, reason);
    return GoalOutcome::kAccepted;
  }
  // One daemon plans a request that names none (each would, and the client get two answers).
  if (untargeted && !electedFor(jobKey(request.client_id, request.request_id), request.model_hash))
    return GoalOutcome::kIgnored;
  std::string bad_id = idProblem(request.client_id, "client_id");
  if (bad_id.empty()) bad_id = idProblem(request.request_id, "request_id");
  if (!bad_id.empty()) {
    // Not planned, not cached (an invalid id identifies nothing): answered, so the client learns why.
    spdlog::info("request from client '{}' id '{}' status=INVALID_REQUEST reason=\"{}\"", logSafe(request.client_id),
                 logSafe(request.request_id), bad_id);
    replyStatus(from, plan::INVALID_REQUEST, bad_id);
    return GoalOutcome::kAccepted;
  }
  // The client's result writer now: its reader matches while the job waits and plans.
  if (!request.to.goal && !request.to.service) results_->prepare(request.client_id);
  const std::string key = jobKey(request.client_id, request.request_id);
  // Converted once: the job plans this task (with the daemon's budget and robot state filled in).
  task::Task task = transport::fromWire(request.task);
  const size_t fingerprint = fingerprintOf(task);
  wire::PlanResult_ cached;
  HeldJob held;
  switch (board_.arrive(key, fingerprint, &cached, &held)) {
    case Arrival::kCached:
      spdlog::info("job id={} client={} answered from the result cache", request.request_id, request.client_id);
      answerFromCache(std::move(cached), request.to);
      return GoalOutcome::kAccepted;
    case Arrival::kHeld:  // a retry of a job this daemon holds: say so, and plan it once
      publishProgress(held);
      return GoalOutcome::kAccepted;
    case Arrival::kConflict: {
      const std::string reason = "request_id '" + request.request_id + "' was used before for a different task";
      spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id, request.client_id,
                   reason);
      replyStatus(from, plan::INVALID_REQUEST, reason);
      return GoalOutcome::kAccepted;
    }
    case Arrival::kShuttingDown:
      replyStatus(from, plan::SHUTTING_DOWN, "the daemon is stopping");
      return GoalOutcome::kRejected;
    case Arrival::kBusyAgain:
      replyStatus(from, plan::BUSY, busyReason());
      return GoalOutcome::kRejected;
    case Arrival::kNew:
      break;
  }
  // Validated once, here; the worker plans the problem as validated.
  if (task.solver().time_budget() == 0.0) task.mutable_solver()->set_time_budget(options_.default_time_budget);
  if (task.solver().time_budget() > options_.max_time_budget) {
    // A worker is a shared resource: a job may not take one for longer than the daemon allows.
    const std::string reason = "solver.time_budget " + std::to_string(task.solver().time_budget()) +
                               " s is above this daemon's max_time_budget of " +
                               std::to_string(options_.max_time_budget) + " s";
    spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id, request.client_id,
                 reason);
    answerFinally(key, fingerprint, from, plan::INVALID_REQUEST, reason);
    return GoalOutcome::kAccepted;
  }
  if (task.initial_state().from_robot()) {
    const std::string reason = fillRobotState(task);
    if (!reason.empty()) {
      spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id, request.client_id,
                   logSafe(reason));
      answerFinally(key, fingerprint, from, plan::INVALID_REQUEST, reason);
      return GoalOutcome::kAccepted;
    }
  }
  auto validated = validateTask(model_, task);
  if (const auto* reason = std::get_if<std::string>(&validated)) {
    spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id, request.client_id,
                 logSafe(*reason));
    answerFinally(key, fingerprint, from, plan::INVALID_REQUEST, *reason);
    return GoalOutcome::kAccepted;
  }
  DaemonJob job{key,
                request.client_id,
                request.request_id,
                fingerprint,
                std::move(std::get<PlanningProblem>(validated)),
                std::move(task),
                request.to,
                request.owner,
                std::chrono::steady_clock::now()};
  switch (board_.admit(std::move(job), &held)) {
    case Admission::kQueued:
      publishProgress(held);
      publishStatus(true);  // a fresh load figure for the clients choosing a daemon
      return GoalOutcome::kAccepted;
    case Admission::kBusy:
      spdlog::info("job id={} client={} status=BUSY queue={}", request.request_id, request.client_id,
                   board_.queueLimit());
      replyStatus(from, plan::BUSY, busyReason());
      return GoalOutcome::kRejected;
    case Admission::kHeld:
      return GoalOutcome::kAccepted;
    case Admission::kShuttingDown:
      replyStatus(from, plan::SHUTTING_DOWN, "the daemon is stopping");
      return GoalOutcome::kRejected;
  }
  return GoalOutcome::kRejected;
}

std::string Daemon::busyReason() const {
  return "queue full (" + std::to_string(board_.queueLimit()) + " jobs waiting)";
}

void Daemon::onJointStates(DataReader* reader) {
  const auto names = model_.jointNames();
  transport::takeEach<sensor_msgs::msg::dds_::JointState_>(
      reader, [&](const sensor_msgs::msg::dds_::JointState_& state) {
        if (state.name() != names || state.position().size() != names.size() ||
            state.velocity().size() != names.size()) {
          return;  // another robot's, or a partial state: not ours to plan from
        }
        std::lock_guard<std::mutex> lock(robot_mutex_);
        robot_q_ = state.position();
        robot_qd_ = state.velocity();
        robot_seen_ = std::chrono::steady_clock::now();
      });
}

std::string Daemon::fillRobotState(task::Task& task) {
  std::lock_guard<std::mutex> lock(robot_mutex_);
  if (robot_q_.empty() || std::chrono::steady_clock::now() - robot_seen_ > std::chrono::seconds(1)) {
    return "initial_state.from_robot: no robot state on rt/momentum/robot_state in the last second";
  }
  auto* init = task.mutable_initial_state();
  init->clear_q();
  init->clear_qd();
  init->clear_qdd();
  for (double v : robot_q_) init->add_q(v);
  for (double v : robot_qd_) init->add_qd(v);
  init->set_from_robot(false);
  return "";
}

void Daemon::onCancels(DataReader* reader) {
  transport::takeEach<wire::Cancel_>(reader, [&](const wire::Cancel_& cancel, const SampleInfo& info) {
    cancelJob(jobKey(cancel.client_id(), cancel.request_id()), participantOf(info.sample_identity.writer_guid()),
              cancel.client_id(), cancel.request_id());
  });
}

void Daemon::cancelJob(const std::string& key, const std::string& owner, const std::string& client_id,
                       const std::string& request_id) {
  std::optional<DaemonJob> waiting;
  switch (board_.cancel(key, owner, &waiting)) {
    case Cancellation::kNotOwner:
      // Job keys can be read on the progress topic: only the participant that sent the request
      // may cancel it.
      spdlog::warn("job id={} client={} cancel refused: sent by another participant than the request",
                   logSafe(request_id), logSafe(client_id));
      break;
    case Cancellation::kRunning:
      spdlog::info("job id={} client={} cancel requested while running", logSafe(request_id), logSafe(client_id));
      break;
    case Cancellation::kRemovedFromQueue:
      spdlog::info("job id={} client={} status=CANCELLED while queued", logSafe(request_id), logSafe(client_id));
      answerFinally(waiting->key, waiting->fingerprint, requesterOf(*waiting), plan::CANCELLED,
                    "cancelled before it started");
      break;
    case Cancellation::kBeforeStart:  // the worker that took it answers CANCELLED
    case Cancellation::kNotHeld:      // not ours, or finished (its result is on its way)
      break;
  }
}

void Daemon::workerLoop(int index) {
  Planner planner(model_, 1);
  const auto slot = static_cast<size_t>(index);
  std::string family;  // the task name this worker's planner is warm for
  bool cancelled = false;
  while (auto job = board_.take(index, family, &cancelled)) {
    const Requester to = requesterOf(*job);
    if (cancelled) {
      spdlog::info("job id={} client={} status=CANCELLED before it started", job->request_id, job->client_id);
      answerFinally(job->key, job->fingerprint, to, plan::CANCELLED, "cancelled before it started");
      continue;
    }
    family = job->task.name();
    if (action_ && job->reply.goal) action_->executing(*job->reply.goal);
    progress_[slot]->reset();
    publishStatus(board_.accepting());
    const double queue_ms = millisecondsSince(job->received);
    spdlog::info("job id={} client={} started on worker {}", job->request_id, job->client_id, index);
    plan::Plan result = planner.plan(job->problem, board_.cancelFlag(index), progress_[slot].get());
    if (result.statistics().status() == plan::CANCELLED && !board_.accepting()) {
      // Stopped by the shutdown, not by its client: handed back like the queued jobs, so that the
      // client moves it to another daemon.
      spdlog::info("job id={} client={} status=SHUTTING_DOWN (stopped while planning)", job->request_id,
                   job->client_id);
      replyStatus(to, plan::SHUTTING_DOWN, "the daemon stopped while planning it");
      board_.finish(job->key, job->fingerprint, nullptr);
      continue;
    }
    *result.mutable_task() = job->task;
    result.mutable_statistics()->set_queue_time(queue_ms / 1e3);
    const auto status = result.statistics().status();
    if (status == plan::OK) {
      ++done_;
    } else {
      ++failed_;
    }
    spdlog::info("job id={} client={} status={} iterations={} solve_ms={:.1f} queue_ms={:.1f}", job->request_id,
                 job->client_id, plan::Status_Name(status), result.statistics().iterations(),
                 result.statistics().wall_time() * 1e3, queue_ms);
    const wire::PlanResult_ sent = reply(to, result);
    if (status == plan::OK) {
      auto trajectory = transport::toJointTrajectory(result, model_);
      auto arms = transport::toArmTrajectory(result, model_, options_.arm_trajectory_effort);
      auto base = transport::toBaseTrajectory(result, model_);
      auto markers = transport::toPlanMarkers(result, model_);
      std::lock_guard<std::mutex> write(write_mutex_);
      trajectory_writer_->write(&trajectory);
      arm_trajectory_writer_->write(&arms);
      base_trajectory_writer_->write(&base);
      plan_markers_writer_->write(&markers);
    }
    // After reply(): a retry from here on is answered from the cache.
    board_.finish(job->key, job->fingerprint, &sent);
    publishStatus(board_.accepting());
    if (job->problem.intervals > kLargeJobIntervals) {
      planner.releaseSolverMemory();
      releaseFreedMemory();
      // What the big job's pattern left in the KKT solver's analysis cache goes when the next
      // jobs' patterns replace it: their ends trim too.
      trims_after_big_job_.store(options_.workers);
    } else if (trims_after_big_job_.load() > 0 && trims_after_big_job_.fetch_sub(1) > 0) {
      releaseFreedMemory();
    }
  }
}

void Daemon::releaseFreedMemory() {
  // glibc keeps what a big job freed (its NLP, KKT factors: 600 MB for 1,000 intervals) in its
  // arenas, and a long-lived daemon would hold its largest job's memory forever; malloc_trim hands
  // free pages back to the system (a few ms, after the reply). After big jobs only: after every
  // job, each worker's next job faulted its memory in again, and with two workers every trim's
  // TLB shootdowns interrupted the other (a warm re-plan's CPU 57 -> 85 ms; bench-daemon's
  // throughput 1.23x one worker's with two). Smaller jobs' free lists are reused by the next.
  malloc_trim(0);
}

void Daemon::answerFromCache(wire::PlanResult_ cached, const ReplyTo& to) {
  if (to.goal) {
    if (action_) action_->finished(*to.goal, cached);
    return;
  }
  if (to.service) {
    momentum_msgs::srv::dds_::GetPlan_Response_ response;
    response.result(std::move(cached));
    if (plan_service_replies_) plan_service_replies_->send(response, to.identity);
    return;
  }
  results_->send(cached.client_id(), cached, to.identity);
}

wire::PlanResult_ Daemon::reply(const Requester& to, const plan::Plan& plan) {
  wire::PlanResult_ result = transport::toWire(plan);
  result.request_id(to.request_id);
  result.client_id(to.client_id);
  result.daemon_id(options_.daemon_id);
  if (to.to.goal) {
    if (action_) action_->finished(*to.to.goal, result);
    return result;
  }
  if (to.to.service) {
    momentum_msgs::srv::dds_::GetPlan_Response_ response;
    response.result(result);
    if (plan_service_replies_) plan_service_replies_->send(response, to.to.identity);
    return result;
  }
  results_->send(to.client_id, result, to.to.identity);
  return result;
}

wire::PlanResult_ Daemon::replyStatus(const Requester& to, plan::Status status, const std::string& message) {
  plan::Plan p;
  p.set_task_name(to.task_name);
  p.mutable_statistics()->set_status(status);
  p.mutable_statistics()->set_message(message);
  return reply(to, p);
}

void Daemon::answerFinally(const std::string& key, size_t fingerprint, const Requester& to, plan::Status status,
                           const std::string& message) {
  const wire::PlanResult_ sent = replyStatus(to, status, message);
  board_.finish(key, fingerprint, &sent);
}

void Daemon::publishProgress(const HeldJob& job) {
  wire::Progress_ p;
  p.client_id(job.client_id);
  p.request_id(job.request_id);
  p.daemon_id(options_.daemon_id);
  p.state(job.worker < 0 ? 1 : 2);
  if (job.worker >= 0) {
    const SolveProgress& s = *progress_[static_cast<size_t>(job.worker)];
    p.iteration(s.iteration.load(std::memory_order_acquire));
    p.objective(s.objective.load(std::memory_order_relaxed));
    p.infeasibility(s.infeasibility.load(std::memory_order_relaxed));
  }
  p.elapsed(millisecondsSince(job.received) / 1e3);
  if (job.client_id == kActionClientId) {
    if (const auto goal = goalFromHex(job.request_id); goal && action_) action_->feedback(*goal, p);
    return;
  }
  std::lock_guard<std::mutex> write(write_mutex_);
  progress_writer_->write(&p);
}

void Daemon::publishRunningProgress() {
  for (const auto& job : board_.running()) publishProgress(job);
}

void Daemon::logMalformedSamples() {
  for (const auto channel : {transport::Channel::kRequest, transport::Channel::kCancel}) {
    const uint64_t count = node_->malformedSamples(channel);
    uint64_t& logged = malformed_logged_[channel == transport::Channel::kRequest ? 0 : 1];
    if (count > logged) {
      spdlog::warn("dropped {} malformed sample(s) on {} (could not be deserialized)", count - logged,
                   transport::topicName(channel));
      logged = count;
    }
  }
}

void Daemon::publishStatus(bool accepting) {
  wire::PlannerStatus_ s;
  s.daemon_id(options_.daemon_id);
  s.version(MOMENTUM_VERSION);
  s.model_hash(options_.model_hash);
  s.model_name(options_.model_name);
  s.workers(static_cast<uint32_t>(options_.workers));
  s.workers_busy(static_cast<uint32_t>(board_.busy()));
  s.queue_depth(static_cast<uint32_t>(board_.queued()));
  s.queue_limit(static_cast<uint32_t>(board_.queueLimit()));
  s.jobs_done(done_.load());
  s.jobs_failed(failed_.load());
  s.uptime(millisecondsSince(started_) / 1e3);
  s.accepting(accepting);
  std::lock_guard<std::mutex> write(write_mutex_);
  status_writer_->write(&s);
}

}  // namespace momentum::server
