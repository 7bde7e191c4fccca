// A listener shared by several readers must hand each sample to the handler of its own topic, also
// for samples that arrive while the readers are being created: Fast DDS calls a reader's listener as
// soon as the reader matches, before create_datareader has returned it. The client once took such a
// transient-local heartbeat as a plan result (its status reader not yet assigned), and read a string
// through a pointer of 0x33 (an ASan SEGV in dds.daemon_end_to_end).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "momentum/client/client.hpp"
#include "momentum/transport/dds_node.hpp"
#include "momentum_msgs.h"

namespace momentum {
namespace {

constexpr int kDomain = 153;

TEST(ListenerDispatch, ReadsChannelTellsReadersApartByTopic) {
  transport::DdsNode node(kDomain, "");
  auto* status = node.reader(transport::Channel::kStatus, nullptr);
  auto* result = node.reader(transport::Channel::kResult, nullptr, transport::clientPartition("a"));
  EXPECT_TRUE(transport::readsChannel(status, transport::Channel::kStatus));
  EXPECT_FALSE(transport::readsChannel(status, transport::Channel::kResult));
  EXPECT_TRUE(transport::readsChannel(result, transport::Channel::kResult));
  EXPECT_FALSE(transport::readsChannel(result, transport::Channel::kProgress));
}

// One heartbeat, written once and kept for late readers (transient-local, as a daemon's): every
// client made afterwards lists the daemon from that sample alone, whenever its listener was called.
TEST(ListenerDispatch, AHeartbeatThatArrivesDuringConstructionIsAHeartbeat) {
  transport::DdsNode daemon(kDomain, "");
  auto* writer = daemon.writer(transport::Channel::kStatus);
  momentum_msgs::msg::dds_::PlannerStatus_ status;
  status.daemon_id("dispatch-daemon");
  status.accepting(true);
  status.workers(1);
  ASSERT_TRUE(writer->write(&status));
  for (int client_number = 0; client_number < 8; ++client_number) {
    client::Client c(kDomain, "");
    bool listed = false;
    for (int i = 0; i < 500 && !listed; ++i) {  // 10 s: discovery on a loaded machine
      for (const auto& d : c.daemons()) listed = listed || d.daemon_id == "dispatch-daemon";
      if (!listed) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(listed) << "client " << client_number << " never listed the daemon of the one heartbeat";
  }
}

}  // namespace
}  // namespace momentum
