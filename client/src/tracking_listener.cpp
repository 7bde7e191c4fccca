#include "momentum/client/tracking_listener.hpp"

#include "momentum/transport/take_each.hpp"

namespace momentum::client {

TrackingListener::TrackingListener(int domain, const std::string& fastdds_profile)
    : node_(std::make_unique<transport::DdsNode>(domain, fastdds_profile, "momentum_tracking_listener")) {
  reader_ = node_->reader(transport::Channel::kTrackingSummary, this);
}

TrackingListener::~TrackingListener() {
  gate_.close();
  reader_->set_listener(nullptr);
  node_.reset();
}

void TrackingListener::on_data_available(eprosima::fastdds::dds::DataReader* reader) {
  const transport::ListenerGate::Call call(gate_);
  if (!call.passed()) return;
  transport::takeEach<momentum_msgs::msg::dds_::TrackingSummary_>(
      reader, [&](const momentum_msgs::msg::dds_::TrackingSummary_& s) {
        std::lock_guard<std::mutex> lock(mutex_);
        summaries_.push_back(s);
        arrived_.notify_all();
      });
}

std::optional<momentum_msgs::msg::dds_::TrackingSummary_> TrackingListener::next(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!arrived_.wait_for(lock, timeout, [&] { return !summaries_.empty(); })) return std::nullopt;
  auto s = summaries_.front();
  summaries_.pop_front();
  return s;
}

}  // namespace momentum::client
