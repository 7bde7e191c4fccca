#include "momentum/client/client.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "momentum/transport/take_each.hpp"

namespace momentum::client {

namespace wire = transport::wire;
namespace {
// Heartbeats of this many daemons at most are kept (made-up ones cannot grow the table).
constexpr size_t kMaxDaemons = 256;
// How long a daemon that left a request unacknowledged is avoided.
constexpr auto kAvoidFor = std::chrono::seconds(30);
}  // namespace
using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;
using Clock = std::chrono::steady_clock;

Client::Client(int domain, const std::string& fastdds_profile, std::string client_id, ClientOptions options)
    : node_(std::make_unique<transport::DdsNode>(domain, fastdds_profile, "momentum_client", options.lease)),
      client_id_(std::move(client_id)),
      options_(options) {
  if (client_id_.empty()) {
    // Under a DDS-Security identity (deploy/security), the identity's name first: its permissions
    // let it read plan results only in the partitions of ids that begin so.
    const std::string identity = node_->property("momentum.identity");
    client_id_ = (identity.empty() ? "client" : identity) + "-" + node_->guid();
  }
  rng_.seed(static_cast<unsigned>(std::hash<std::string>{}(client_id_)) ^ std::random_device{}());
  request_writer_ = node_->writer(transport::Channel::kRequest, &request_readers_);
  cancel_writer_ = node_->writer(transport::Channel::kCancel);
  try {
    liveliness_writer_ = node_->writer(transport::Channel::kClientLiveliness);  // asserted by resendLoop
  } catch (const transport::TransportError&) {
    // Permissions from before this topic: a killed client's jobs then stop when its lease expires.
  }
  result_reader_ = node_->reader(transport::Channel::kResult, this, transport::clientPartition(client_id_));
  progress_reader_ = node_->reader(transport::Channel::kProgress, this);
  status_reader_ = node_->reader(transport::Channel::kStatus, this);
  resender_ = std::thread([this] { resendLoop(); });
}

Client::~Client() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  stop_.notify_all();
  resender_.join();
  request_writer_->set_listener(nullptr);
  // No listener call starts from here on, and those running finish before DDS and the members
  // they touch go (one may be the call that answered the thread now destroying this Client).
  callbacks_.close();
  result_reader_->set_listener(nullptr);
  progress_reader_->set_listener(nullptr);
  status_reader_->set_listener(nullptr);
  node_.reset();
}

void Client::RequestReaders::on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                                                    const eprosima::fastdds::dds::PublicationMatchedStatus& info) {
  eprosima::fastrtps::rtps::GUID_t reader;
  eprosima::fastrtps::rtps::iHandle2GUID(reader, info.last_subscription_handle);
  const auto& prefix = reader.guidPrefix.value;
  const std::string participant(reinterpret_cast<const char*>(prefix), sizeof(prefix));
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.current_count_change > 0) {
    ++readers_[participant];
  } else if (info.current_count_change < 0 && --readers_[participant] <= 0) {
    readers_.erase(participant);
  }
}

bool Client::RequestReaders::has(const std::string& participant) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return readers_.count(participant) > 0;
}

std::string Client::pickDaemon() const {
  // Least loaded by waiting plus running jobs per worker; ties (heartbeats come once a second, so
  // a burst of clients sees the same figures) are broken at random, so they spread. Daemons that
  // can take the request (their participant reads the request topic) and have not ignored one
  // come first: a made-up heartbeat is never chosen while a real daemon is known.
  std::vector<std::string> best_ids;
  double best = 1e300;
  int best_tier = 2;
  const auto now = Clock::now();
  for (const auto& [id, d] : daemons_) {
    if (!d.accepting || now - d.last_seen > options_.daemon_timeout || d.workers == 0) continue;
    if (!options_.model_hash.empty() && d.model_hash != options_.model_hash) continue;
    const auto avoided = unresponsive_.find(id);
    const bool responsive = avoided == unresponsive_.end() || now - avoided->second > kAvoidFor;
    const int tier = request_readers_.has(d.participant) && responsive ? 0 : 1;
    const double load = static_cast<double>(d.queue_depth + d.workers_busy) / d.workers;
    if (tier < best_tier || (tier == best_tier && load < best - 1e-9)) {
      best_tier = tier;
      best = load;
      best_ids.clear();
    }
    if (tier == best_tier && load <= best + 1e-9) best_ids.push_back(id);
  }
  if (best_ids.empty()) return "";
  std::uniform_int_distribution<size_t> pick(0, best_ids.size() - 1);
  return best_ids[pick(rng_)];
}

