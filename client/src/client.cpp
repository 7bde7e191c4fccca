#include "momentum/client/client.hpp"

#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <thread>

#include "momentum/transport/convert.hpp"

namespace momentum::client {

namespace wire = transport::wire;
using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;

Client::Client(int domain, const std::string& fastdds_profile, std::string client_id)
    : node_(std::make_unique<transport::DdsNode>(domain, fastdds_profile)), client_id_(std::move(client_id)) {
  if (client_id_.empty()) client_id_ = "client-" + node_->guid();
  request_writer_ = node_->writer(transport::Channel::kRequest);
  result_reader_ = node_->reader(transport::Channel::kResult, this);
  status_reader_ = node_->reader(transport::Channel::kStatus, this);
}

Client::~Client() {
  // Tear DDS down (its threads call on_data_available) before the members those calls touch.
  result_reader_->set_listener(nullptr);
  status_reader_->set_listener(nullptr);
  node_.reset();
}

std::future<plan::Plan> Client::submit(const task::Task& task, std::string* request_id) {
  wire::PlanRequest_ request;
  std::future<plan::Plan> future;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    request.request_id(client_id_ + "-" + std::to_string(next_id_++));
    request.client_id(client_id_);
    // The least-loaded accepting daemon, by waiting plus running jobs per worker.
    double best = 1e300;
    const auto now = std::chrono::steady_clock::now();
    for (const auto& [id, d] : daemons_) {
      if (!d.accepting || now - d.last_seen > std::chrono::seconds(3) || d.workers == 0) continue;
      const double load = static_cast<double>(d.queue_depth + d.workers_busy) / d.workers;
      if (load < best) {
        best = load;
        request.target_daemon_id(id);
      }
    }
    future = pending_[request.request_id()].get_future();
  }
  request.task(transport::toWire(task));
  if (request_id != nullptr) *request_id = request.request_id();
  request_writer_->write(&request);
  return future;
}

plan::Plan Client::wait(std::future<plan::Plan>& future, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string why = "no reply within " + std::to_string(timeout.count()) + " ms";
  while (std::chrono::steady_clock::now() < deadline) {
    if (future.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready) return future.get();
    if (!anyAcceptingDaemon()) {
      why = "no momentumd alive to answer";
      break;
    }
  }
  plan::Plan p;
  p.mutable_statistics()->set_status(plan::TIMEOUT);
  p.mutable_statistics()->set_message(why);
  return p;
}

bool Client::anyAcceptingDaemon() const {
  for (const auto& d : daemons()) {
    if (d.accepting) return true;
  }
  return false;
}

std::vector<DaemonInfo> Client::daemons(std::chrono::milliseconds fresh) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<DaemonInfo> out;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [id, d] : daemons_) {
    if (now - d.last_seen <= fresh) out.push_back(d);
  }
  return out;
}

bool Client::waitForDaemon(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (anyAcceptingDaemon()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void Client::on_data_available(DataReader* reader) {
  SampleInfo info;
  if (reader == status_reader_) {
    wire::PlannerStatus_ s;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      DaemonInfo d;
      d.daemon_id = s.daemon_id();
      d.version = s.version();
      d.workers = s.workers();
      d.workers_busy = s.workers_busy();
      d.queue_depth = s.queue_depth();
      d.queue_limit = s.queue_limit();
      d.jobs_done = s.jobs_done();
      d.jobs_failed = s.jobs_failed();
      d.uptime = s.uptime();
      d.accepting = s.accepting();
      d.last_seen = std::chrono::steady_clock::now();
      std::lock_guard<std::mutex> lock(mutex_);
      daemons_[d.daemon_id] = d;
    }
    return;
  }
  wire::PlanResult_ r;
  while (reader->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || r.client_id() != client_id_) continue;
    std::promise<plan::Plan> promise;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = pending_.find(r.request_id());
      if (it == pending_.end()) continue;  // answered already (a retry's second reply)
      promise = std::move(it->second);
      pending_.erase(it);
    }
    // Last: the waiting thread may destroy this Client as soon as the value is set.
    promise.set_value(transport::fromWire(r));
  }
}

}  // namespace momentum::client
