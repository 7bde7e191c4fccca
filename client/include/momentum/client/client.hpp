#pragma once
// The Momentum client library: discovers momentumd daemons from their heartbeats and sends them
// plan requests over DDS; each reply reaches only this client.
#include <chrono>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"
#include "momentum/transport/dds_node.hpp"

namespace momentum::client {

struct DaemonInfo {
  std::string daemon_id;
  std::string version;
  unsigned workers = 0, workers_busy = 0, queue_depth = 0, queue_limit = 0;
  unsigned long long jobs_done = 0, jobs_failed = 0;
  double uptime = 0.0;
  bool accepting = false;
  std::chrono::steady_clock::time_point last_seen;
};

class Client : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // client_id "" = a unique one from the participant's GUID.
  Client(int domain, const std::string& fastdds_profile, std::string client_id = "");
  ~Client() override;

  // Sends the task to the least-loaded live daemon (or any daemon when none is known yet).
  // The future holds the plan; a request that is never answered never completes — use wait().
  std::future<plan::Plan> submit(const task::Task& task, std::string* request_id = nullptr);
  // Waits up to timeout, or until no accepting daemon has been heard from for 3 s; then the plan
  // has status TIMEOUT and a message saying which.
  plan::Plan wait(std::future<plan::Plan>& future, std::chrono::milliseconds timeout) const;

  // Daemons heard from within the last `fresh` (heartbeats come every second).
  std::vector<DaemonInfo> daemons(std::chrono::milliseconds fresh = std::chrono::seconds(3)) const;
  // Until a daemon that accepts jobs is heard from.
  bool waitForDaemon(std::chrono::milliseconds timeout) const;
  bool anyAcceptingDaemon() const;
  const std::string& clientId() const { return client_id_; }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  std::unique_ptr<transport::DdsNode> node_;  // destroyed first: no callback outlives the members
  std::string client_id_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* result_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;

  mutable std::mutex mutex_;
  std::map<std::string, std::promise<plan::Plan>> pending_;
  std::map<std::string, DaemonInfo> daemons_;
  unsigned long long next_id_ = 1;
};

}  // namespace momentum::client