void Client::heardFrom(const std::string& daemon_id, Pending& pending) {
  pending.last_heard = Clock::now();
  if (daemon_id == pending.request.target_daemon_id()) pending.acknowledged = true;
  unresponsive_.erase(daemon_id);
  if (daemons_.count(daemon_id) > 0) last_word_[daemon_id] = pending.last_heard;
}

bool Client::alive(const std::string& daemon_id, Clock::time_point now) const {
  const auto it = daemons_.find(daemon_id);
  return it != daemons_.end() && it->second.accepting && now - it->second.last_seen <= options_.daemon_timeout;
}

Submission Client::submit(const task::Task& task, ProgressCallback on_progress) {
  wire::PlanRequest_ request;
  request.client_id(client_id_);
  request.model_hash(options_.model_hash);
  request.task(transport::toWire(task));
  Submission submission;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    request.request_id(client_id_ + "-" + std::to_string(next_id_++));
    request.target_daemon_id(pickDaemon());
    Pending& p = pending_[request.request_id()];
    p.request = request;
    p.on_progress = std::move(on_progress);
    p.last_sent = p.last_heard = Clock::now();
    submission.plan = p.promise.get_future();
  }
  submission.request_id = request.request_id();
  // A daemon counts a writer alive only from its first assertion after they matched: asserted just
  // before the request (on the same transport, so it arrives first), a client killed at once is
  // already followed (resendLoop's next assertion can be 100 ms away).
  if (liveliness_writer_ != nullptr) liveliness_writer_->assert_liveliness();
  request_writer_->write(&request);
  return submission;
}

void Client::resendLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_.wait_for(lock, std::chrono::milliseconds(100), [&] { return stopping_; })) {
    std::vector<wire::PlanRequest_> to_send;
    std::vector<std::pair<std::promise<plan::Plan>, plan::Plan>> handed_back;
    const auto now = Clock::now();
    for (auto it = pending_.begin(); it != pending_.end();) {
      Pending& p = it->second;
      const std::string& target = p.request.target_daemon_id();
      const auto avoided = unresponsive_.find(target);
      const auto word = last_word_.find(target);
      const bool heard_lately = word != last_word_.end() && now - word->second < kAvoidFor;
      // A daemon whose heartbeat shows work waiting is slow for a reason (a flood ahead of our
      // request in its listener), not to be avoided.
      const auto info = daemons_.find(target);
      const bool working = info != daemons_.end() && info->second.queue_depth + info->second.workers_busy > 0;
      if (!target.empty() && alive(target, now) && !p.acknowledged && !heard_lately && !working &&
          now - p.last_sent >= options_.ack_deadline &&
          (avoided == unresponsive_.end() || now - avoided->second > kAvoidFor)) {
        unresponsive_[target] = now;
        // It took the request and said nothing: avoided for kAvoidFor (or until it acknowledges
        // one), and the request goes to another daemon if there is one.
        const std::string other = pickDaemon();
        if (!other.empty() && other != target) {
          p.request.target_daemon_id(other);
          p.acknowledged = false;
          p.last_sent = now;
          ++resends_;
          to_send.push_back(p.request);
          ++it;
          continue;
        }
      }
      if (!target.empty() && !alive(target, now)) {
        // Its daemon is gone (killed, or stopping): the same request id goes to another one.
        const std::string other = pickDaemon();
        if (other.empty() || other == target) {
          if (p.handed_back && now - p.handed_back_at >= options_.failover_wait) {
            p.handed_back->mutable_statistics()->set_message(p.handed_back->statistics().message() +
                                                             "; no other daemon took the job within " +
                                                             std::to_string(options_.failover_wait.count()) + " ms");
            handed_back.emplace_back(std::move(p.promise), std::move(*p.handed_back));
            it = pending_.erase(it);
          } else {
            ++it;
          }
          continue;
        }
        p.request.target_daemon_id(other);
        p.acknowledged = false;
        p.handed_back.reset();
      } else if (now - p.last_heard < options_.resend_after || now - p.last_sent < options_.resend_after) {
        ++it;
        continue;
      } else if (target.empty()) {
        p.request.target_daemon_id(pickDaemon());
        p.acknowledged = false;
      }
      p.last_sent = now;
      ++resends_;
      to_send.push_back(p.request);
      ++it;
    }
    lock.unlock();
    for (auto& r : to_send) request_writer_->write(&r);
    // Every 100 ms, for a lease of 1 s: the daemons cancel our jobs when this stops.
    if (liveliness_writer_ != nullptr) liveliness_writer_->assert_liveliness();
    // Last: the waiting thread may destroy this Client once a value is set (the destructor joins
    // this thread, so the loop's next lock is still safe).
    for (auto& [promise, answer] : handed_back) promise.set_value(std::move(answer));
    lock.lock();
  }
}

