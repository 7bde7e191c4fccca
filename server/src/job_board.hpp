#pragma once
// The daemon's job logic, apart from DDS: admission (a bounded queue; BUSY when full), one plan per
// request id (a repeat of a queued or running job is told so; of a finished one, answered from a
// bounded cache of results), cancellation (queued, about to start, or running) and shutdown
// (stop accepting, cancel the running jobs, hand back the queued ones). Thread-safe: one producer
// (the request listener), a cancel listener, and the workers. `Reply` is where an answer goes and
// `Result` what is cached; the board only stores them.
#include <atomic>
#include <chrono>
#include <deque>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "job_queue.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/task.pb.h"

namespace momentum::server {

// Identifies a request: its client id and request id as a pair (neither can stand for the other,
// whatever characters they hold).
inline std::string jobKey(const std::string& client_id, const std::string& request_id) {
  return std::to_string(client_id.size()) + ":" + client_id + request_id;
}

template <class Reply>
struct Job {
  std::string key;  // jobKey(client_id, request_id)
  std::string client_id, request_id;
  size_t fingerprint = 0;   // of the task as the client sent it: a reused id must bring the same
  PlanningProblem problem;  // validated once, on arrival
  task::Task task;          // as planned (defaults and robot state filled in), for the plan's echo
  Reply reply;
  // Who may cancel it: an opaque identity of the requester (the daemon's: the DDS participant that
  // wrote the request). Empty: anyone.
  std::string owner;
  std::chrono::steady_clock::time_point received;
};

// Whose share of the workers a job counts against: its requester's identity, else its client id
// (a client id is the client's own claim; a participant cannot pass for another).
inline const std::string& requesterOf(const std::string& owner, const std::string& client_id) {
  return owner.empty() ? client_id : owner;
}

// A job the board holds: queued (worker -1) or running on a worker.
struct HeldJob {
  std::string client_id, request_id;
  size_t fingerprint = 0;
  int worker = -1;
  bool cancelled = false;  // cancelled after a worker took it from the queue, before it started
  std::chrono::steady_clock::time_point received;
  std::string owner;  // Job::owner
};

// kConflict: the id was used before (held or cached) for a different task.
// kBusyAgain: a copy of a request answered BUSY moments ago (a client's re-send, sent before the
// BUSY reached it): answered BUSY again, not planned for a client that has its answer.
enum class Arrival { kNew, kCached, kHeld, kConflict, kShuttingDown, kBusyAgain };
enum class Admission { kQueued, kBusy, kHeld, kShuttingDown };
// kNotOwner: the job is held, but the cancel came from someone other than its requester.
enum class Cancellation { kNotHeld, kNotOwner, kRunning, kRemovedFromQueue, kBeforeStart };

template <class Reply, class Result>
class JobBoard {
 public:
  using JobT = Job<Reply>;

  JobBoard(int workers, size_t queue_limit, size_t cache_size) : queue_(queue_limit), cache_size_(cache_size) {
    for (int i = 0; i < workers; ++i) cancel_.push_back(std::make_unique<std::atomic<bool>>(false));
  }

  // What to do with a request before it is validated: answered from the cache (*cached set),
  // already held (*held set: tell the client its progress), an id reused for another task,
  // refused while shutting down, or new.
  Arrival arrive(const std::string& key, size_t fingerprint, Result* cached, HeldJob* held) const {
    {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      const auto hit = cache_.find(key);
      if (hit != cache_.end()) {
        if (hit->second.fingerprint != fingerprint) return Arrival::kConflict;
        *cached = hit->second.result;
        return Arrival::kCached;
      }
    }
    std::lock_guard<std::mutex> lock(held_mutex_);
    const auto it = held_.find(key);
    if (it != held_.end()) {
      if (it->second.fingerprint != fingerprint) return Arrival::kConflict;
      *held = it->second;
      return Arrival::kHeld;
    }
    const auto busy = busy_answered_.find(key);
    if (busy != busy_answered_.end() && std::chrono::steady_clock::now() - busy->second < kBusyMemory) {
      return Arrival::kBusyAgain;
    }
    return accepting_ ? Arrival::kNew : Arrival::kShuttingDown;
  }

