#pragma once
// Steering a running re-planning loop (momentum-controller replan --loop-id ID) from another process,
// on rt/momentum/loop_goal (LoopGoal.msg): LoopSteering sends new goals or a cancel; LoopGoalInbox
// is the loop's side, which keeps what arrives for it until the loop takes it.
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "momentum/task.pb.h"
#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/listener_gate.hpp"

namespace momentum::client {

class LoopSteering {
 public:
  LoopSteering(int domain, const std::string& fastdds_profile);
  ~LoopSteering();

  // Until a re-planning loop (any) listens, or the timeout.
  bool waitForLoop(std::chrono::milliseconds timeout) const;
  // The task's end-effector and base goals become the loop's from when it takes them. True when
  // every listening loop acknowledged the message within the timeout (delivered, not yet judged:
  // the loop validates the goals and says on its output what it did with them).
  bool setGoals(const std::string& loop_id, const task::Task& goals, std::chrono::milliseconds timeout);
  // The loop stops re-planning and the robot balances in place where it stands.
  bool cancel(const std::string& loop_id, std::chrono::milliseconds timeout);

 private:
  bool send(const std::string& loop_id, bool cancel, const task::Task* goals, std::chrono::milliseconds timeout);
  std::unique_ptr<transport::DdsNode> node_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// What a steering message asks of a loop.
struct LoopCommand {
  bool cancel = false;
  task::Task goals;  // with !cancel: the task whose goals become the loop's
};

class LoopGoalInbox : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // Keeps the messages for loop_id (others are not ours), at most kDepth (the oldest go first).
  LoopGoalInbox(int domain, const std::string& fastdds_profile, std::string loop_id);
  ~LoopGoalInbox() override;

  // The oldest command not yet taken, if any; never blocks.
  std::optional<LoopCommand> take();
  // Messages dropped: for other loops, or past the depth.
  unsigned long long ignored() const;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

  static constexpr size_t kDepth = 16;

 private:
  std::unique_ptr<transport::DdsNode> node_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::string loop_id_;
  transport::ListenerGate gate_;  // destroyed after the listener's last call
  mutable std::mutex mutex_;
  std::deque<LoopCommand> commands_;
  unsigned long long ignored_ = 0;
};

}  // namespace momentum::client
