#pragma once
// Listens to the controller's per-plan summaries (rt/momentum/tracking_summary), for clients that
// want to know how a plan went on the robot, not only what was planned.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/listener_gate.hpp"
#include "momentum_msgs.h"

namespace momentum::client {

class TrackingListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  TrackingListener(int domain, const std::string& fastdds_profile);
  ~TrackingListener() override;

  // The next summary published after this listener was created, or nothing within the timeout.
  std::optional<momentum_msgs::msg::dds_::TrackingSummary_> next(std::chrono::milliseconds timeout);

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  std::unique_ptr<transport::DdsNode> node_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  transport::ListenerGate gate_;  // a waiter may destroy this listener as soon as next() returns
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<momentum_msgs::msg::dds_::TrackingSummary_> summaries_;
};

}  // namespace momentum::client