  // Queues a validated job; on kQueued, *held is its entry (for a first progress message).
  Admission admit(JobT job, HeldJob* held) {
    std::lock_guard<std::mutex> lock(held_mutex_);
    if (!accepting_) return Admission::kShuttingDown;
    if (held_.count(job.key)) return Admission::kHeld;
    const std::string key = job.key;
    HeldJob entry{job.client_id, job.request_id, job.fingerprint, -1, false, job.received, job.owner};
    if (!queue_.push(std::move(job))) {
      rememberBusy(key);
      return Admission::kBusy;
    }
    held_[key] = entry;
    *held = entry;
    return Admission::kQueued;
  }

  // Blocks for the next job of `worker`; nullopt once shut down. Fair between requesters: the job
  // of the requester with the fewest running jobs goes first (one client's burst cannot hold every
  // worker while another waits); among those, the worker's own family (warm in its planner), then
  // the oldest. A job cancelled between leaving the queue and starting comes back with *cancelled
  // set and is no longer held; otherwise the job is running on `worker` and its cancel flag is
  // cleared.
  std::optional<JobT> take(int worker, const std::string& family, bool* cancelled) {
    auto job = queue_.pop([&](const JobT& j) {
      const bool own_family = !family.empty() && j.task.name() == family;
      return 2L * runningOf(requesterOf(j.owner, j.client_id)) + (own_family ? 0 : 1);
    });
    if (!job) return job;
    std::lock_guard<std::mutex> lock(held_mutex_);
    const auto it = held_.find(job->key);
    *cancelled = it == held_.end() || it->second.cancelled;
    if (*cancelled) {
      if (it != held_.end()) held_.erase(it);
    } else {
      it->second.worker = worker;
      ++busy_;
      countRunning(requesterOf(it->second.owner, it->second.client_id), +1);
      // A cancel of the previous job must not carry over (during shutdown every job is cancelled).
      if (accepting_) cancel_[static_cast<size_t>(worker)]->store(false);
    }
    return job;
  }

  // The job is answered: `result` (if any) is cached for retries of the same task, then the job is
  // no longer held, so that from here on a retry is answered from the cache.
  void finish(const std::string& key, size_t fingerprint, const Result* result) {
    if (result != nullptr) {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      if (cache_.emplace(key, Cached{*result, fingerprint}).second) cache_order_.push_back(key);
      while (cache_order_.size() > cache_size_) {
        cache_.erase(cache_order_.front());
        cache_order_.pop_front();
      }
    }
    std::lock_guard<std::mutex> lock(held_mutex_);
    const auto it = held_.find(key);
    if (it != held_.end()) {
      if (it->second.worker >= 0) {
        --busy_;
        countRunning(requesterOf(it->second.owner, it->second.client_id), -1);
      }
      held_.erase(it);
    }
  }

  // A cancel for `key` from `owner`: a queued job is removed and returned in *removed (answer it
  // CANCELLED). Only the job's owner (Job::owner) may cancel it.
  Cancellation cancel(const std::string& key, const std::string& owner, std::optional<JobT>* removed) {
    std::lock_guard<std::mutex> lock(held_mutex_);
    const auto it = held_.find(key);
    if (it == held_.end()) return Cancellation::kNotHeld;  // not ours, or finished
    if (!it->second.owner.empty() && it->second.owner != owner) return Cancellation::kNotOwner;
    if (it->second.worker >= 0) {
      cancel_[static_cast<size_t>(it->second.worker)]->store(true);
      return Cancellation::kRunning;
    }
    *removed = queue_.remove([&](const JobT& j) { return j.key == key; });
    if (*removed) {
      held_.erase(it);
      return Cancellation::kRemovedFromQueue;
    }
    it->second.cancelled = true;  // a worker has just taken it: take() reports it cancelled
    return Cancellation::kBeforeStart;
  }