bool Client::awaitingFailover(const std::string& request_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = pending_.find(request_id);
  return it != pending_.end() && it->second.handed_back.has_value();
}

plan::Plan Client::wait(Submission& submission, std::chrono::milliseconds timeout, const std::atomic<bool>* interrupt) {
  auto deadline = Clock::now() + timeout;
  std::string why = "no reply within " + std::to_string(timeout.count()) + " ms";
  bool cancelled = false;
  while (Clock::now() < deadline) {
    if (submission.plan.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready) {
      return submission.plan.get();
    }
    if (interrupt != nullptr && interrupt->load() && !cancelled) {
      // Interrupted: the job is not left to run out its budget on the daemon.
      cancelled = true;
      cancel(submission.request_id);
      deadline = std::min(deadline, Clock::now() + options_.cancel_wait);
      why = "interrupted; the job was cancelled and no answer came within " +
            std::to_string(options_.cancel_wait.count()) + " ms";
    }
    // Not even a stopping one: nobody left to answer (a handed-back job waits out failover_wait).
    if (daemons().empty() && !awaitingFailover(submission.request_id)) {
      why = "no momentumd alive to answer";
      break;
    }
  }
  {
    // Forgotten: no more re-sends, and a late reply is dropped.
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.erase(submission.request_id);
  }
  plan::Plan p;
  p.mutable_statistics()->set_status(plan::TIMEOUT);
  p.mutable_statistics()->set_message(why);
  return p;
}

bool Client::cancel(const std::string& request_id) {
  wire::Cancel_ c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_.find(request_id) == pending_.end()) return false;
  }
  c.request_id(request_id);
  c.client_id(client_id_);
  return cancel_writer_->write(&c);
}

bool Client::anyAcceptingDaemon() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  for (const auto& [id, d] : daemons_) {
    if (alive(id, now) && (options_.model_hash.empty() || d.model_hash == options_.model_hash)) return true;
  }
  return false;
}

std::vector<DaemonInfo> Client::daemons() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<DaemonInfo> out;
  const auto now = Clock::now();
  for (const auto& [id, d] : daemons_) {
    if (now - d.last_seen <= options_.daemon_timeout) out.push_back(d);
  }
  return out;
}

int Client::daemonWritersMatched() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
  status_reader_->get_subscription_matched_status(matched);
  return matched.current_count;
}

