#include "momentum/client/loop_steering.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include <thread>

#include "momentum/transport/convert.hpp"
#include "momentum/transport/take_each.hpp"

namespace momentum::client {

namespace wire = transport::wire;

LoopSteering::LoopSteering(int domain, const std::string& fastdds_profile)
    : node_(std::make_unique<transport::DdsNode>(domain, fastdds_profile, "momentum_loop_steering")),
      writer_(node_->writer(transport::Channel::kLoopGoal)) {}

LoopSteering::~LoopSteering() = default;

bool LoopSteering::waitForLoop(std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  while (true) {
    writer_->get_publication_matched_status(matched);
    if (matched.current_count > 0) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool LoopSteering::send(const std::string& loop_id, bool cancel, const task::Task* goals,
                        std::chrono::milliseconds timeout) {
  wire::LoopGoal_ message;
  message.loop_id(loop_id);
  message.cancel(cancel);
  if (goals != nullptr) message.task(transport::toWire(*goals));
  if (!writer_->write(&message)) return false;
  const auto ms = timeout.count();
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<int32_t>(ms / 1000), static_cast<uint32_t>(ms % 1000) * 1000000u)) == ReturnCode_t::RETCODE_OK;
}

bool LoopSteering::setGoals(const std::string& loop_id, const task::Task& goals, std::chrono::milliseconds timeout) {
  return send(loop_id, false, &goals, timeout);
}

bool LoopSteering::cancel(const std::string& loop_id, std::chrono::milliseconds timeout) {
  return send(loop_id, true, nullptr, timeout);
}

LoopGoalInbox::LoopGoalInbox(int domain, const std::string& fastdds_profile, std::string loop_id)
    : node_(std::make_unique<transport::DdsNode>(domain, fastdds_profile, "momentum_replan_loop")),
      loop_id_(std::move(loop_id)) {
  reader_ = node_->reader(transport::Channel::kLoopGoal, this);
}

LoopGoalInbox::~LoopGoalInbox() {
  gate_.close();
  reader_->set_listener(nullptr);
  node_.reset();
}

void LoopGoalInbox::on_data_available(eprosima::fastdds::dds::DataReader* reader) {
  const transport::ListenerGate::Call call(gate_);
  if (!call.passed()) return;
  transport::takeEach<wire::LoopGoal_>(reader, [&](const wire::LoopGoal_& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (m.loop_id() != loop_id_) {
      ++ignored_;
      return;
    }
    if (commands_.size() == kDepth) {
      commands_.pop_front();
      ++ignored_;
    }
    commands_.push_back({m.cancel(), m.cancel() ? task::Task() : transport::fromWire(m.task())});
  });
}

std::optional<LoopCommand> LoopGoalInbox::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (commands_.empty()) return std::nullopt;
  LoopCommand c = std::move(commands_.front());
  commands_.pop_front();
  return c;
}

unsigned long long LoopGoalInbox::ignored() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ignored_;
}

}  // namespace momentum::client
