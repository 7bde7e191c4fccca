#include "service_reply_writer.hpp"

namespace momentum::server {

using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SampleIdentity;

SampleIdentity replyIdentity(const eprosima::fastdds::dds::SampleInfo& request) {
  SampleIdentity to = request.sample_identity;
  if (request.related_sample_identity.writer_guid() != GUID_t::unknown()) {
    to.writer_guid(request.related_sample_identity.writer_guid());
  }
  return to;
}

void ServiceReplyWriter::MatchedReaders::on_publication_matched(
    eprosima::fastdds::dds::DataWriter*, const eprosima::fastdds::dds::PublicationMatchedStatus& info) {
  GUID_t reader;
  eprosima::fastrtps::rtps::iHandle2GUID(reader, info.last_subscription_handle);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.current_count_change > 0) {
    readers_.insert(reader);
  } else if (info.current_count_change < 0) {
    readers_.erase(reader);
  }
}

bool ServiceReplyWriter::MatchedReaders::of(const SampleIdentity& to) const {
  std::lock_guard<std::mutex> lock(mutex_);
  // GUIDs order by prefix first: the first reader at or after (prefix, 0) is one of that participant's, if any.
  const auto first = readers_.lower_bound(GUID_t(to.writer_guid().guidPrefix, eprosima::fastrtps::rtps::EntityId_t()));
  return first != readers_.end() && first->guidPrefix == to.writer_guid().guidPrefix;
}

ServiceReplyWriter::ServiceReplyWriter(transport::DdsNode& node, transport::Channel channel,
                                       const std::string& partition)
    : node_(node),
      own_writer_(!partition.empty()),
      writer_(partition.empty() ? node.writer(channel, &readers_) : node.writer(channel, &readers_, partition)) {}

ServiceReplyWriter::~ServiceReplyWriter() {
  writer_->set_listener(nullptr);
  if (own_writer_) node_.deleteWriter(writer_);
}

void ServiceReplyWriter::write(void* sample, const SampleIdentity& to) {
  eprosima::fastrtps::rtps::WriteParams params;
  params.related_sample_identity(to);
  writer_->write(sample, params);
}

size_t ServiceReplyWriter::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  for (auto it = held_.begin(); it != held_.end();) {
    if (matched(it->to)) {
      it->write();
      it = held_.erase(it);
    } else if (now - it->since > kWait) {
      ++dropped_;
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  const size_t dropped = dropped_;
  dropped_ = 0;
  return dropped;
}

}  // namespace momentum::server