bool Client::waitForDaemon(std::chrono::milliseconds timeout) const {
  // A daemon follows this client's liveliness only once its reader has matched the liveliness
  // writer: a client killed before then kept its job running until its participant's lease (20 s)
  // ran out (seen in dds.client_vanished, on a loaded machine). So that match is waited for too, but
  // not for ever: a daemon whose permissions predate the topic never matches it.
  constexpr auto kLivelinessMatchWait = std::chrono::seconds(2);
  const auto deadline = Clock::now() + timeout;
  std::optional<Clock::time_point> requests_matched;
  while (Clock::now() < deadline) {
    // The result reader matches later: a daemon makes this client's result writer (in its
    // partition) when the first request arrives, and holds each result until the reader matched.
    eprosima::fastdds::dds::PublicationMatchedStatus requests, liveliness;
    request_writer_->get_publication_matched_status(requests);
    if (anyAcceptingDaemon() && requests.current_count > 0) {
      if (!requests_matched) requests_matched = Clock::now();
      if (liveliness_writer_ == nullptr) return true;
      liveliness_writer_->get_publication_matched_status(liveliness);
      if (liveliness.current_count > 0 || Clock::now() - *requests_matched >= kLivelinessMatchWait) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

unsigned long long Client::resends() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return resends_;
}

void Client::on_data_available(DataReader* reader) {
  const transport::ListenerGate::Call call(callbacks_);
  if (!call.passed()) return;
  using transport::Channel;
  if (transport::readsChannel(reader, Channel::kStatus)) {
    onStatus(reader);
  } else if (transport::readsChannel(reader, Channel::kProgress)) {
    onProgress(reader);
  } else if (transport::readsChannel(reader, Channel::kResult)) {
    onResult(reader);
  }
}

void Client::onStatus(DataReader* reader) {
  transport::takeEach<wire::PlannerStatus_>(reader, [&](const wire::PlannerStatus_& s, const SampleInfo& info) {
    DaemonInfo d;
    d.daemon_id = s.daemon_id();
    d.version = s.version();
    d.model_name = s.model_name();
    d.model_hash = s.model_hash();
    const auto& prefix = info.sample_identity.writer_guid().guidPrefix.value;
    d.participant.assign(reinterpret_cast<const char*>(prefix), sizeof(prefix));
    d.workers = s.workers();
    d.workers_busy = s.workers_busy();
    d.queue_depth = s.queue_depth();
    d.queue_limit = s.queue_limit();
    d.jobs_done = s.jobs_done();
    d.jobs_failed = s.jobs_failed();
    d.uptime = s.uptime();
    d.accepting = s.accepting();
    d.last_seen = Clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (daemons_.count(d.daemon_id) == 0 && daemons_.size() >= kMaxDaemons) {
      for (auto it = daemons_.begin(); it != daemons_.end();) {
        it = d.last_seen - it->second.last_seen > options_.daemon_timeout ? daemons_.erase(it) : std::next(it);
      }
      for (auto it = unresponsive_.begin(); it != unresponsive_.end();) {
        it = daemons_.count(it->first) == 0 ? unresponsive_.erase(it) : std::next(it);
      }
      for (auto it = last_word_.begin(); it != last_word_.end();) {
        it = daemons_.count(it->first) == 0 ? last_word_.erase(it) : std::next(it);
      }
      if (daemons_.size() >= kMaxDaemons) return;
    }
    daemons_[d.daemon_id] = d;
  });
}

void Client::onProgress(DataReader* reader) {
  transport::takeEach<wire::Progress_>(reader, [&](const wire::Progress_& w) {
    if (w.client_id() != client_id_) return;
    ProgressCallback callback;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = pending_.find(w.request_id());
      if (it == pending_.end()) return;
      heardFrom(w.daemon_id(), it->second);
      callback = it->second.on_progress;
    }
    if (!callback) return;
    JobProgress p;
    p.request_id = w.request_id();
    p.daemon_id = w.daemon_id();
    p.state = w.state() == 2 ? JobProgress::State::kRunning : JobProgress::State::kQueued;
    p.iteration = w.iteration();
    p.objective = w.objective();
    p.infeasibility = w.infeasibility();
    p.elapsed = w.elapsed();
    callback(p);
  });
}

void Client::onResult(DataReader* reader) {
  // The answers are given after the last take: a waiting thread may destroy this Client (and its
  // reader) as soon as one is set, and a take on a destroyed reader wrote through freed memory
  // (seen under ASan: a bad free in ~PlanResult_).
  std::vector<std::pair<std::promise<plan::Plan>, plan::Plan>> answers;
  transport::takeEach<wire::PlanResult_>(reader, [&](const wire::PlanResult_& r) {
    if (r.client_id() != client_id_) return;
    std::promise<plan::Plan> promise;
    wire::TaskSpec_ task;
    std::optional<wire::PlanRequest_> moved;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = pending_.find(r.request_id());
      if (it == pending_.end()) return;  // answered already (a retry's second reply)
      heardFrom(r.daemon_id(), it->second);
      if (r.status() == plan::SHUTTING_DOWN) {
        // A daemon that is stopping hands the job back: it goes to another daemon under the same
        // id, as after a daemon's death (a rolling restart fails no work). With no other daemon
        // yet, the job waits for one (resendLoop) up to failover_wait before the answer is final.
        const auto d = daemons_.find(r.daemon_id());
        if (d != daemons_.end()) d->second.accepting = false;
        const std::string other = pickDaemon();
        if (!other.empty() && other != r.daemon_id()) {
          it->second.request.target_daemon_id(other);
          it->second.acknowledged = false;
          it->second.last_sent = it->second.last_heard = Clock::now();
          it->second.handed_back.reset();
          ++resends_;
          moved = it->second.request;
        } else {
          plan::Plan answer = transport::fromWire(r);
          *answer.mutable_task() = transport::fromWire(it->second.request.task());
          it->second.handed_back = std::move(answer);
          it->second.handed_back_at = Clock::now();
          return;
        }
      }
      if (!moved) promise = std::move(it->second.promise);
      if (!moved) {
        task = it->second.request.task();
        pending_.erase(it);
      }
    }
    if (moved) {
      request_writer_->write(&*moved);
      return;
    }
    plan::Plan plan = transport::fromWire(r);
    *plan.mutable_task() = transport::fromWire(task);
    answers.emplace_back(std::move(promise), std::move(plan));
  });
  for (auto& [promise, plan] : answers) promise.set_value(std::move(plan));
}

}  // namespace momentum::client
