#include "daemon.hpp"

#include <fastdds/rtps/common/WriteParams.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <filesystem>
#include <optional>

#include "momentum/common/text_proto.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/planner/task_validation.hpp"
#include "sensor_msgs.h"

namespace momentum::server {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::rtps::SampleIdentity;
using eprosima::fastrtps::rtps::WriteParams;
namespace wire = transport::wire;

namespace {

std::string jobKey(const wire::PlanRequest_& r) { return r.client_id() + "/" + r.request_id(); }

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
  if (!c.log_level().empty()) {
    const auto level = spdlog::level::from_str(c.log_level());
    if (level == spdlog::level::off && c.log_level() != "off") {
      throw FileFormatError(path + ": log_level '" + c.log_level() + "' is not one of trace, debug, info, warn, error");
    }
    spdlog::set_level(level);
  }
  o.daemon_id = c.daemon_id();
  o.result_cache_size = c.result_cache_size() > 0 ? c.result_cache_size() : 64;
  return o;
}

Daemon::Daemon(const Model& model, DaemonOptions options)
    : model_(model),
      options_(std::move(options)),
      node_(std::make_unique<transport::DdsNode>(options_.domain, options_.fastdds_profile)),
      queue_(static_cast<size_t>(options_.queue_limit)) {
  node_->onRefusedParticipant([](const std::string& guid) {
    spdlog::warn("refused participant {}: DDS-Security authentication or permissions check failed", guid);
  });
  result_writer_ = node_->writer(transport::Channel::kResult);
  status_writer_ = node_->writer(transport::Channel::kStatus);
  progress_writer_ = node_->writer(transport::Channel::kProgress);
  trajectory_writer_ = node_->writer(transport::Channel::kJointTrajectory);
  for (int i = 0; i < options_.workers; ++i) {
    cancel_.push_back(std::make_unique<std::atomic<bool>>(false));
    progress_.push_back(std::make_unique<SolveProgress>());
  }
  for (int i = 0; i < options_.workers; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
  cancel_reader_ = node_->reader(transport::Channel::kCancel, this);
  joint_state_reader_ = node_->reader(transport::Channel::kJointStates, this);
  request_reader_ = node_->reader(transport::Channel::kRequest, this);
  publishStatus(true);
  spdlog::info("momentumd {} ready: domain {}, {} workers, queue limit {}", options_.daemon_id, options_.domain,
               options_.workers, options_.queue_limit);
}

Daemon::~Daemon() {
  request_reader_->set_listener(nullptr);
  cancel_reader_->set_listener(nullptr);
  joint_state_reader_->set_listener(nullptr);
  queue_.close();
  for (auto& c : cancel_) c->store(true);
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  node_.reset();
}

void Daemon::run(const std::atomic<bool>& stop) {
  auto next_heartbeat = std::chrono::steady_clock::now();
  auto next_progress = next_heartbeat;
  while (!stop.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_heartbeat) {
      publishStatus(true);
      logMalformedSamples();
      node_->refuseUnauthenticated(std::chrono::seconds(10));
      next_heartbeat += std::chrono::seconds(1);
    }
    if (now >= next_progress) {
      publishRunningProgress();
      next_progress = now + std::chrono::milliseconds(100);  // ≤ 10 Hz per job
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  spdlog::info("momentumd {} shutting down", options_.daemon_id);
  accepting_ = false;
  for (auto& job : queue_.close()) {
    replyStatus(job.request, job.identity, plan::SHUTTING_DOWN, "the daemon is stopping");
    std::lock_guard<std::mutex> lock(held_mutex_);
    held_.erase(jobKey(job.request));
  }
  for (auto& c : cancel_) c->store(true);
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  publishStatus(false);
  // Let the last replies and the final heartbeat reach their readers before the participant goes.
  result_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  status_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  spdlog::info("momentumd {} stopped: {} jobs done, {} failed", options_.daemon_id, done_.load(), failed_.load());
}

void Daemon::on_data_available(DataReader* reader) {
  if (reader == cancel_reader_) {
    onCancels(reader);
  } else if (reader == joint_state_reader_) {
    onJointStates(reader);
  } else {
    onRequests(reader);
  }
}

void Daemon::onRequests(DataReader* reader) {
  wire::PlanRequest_ request;
  SampleInfo info;
  while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (!request.target_daemon_id().empty() && request.target_daemon_id() != options_.daemon_id) continue;
    if (request.request_id().empty()) {
      spdlog::warn("request without request_id from client '{}' dropped", request.client_id());
      continue;
    }
    const std::string key = jobKey(request);
    if (answerFromCache(key, info.sample_identity)) {
      spdlog::info("job id={} client={} answered from the result cache", request.request_id(), request.client_id());
      continue;
    }
    {
      // A retry of a job this daemon holds: say so, and plan it once.
      std::lock_guard<std::mutex> lock(held_mutex_);
      const auto held = held_.find(key);
      if (held != held_.end()) {
        publishProgress(key, held->second);
        continue;
      }
    }
    if (!accepting_) {
      replyStatus(request, info.sample_identity, plan::SHUTTING_DOWN, "the daemon is stopping");
      continue;
    }
    task::Task task = transport::fromWire(request.task());
    if (task.initial_state().from_robot()) {
      const std::string reason = fillRobotState(task);
      if (!reason.empty()) {
        spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id(),
                     request.client_id(), reason);
        replyStatus(request, info.sample_identity, plan::INVALID_REQUEST, reason);
        continue;
      }
      request.task(transport::toWire(task));  // the worker plans the task as filled in here
    }
    const auto validated = validateTask(model_, task);
    if (const auto* reason = std::get_if<std::string>(&validated)) {
      spdlog::info("job id={} client={} status=INVALID_REQUEST reason=\"{}\"", request.request_id(),
                   request.client_id(), *reason);
      replyStatus(request, info.sample_identity, plan::INVALID_REQUEST, *reason);
      continue;
    }
    const auto received = std::chrono::steady_clock::now();
    bool queued = false;
    {
      std::lock_guard<std::mutex> lock(held_mutex_);
      held_[key] = HeldJob{-1, false, received};
      queued = queue_.push(Job{request, info.sample_identity, received});
      if (queued) {
        publishProgress(key, held_[key]);
      } else {
        held_.erase(key);
      }
    }
    if (queued) publishStatus(true);  // a fresh load figure for the clients choosing a daemon
    if (!queued) {
      spdlog::info("job id={} client={} status=BUSY queue={}", request.request_id(), request.client_id(),
                   queue_.limit());
      replyStatus(request, info.sample_identity, plan::BUSY,
                  "queue full (" + std::to_string(queue_.limit()) + " jobs waiting)");
    }
  }
}

void Daemon::onJointStates(DataReader* reader) {
  sensor_msgs::msg::dds_::JointState_ state;
  SampleInfo info;
  const auto names = model_.jointNames();
  while (reader->take_next_sample(&state, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (state.name() != names || state.position().size() != names.size() || state.velocity().size() != names.size()) {
      continue;  // another robot's, or a partial state: not ours to plan from
    }
    std::lock_guard<std::mutex> lock(robot_mutex_);
    robot_q_ = state.position();
    robot_qd_ = state.velocity();
    robot_seen_ = std::chrono::steady_clock::now();
  }
}

std::string Daemon::fillRobotState(task::Task& task) {
  std::lock_guard<std::mutex> lock(robot_mutex_);
  if (robot_q_.empty() || std::chrono::steady_clock::now() - robot_seen_ > std::chrono::seconds(1)) {
    return "initial_state.from_robot: no robot state on rt/joint_states in the last second";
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
  wire::Cancel_ cancel;
  SampleInfo info;
  while (reader->take_next_sample(&cancel, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const std::string key = cancel.client_id() + "/" + cancel.request_id();
    std::optional<Job> waiting;
    {
      std::lock_guard<std::mutex> lock(held_mutex_);
      const auto held = held_.find(key);
      if (held == held_.end()) continue;  // not ours, or finished (its result is on its way)
      if (held->second.worker >= 0) {
        cancel_[static_cast<size_t>(held->second.worker)]->store(true);
        spdlog::info("job id={} client={} cancel requested while running", cancel.request_id(), cancel.client_id());
        continue;
      }
      waiting = queue_.remove([&](const Job& j) { return jobKey(j.request) == key; });
      if (waiting) {
        held_.erase(key);
      } else {
        held->second.cancelled = true;  // a worker has just taken it: it answers CANCELLED
      }
    }
    if (waiting) {
      spdlog::info("job id={} client={} status=CANCELLED while queued", cancel.request_id(), cancel.client_id());
      replyStatus(waiting->request, waiting->identity, plan::CANCELLED, "cancelled before it started");
    }
  }
}

void Daemon::workerLoop(int index) {
  Planner planner(model_, 1);
  const auto slot = static_cast<size_t>(index);
  std::string family;  // the task name this worker's planner is warm for
  const auto same_family = [&](const Job& j) { return !family.empty() && j.request.task().name() == family; };
  while (auto job = queue_.pop(same_family)) {
    family = job->request.task().name();
    const std::string key = jobKey(job->request);
    bool cancelled = false;
    {
      std::lock_guard<std::mutex> lock(held_mutex_);
      const auto held = held_.find(key);
      cancelled = held == held_.end() || held->second.cancelled;
      if (cancelled) {
        held_.erase(key);
      } else {
        held->second.worker = index;
        progress_[slot]->reset();
        if (accepting_) cancel_[slot]->store(false);  // a cancel of the previous job must not carry over
      }
    }
    if (cancelled) {
      spdlog::info("job id={} client={} status=CANCELLED before it started", job->request.request_id(),
                   job->request.client_id());
      replyStatus(job->request, job->identity, plan::CANCELLED, "cancelled before it started");
      continue;
    }
    ++busy_;
    publishStatus(accepting_);
    const double queue_ms = millisecondsSince(job->received);
    spdlog::info("job id={} client={} started on worker {}", job->request.request_id(), job->request.client_id(),
                 index);
    task::Task task = transport::fromWire(job->request.task());
    if (task.solver().time_budget() == 0.0) task.mutable_solver()->set_time_budget(options_.default_time_budget);
    plan::Plan result = planner.plan(task, cancel_[slot].get(), progress_[slot].get());
    result.mutable_statistics()->set_queue_time(queue_ms / 1e3);
    const auto status = result.statistics().status();
    if (status == plan::OK) {
      ++done_;
    } else {
      ++failed_;
    }
    spdlog::info("job id={} client={} status={} iterations={} solve_ms={:.1f} queue_ms={:.1f}",
                 job->request.request_id(), job->request.client_id(), plan::Status_Name(status),
                 result.statistics().iterations(), result.statistics().wall_time() * 1e3, queue_ms);
    reply(job->request, job->identity, result);
    if (status == plan::OK) {
      auto trajectory = transport::toJointTrajectory(result, model_);
      std::lock_guard<std::mutex> write(write_mutex_);
      trajectory_writer_->write(&trajectory);
    }
    {
      // After reply(): a retry from here on is answered from the cache.
      std::lock_guard<std::mutex> lock(held_mutex_);
      held_.erase(key);
    }
    --busy_;
    publishStatus(accepting_);
  }
}

bool Daemon::answerFromCache(const std::string& key, const SampleIdentity& identity) {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  const auto hit = cache_.find(key);
  if (hit == cache_.end()) return false;
  std::lock_guard<std::mutex> write(write_mutex_);
  WriteParams params;
  params.related_sample_identity(identity);
  wire::PlanResult_ copy = hit->second;
  result_writer_->write(&copy, params);
  return true;
}

void Daemon::reply(const wire::PlanRequest_& request, const SampleIdentity& identity, const plan::Plan& plan) {
  wire::PlanResult_ result = transport::toWire(plan);
  result.request_id(request.request_id());
  result.client_id(request.client_id());
  result.daemon_id(options_.daemon_id);
  const auto status = plan.statistics().status();
  if (status != plan::BUSY && status != plan::SHUTTING_DOWN) {  // those may be retried for a plan
    std::lock_guard<std::mutex> lock(cache_mutex_);
    const std::string key = jobKey(request);
    if (cache_.emplace(key, result).second) cache_order_.push_back(key);
    while (cache_order_.size() > static_cast<size_t>(options_.result_cache_size)) {
      cache_.erase(cache_order_.front());
      cache_order_.pop_front();
    }
  }
  std::lock_guard<std::mutex> write(write_mutex_);
  WriteParams params;
  params.related_sample_identity(identity);
  result_writer_->write(&result, params);
}

void Daemon::replyStatus(const wire::PlanRequest_& request, const SampleIdentity& identity, plan::Status status,
                         const std::string& message) {
  plan::Plan p;
  p.set_task_name(request.task().name());
  p.mutable_statistics()->set_status(status);
  p.mutable_statistics()->set_message(message);
  reply(request, identity, p);
}

void Daemon::publishProgress(const std::string& key, const HeldJob& job) {
  wire::Progress_ p;
  const auto slash = key.find('/');
  p.client_id(key.substr(0, slash));
  p.request_id(key.substr(slash + 1));
  p.daemon_id(options_.daemon_id);
  p.state(job.worker < 0 ? 1 : 2);
  if (job.worker >= 0) {
    const SolveProgress& s = *progress_[static_cast<size_t>(job.worker)];
    p.iteration(s.iteration.load(std::memory_order_acquire));
    p.objective(s.objective.load(std::memory_order_relaxed));
    p.infeasibility(s.infeasibility.load(std::memory_order_relaxed));
  }
  p.elapsed(millisecondsSince(job.received) / 1e3);
  std::lock_guard<std::mutex> write(write_mutex_);
  progress_writer_->write(&p);
}

void Daemon::publishRunningProgress() {
  std::lock_guard<std::mutex> lock(held_mutex_);
  for (const auto& [key, job] : held_) {
    if (job.worker >= 0) publishProgress(key, job);
  }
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
  s.workers(static_cast<uint32_t>(options_.workers));
  s.workers_busy(static_cast<uint32_t>(busy_.load()));
  s.queue_depth(static_cast<uint32_t>(queue_.size()));
  s.queue_limit(static_cast<uint32_t>(queue_.limit()));
  s.jobs_done(done_.load());
  s.jobs_failed(failed_.load());
  s.uptime(millisecondsSince(started_) / 1e3);
  s.accepting(accepting);
  std::lock_guard<std::mutex> write(write_mutex_);
  status_writer_->write(&s);
}

}  // namespace momentum::server
