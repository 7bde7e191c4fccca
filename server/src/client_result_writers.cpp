#include "client_result_writers.hpp"

#include <algorithm>

namespace momentum::server {

ServiceReplyWriter* ClientResultWriters::find(const std::string& client_id) {
  const auto found = writers_.find(client_id);
  if (found == writers_.end()) return nullptr;
  recent_.splice(recent_.begin(), recent_, found->second.recent);
  return found->second.writer.get();
}

void ClientResultWriters::prepare(const std::string& client_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writers_.count(client_id) == 0 && std::find(wanted_.begin(), wanted_.end(), client_id) == wanted_.end() &&
      wanted_.size() < kMaxWaiting) {
    wanted_.push_back(client_id);
  }
}

void ClientResultWriters::send(const std::string& client_id, const momentum_msgs::msg::dds_::PlanResult_& result,
                               const eprosima::fastrtps::rtps::SampleIdentity& to) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (ServiceReplyWriter* writer = find(client_id)) {
    writer->send(result, to);
    return;
  }
  if (waiting_.size() >= kMaxWaiting) {
    ++dropped_;
    return;
  }
  waiting_.push_back({client_id, result, to, std::chrono::steady_clock::now()});
  if (std::find(wanted_.begin(), wanted_.end(), client_id) == wanted_.end()) wanted_.push_back(client_id);
}

size_t ClientResultWriters::poll() {
  std::vector<std::string> wanted;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    wanted.swap(wanted_);
  }
  // Made outside the lock: creating an endpoint takes Fast DDS's own locks, which its listener
  // threads hold while they call send().
  std::vector<std::pair<std::string, std::unique_ptr<ServiceReplyWriter>>> made;
  for (const auto& client : wanted) {
    try {
      made.emplace_back(client, std::make_unique<ServiceReplyWriter>(node_, transport::Channel::kResult,
                                                                     transport::clientPartition(client)));
    } catch (const transport::TransportError&) {
      // DDS refused it (permissions): its results are dropped below, counted.
    }
  }
  std::vector<std::unique_ptr<ServiceReplyWriter>> evicted;  // deleted outside the lock too
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [client, writer] : made) {
    if (writers_.count(client) != 0) continue;
    if (writers_.size() >= kMaxClients) {
      // The least recently used client's writer goes; a result it still held is asked for again
      // by its client and answered from the daemon's result cache.
      auto oldest = writers_.find(recent_.back());
      evicted.push_back(std::move(oldest->second.writer));
      writers_.erase(oldest);
      recent_.pop_back();
    }
    recent_.push_front(client);
    writers_.emplace(client, Entry{std::move(writer), recent_.begin()});
  }
  const auto now = std::chrono::steady_clock::now();
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (ServiceReplyWriter* writer = find(it->client_id)) {
      writer->send(it->result, it->to);
      it = waiting_.erase(it);
    } else if (now - it->since > ServiceReplyWriter::kWait) {
      ++dropped_;
      it = waiting_.erase(it);
    } else {
      if (std::find(wanted_.begin(), wanted_.end(), it->client_id) == wanted_.end()) wanted_.push_back(it->client_id);
      ++it;
    }
  }
  size_t dropped = dropped_;
  dropped_ = 0;
  for (auto& [client, entry] : writers_) dropped += entry.writer->poll();
  // `evicted` goes after the lock (declared before it).
  return dropped;
}

bool ClientResultWriters::holding() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!waiting_.empty()) return true;
  return std::any_of(writers_.begin(), writers_.end(), [](const auto& w) { return w.second.writer->holding(); });
}

void ClientResultWriters::flush(std::chrono::milliseconds timeout) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (auto& [client, entry] : writers_) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    entry.writer->flush(transport::ddsDuration(left));
  }
}

}  // namespace momentum::server
