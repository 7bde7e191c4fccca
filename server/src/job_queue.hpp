#pragma once
// A bounded FIFO shared by the DDS listener (producer) and the workers (consumers).
#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

namespace momentum::server {

template <class Job>
class JobQueue {
 public:
  explicit JobQueue(size_t limit) : limit_(limit) {}

  // False when the queue is full or closed; the job is not taken.
  bool push(Job job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_ || jobs_.size() >= limit_) return false;
      jobs_.push_back(std::move(job));
    }
    ready_.notify_one();
    return true;
  }

  // Blocks until a job or close(); nullopt once closed and empty. Takes the job of least `rank`
  // (an integer; called under the queue's lock), the oldest of those.
  template <class Rank>
  std::optional<Job> pop(Rank rank) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return closed_ || !jobs_.empty(); });
    if (jobs_.empty()) return std::nullopt;
    auto it = jobs_.begin();
    long best = rank(*it);
    for (auto j = std::next(jobs_.begin()); j != jobs_.end() && best > 0; ++j) {
      const long r = rank(*j);
      if (r < best) {
        best = r;
        it = j;
      }
    }
    Job job = std::move(*it);
    jobs_.erase(it);
    return job;
  }

  // Takes out the first waiting job that `match` accepts (a cancelled one), if any.
  template <class Match>
  std::optional<Job> remove(Match match) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = jobs_.begin(); it != jobs_.end(); ++it) {
      if (match(*it)) {
        Job job = std::move(*it);
        jobs_.erase(it);
        return job;
      }
    }
    return std::nullopt;
  }

  // Stops accepting; returns the jobs still waiting, which no worker will take.
  std::deque<Job> close() {
    std::deque<Job> left;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
      left.swap(jobs_);
    }
    ready_.notify_all();
    return left;
  }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return jobs_.size();
  }
  size_t limit() const { return limit_; }

 private:
  const size_t limit_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> jobs_;
  bool closed_ = false;
};

}  // namespace momentum::server