  // Cancels every job `owner` holds (its requester is gone): the running ones through their
  // workers' flags (returns how many), the queued ones removed into *removed (answer them).
  int cancelOwnedBy(const std::string& owner, std::vector<JobT>* removed) {
    std::lock_guard<std::mutex> lock(held_mutex_);
    int running = 0;
    for (auto it = held_.begin(); it != held_.end();) {
      if (owner.empty() || it->second.owner != owner) {
        ++it;
        continue;
      }
      if (it->second.worker >= 0) {
        cancel_[static_cast<size_t>(it->second.worker)]->store(true);
        ++running;
        ++it;
        continue;
      }
      const std::string key = it->first;
      if (auto job = queue_.remove([&](const JobT& j) { return j.key == key; })) {
        removed->push_back(std::move(*job));
        it = held_.erase(it);
      } else {
        it->second.cancelled = true;  // a worker has just taken it: take() reports it cancelled
        ++it;
      }
    }
    return running;
  }

  // Stops accepting, cancels the running jobs and returns the queued ones (no longer held).
  std::deque<JobT> shutdown() {
    std::lock_guard<std::mutex> lock(held_mutex_);
    accepting_ = false;
    std::deque<JobT> left = queue_.close();
    for (const auto& job : left) held_.erase(job.key);
    for (auto& c : cancel_) c->store(true);
    return left;
  }

  const std::atomic<bool>* cancelFlag(int worker) const { return cancel_[static_cast<size_t>(worker)].get(); }
  bool accepting() const { return accepting_; }
  int busy() const { return busy_.load(); }
  size_t queued() const { return queue_.size(); }
  size_t queueLimit() const { return queue_.limit(); }
  size_t held() const {
    std::lock_guard<std::mutex> lock(held_mutex_);
    return held_.size();
  }
  // The running jobs, for progress messages.
  std::vector<HeldJob> running() const {
    std::vector<HeldJob> out;
    std::lock_guard<std::mutex> lock(held_mutex_);
    for (const auto& [key, job] : held_) {
      if (job.worker >= 0) out.push_back(job);
    }
    return out;
  }

 private:
  // Copies of a request that come within this long of its BUSY answer are answered BUSY again (the
  // client library re-sends after 2 s without a word; under a flood the BUSY itself takes longer).
  static constexpr auto kBusyMemory = std::chrono::seconds(10);
  static constexpr size_t kBusyMemoryKeys = 4096;
  // Caller holds held_mutex_. Bounded: the oldest keys go first.
  void rememberBusy(const std::string& key) {
    const auto now = std::chrono::steady_clock::now();
    if (busy_answered_.emplace(key, now).second) busy_order_.push_back(key);
    while (busy_order_.size() > kBusyMemoryKeys ||
           (!busy_order_.empty() && now - busy_answered_[busy_order_.front()] >= kBusyMemory)) {
      busy_answered_.erase(busy_order_.front());
      busy_order_.pop_front();
    }
  }

  // Running jobs per requester (for take's fairness). Its own lock, taken inside the queue's and
  // the held jobs' locks, and never around another.
  int runningOf(const std::string& requester) const {
    std::lock_guard<std::mutex> lock(running_mutex_);
    const auto it = running_.find(requester);
    return it == running_.end() ? 0 : it->second;
  }
  void countRunning(const std::string& requester, int change) {
    std::lock_guard<std::mutex> lock(running_mutex_);
    if ((running_[requester] += change) <= 0) running_.erase(requester);
  }

  JobQueue<JobT> queue_;
  mutable std::mutex running_mutex_;
  std::unordered_map<std::string, int> running_;
  std::vector<std::unique_ptr<std::atomic<bool>>> cancel_;
  std::atomic<bool> accepting_{true};
  std::atomic<int> busy_{0};

  mutable std::mutex held_mutex_;
  std::unordered_map<std::string, HeldJob> held_;
  std::unordered_map<std::string, std::chrono::steady_clock::time_point> busy_answered_;  // under held_mutex_
  std::deque<std::string> busy_order_;

  struct Cached {
    Result result;
    size_t fingerprint;
  };
  const size_t cache_size_;
  mutable std::mutex cache_mutex_;
  std::list<std::string> cache_order_;
  std::unordered_map<std::string, Cached> cache_;
};

}  // namespace momentum::server
