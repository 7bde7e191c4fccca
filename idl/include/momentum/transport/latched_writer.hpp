#pragma once
// A sample that describes a state rather than an event (rt/robot_description, rt/tf_static),
// written on a transient-local writer and written again whenever a reader has matched since the
// last poll.
//
// Readers that ask for history get the sample from the writer's cache alone. The rewrite serves
// readers whose RTPS stack never receives history: @foxglove/rtps 1.6 (the stack of Foxglove's ROS 2
// connection and of @foxglove/ros2) sends its ACKNACKs for user topics to the participant's
// metatraffic port, where Fast DDS does not look for them, so nothing written before it matched
// reaches it (tests/ros2/foxglove_node.sh fails without this). The rewrite at the match can race
// the reader's own discovery of the writer: a sample that arrives before the reader knows its
// writer is dropped, and for the same reason never repaired (rt/tf_static, written this way, twice
// never reached the listener in 180 s under load, in CI on 2026-12-18 and 2026-12-19). So the
// sample is written again 0.5 s and 2 s after each match. A repeated description is harmless;
// plans are never repeated this way, since a controller must not execute one twice.
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include <array>
#include <chrono>
#include <utility>

namespace momentum::transport {

// Whether a reader has matched `writer` since the last call; *matched_total: the cumulative count
// of matches seen then, updated.
inline bool readerMatchedSince(eprosima::fastdds::dds::DataWriter* writer, int32_t* matched_total) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  if (writer->get_publication_matched_status(status) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return false;
  }
  if (status.total_count == *matched_total) return false;
  *matched_total = status.total_count;
  return true;
}

template <class Message>
class LatchedWriter {
 public:
  LatchedWriter(eprosima::fastdds::dds::DataWriter* writer, Message sample)
      : writer_(writer), sample_(std::move(sample)) {
    writer_->write(&sample_);
  }

  // From a periodic loop (not a DDS listener, which must not write): rewrites after new matches.
  void poll() {
    const auto now = std::chrono::steady_clock::now();
    if (readerMatchedSince(writer_, &matched_total_)) {
      writer_->write(&sample_);
      matched_at_ = now;
      later_ = 0;
    } else if (later_ < kLaterRewrites.size() && now - matched_at_ >= kLaterRewrites[later_]) {
      writer_->write(&sample_);
      ++later_;
    }
  }

 private:
  static constexpr std::array<std::chrono::milliseconds, 2> kLaterRewrites{std::chrono::milliseconds(500),
                                                                           std::chrono::milliseconds(2000)};
  eprosima::fastdds::dds::DataWriter* writer_;
  Message sample_;
  int32_t matched_total_ = 0;
  std::chrono::steady_clock::time_point matched_at_;
  size_t later_ = kLaterRewrites.size();  // the next later rewrite due (none before a match)
};

}  // namespace momentum::transport
