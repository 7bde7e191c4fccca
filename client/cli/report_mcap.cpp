#include "report_mcap.hpp"

#include <google/protobuf/descriptor.pb.h>

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <vector>

namespace momentum::cli {

namespace {

// Standard base64 (RFC 4648), what the browser's atob() reads.
std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3f] : '=';
  }
  return out;
}

void addFile(const google::protobuf::FileDescriptor* file, google::protobuf::FileDescriptorSet* set,
             std::set<std::string>* added) {
  if (!added->insert(file->name()).second) return;
  for (int i = 0; i < file->dependency_count(); ++i) addFile(file->dependency(i), set, added);
  file->CopyTo(set->add_file());
}

std::string descriptorSet(const google::protobuf::Descriptor* message) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> added;
  addFile(message->file(), &set, &added);
  return set.SerializeAsString();
}

}  // namespace

std::string mcapRecordsJson(const plan::Plan& plan, const controller::TrackingLog* log) {
  const std::vector<const google::protobuf::Descriptor*> schemas = {plan::Plan::descriptor(), plan::Knot::descriptor(),
                                                                    controller::TrackingLogSample::descriptor(),
                                                                    controller::ReplanRecord::descriptor()};
  struct Channel {
    const char* topic;
    int schema;
  };
  const std::vector<Channel> channels = {
      {"/momentum/plan", 0}, {"/momentum/plan/knots", 1}, {"/momentum/execution", 2}, {"/momentum/replans", 3}};
  std::ostringstream out;
  out << std::setprecision(9);
  const double start = plan.start_time() > 0.0 ? plan.start_time() : 0.0;
  out << "{\"start_ns\":\"" << static_cast<long long>(std::llround(start * 1e9)) << "\",\"schemas\":[";
  for (size_t i = 0; i < schemas.size(); ++i) {
    out << (i ? "," : "") << "{\"name\":\"" << schemas[i]->full_name() << "\",\"data\":\""
        << base64(descriptorSet(schemas[i])) << "\"}";
  }
  out << "],\"channels\":[";
  for (size_t i = 0; i < channels.size(); ++i) {
    out << (i ? "," : "") << "{\"topic\":\"" << channels[i].topic << "\",\"schema\":" << channels[i].schema << "}";
  }
  out << "],\"messages\":[";
  out << "[0,0,\"" << base64(plan.SerializeAsString()) << "\"]";
  for (const auto& knot : plan.knots()) out << ",[1," << knot.t() << ",\"" << base64(knot.SerializeAsString()) << "\"]";
  if (log != nullptr) {
    for (const auto& sample : log->samples()) {
      out << ",[2," << sample.t() << ",\"" << base64(sample.SerializeAsString()) << "\"]";
    }
    // A re-planned run: each plan that took over, at the time it did.
    for (const auto& replan : log->replans()) {
      out << ",[3," << replan.start() << ",\"" << base64(replan.SerializeAsString()) << "\"]";
    }
  }
  out << "]}";
  return out.str();
}

}  // namespace momentum::cli
