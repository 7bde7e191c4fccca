#pragma once
// The reply side of a ROS 2 service as rmw_fastrtps serves one: each reply written with the
// request's sample identity (its related_sample_identity), to the client's reply reader, and held
// until that reader has matched the writer: a reply written before, to a volatile reader, would
// never arrive (a client may send its request the moment it discovers the request reader).
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "momentum/transport/dds_node.hpp"

namespace momentum::server {

// Where rmw_fastrtps sends the reply to a request: its sample identity, with the writer GUID
// replaced by the client's reply reader when the request names it (rmw_fastrtps clients do, in the
// request's related_sample_identity). A client takes a reply whose related writer GUID is its
// reader's or its request writer's.
eprosima::fastrtps::rtps::SampleIdentity replyIdentity(const eprosima::fastdds::dds::SampleInfo& request);

class ServiceReplyWriter {
 public:
  // The reply writer of `channel` on `node` (throws transport::TransportError as DdsNode::writer);
  // with a partition, in that DDS partition, and deleted with this.
  ServiceReplyWriter(transport::DdsNode& node, transport::Channel channel, const std::string& partition = "");
  ~ServiceReplyWriter();
  // Waits up to `timeout` for the written replies to be acknowledged (before the participant goes).
  void flush(eprosima::fastrtps::Duration_t timeout) { writer_->wait_for_acknowledgments(timeout); }

  ServiceReplyWriter(const ServiceReplyWriter&) = delete;
  ServiceReplyWriter& operator=(const ServiceReplyWriter&) = delete;

  // Writes `reply` to `to` now if a reader of its participant has matched, else holds it.
  template <class Sample>
  void send(const Sample& reply, const eprosima::fastrtps::rtps::SampleIdentity& to) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (matched(to)) {
      write(const_cast<Sample*>(&reply), to);
    } else if (held_.size() < kMaxHeld) {
      held_.push_back(
          {to, [this, copy = Sample(reply), to]() mutable { write(&copy, to); }, std::chrono::steady_clock::now()});
    } else {
      ++dropped_;
    }
  }

  // Writes the held replies whose reader has matched since; drops those held longer than
  // kWait (their client left). Returns how many were dropped since the last call.
  size_t poll();
  // Whether replies wait for their reader to match.
  bool holding() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return !held_.empty();
  }

  static constexpr auto kWait = std::chrono::seconds(5);
  static constexpr size_t kMaxHeld = 256;

 private:
  // Fast DDS 2.9's DataWriter::get_matched_subscriptions is not implemented (RETCODE_UNSUPPORTED):
  // the matched readers are followed from the writer's listener.
  class MatchedReaders : public eprosima::fastdds::dds::DataWriterListener {
   public:
    void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                                const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
    // Whether a reader of the participant that `to` names is matched.
    bool of(const eprosima::fastrtps::rtps::SampleIdentity& to) const;

   private:
    mutable std::mutex mutex_;
    std::set<eprosima::fastrtps::rtps::GUID_t> readers_;
  };
  struct Held {
    eprosima::fastrtps::rtps::SampleIdentity to;
    std::function<void()> write;
    std::chrono::steady_clock::time_point since;
  };

  bool matched(const eprosima::fastrtps::rtps::SampleIdentity& to) const { return readers_.of(to); }
  void write(void* sample, const eprosima::fastrtps::rtps::SampleIdentity& to);

  MatchedReaders readers_;  // before writer_: the writer's listener
  transport::DdsNode& node_;
  const bool own_writer_;  // a partition's writer, deleted with this; else the node's for its life
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  mutable std::mutex mutex_;
  std::vector<Held> held_;
  size_t dropped_ = 0;
};

}  // namespace momentum::server
