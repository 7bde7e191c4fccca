#pragma once
// The daemon's plan results, each client's in its own DDS partition (transport::clientPartition):
// a participant that reads rt/momentum/plan_result without joining a client's partition receives
// none of its plans.
// One writer per client, the least recently used deleted past kMaxClients. A client's writer is
// made by poll(), on the daemon's own thread: a DDS listener (where requests arrive and are
// answered) that creates an endpoint deadlocks Fast DDS 2.9 (the daemon stopped, seen). Results
// for a client without a writer yet wait for it, and every result waits until the reader of the
// requester's participant has matched (ServiceReplyWriter), at most ServiceReplyWriter::kWait.
#include <chrono>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "momentum_msgs.h"
#include "service_reply_writer.hpp"

namespace momentum::server {

class ClientResultWriters {
 public:
  explicit ClientResultWriters(transport::DdsNode& node) : node_(node) {}

  // Asks for the client's writer early (made by the next poll), so that its reader matches while
  // the job waits and plans.
  void prepare(const std::string& client_id);
  // Sends `result` to the request `to` of `client_id`, now or once its writer exists and matched.
  void send(const std::string& client_id, const momentum_msgs::msg::dds_::PlanResult_& result,
            const eprosima::fastrtps::rtps::SampleIdentity& to);
  // From the daemon's own thread, often: makes the writers asked for, writes what waited for them
  // and what has matched since. Returns how many results were dropped (never matched, or evicted).
  size_t poll();
  // Whether results wait for a writer to be made or for their reader to match.
  bool holding() const;
  // Waits for every writer's results to be acknowledged, up to `timeout` in all.
  void flush(std::chrono::milliseconds timeout);

  static constexpr size_t kMaxClients = 64;
  static constexpr size_t kMaxWaiting = 256;  // results for clients whose writer is not made yet

 private:
  struct Waiting {
    std::string client_id;
    momentum_msgs::msg::dds_::PlanResult_ result;
    eprosima::fastrtps::rtps::SampleIdentity to;
    std::chrono::steady_clock::time_point since;
  };
  struct Entry {
    std::unique_ptr<ServiceReplyWriter> writer;
    std::list<std::string>::iterator recent;
  };
  ServiceReplyWriter* find(const std::string& client_id);  // under mutex_; marks it used

  transport::DdsNode& node_;
  mutable std::mutex mutex_;
  std::list<std::string> recent_;  // most recently used first
  std::map<std::string, Entry> writers_;
  std::vector<std::string> wanted_;  // clients whose writer poll() makes
  std::vector<Waiting> waiting_;
  size_t dropped_ = 0;
};

}  // namespace momentum::server
