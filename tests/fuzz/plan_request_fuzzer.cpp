// libFuzzer target: any bytes as the CDR payload of a PlanRequest_ sample on
// rt/momentum/plan_request, through what momentumd does with one: deserialize (a failure drops
// the sample), convert to the task, validate. Nothing may crash, hang or read out of bounds.
#include <google/protobuf/stubs/logging.h>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "momentum/model/model_loader.hpp"
#include "momentum/planner/task_validation.hpp"
#include "momentum/transport/convert.hpp"
#include "momentum_msgsPubSubTypes.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Protobuf logs each invalid UTF-8 string it meets; the fuzzer meets millions.
  google::protobuf::SetLogHandler([](google::protobuf::LogLevel, const char*, int, const std::string&) {});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const momentum::Model model = momentum::loadModel(momentum::defaultModelConfigPath());
  static momentum_msgs::msg::dds_::PlanRequest_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  momentum_msgs::msg::dds_::PlanRequest_ request;
  bool ok = false;
  try {
    ok = type.deserialize(&payload, &request);
  } catch (const std::exception&) {
    ok = false;  // what the daemon's checked type does: drop the sample
  }
  if (!ok) return 0;
  const momentum::task::Task task = momentum::transport::fromWire(request.task());
  (void)momentum::validateTask(model, task);
  return 0;
}
