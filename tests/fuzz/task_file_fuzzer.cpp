// libFuzzer target: any bytes as a task file (text, JSON or binary protobuf, chosen by the first
// byte), then validated against the ballbot model, as `momentum plan` and momentumd do. Parsing
// may fail and validation may refuse; nothing may crash, hang or read out of bounds.
#include <google/protobuf/stubs/logging.h>
#include <cstddef>
#include <cstdint>
#include <string>

#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/task_validation.hpp"
#include "momentum/task.pb.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Protobuf logs each invalid UTF-8 string it meets; the fuzzer meets millions.
  google::protobuf::SetLogHandler([](google::protobuf::LogLevel, const char*, int, const std::string&) {});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const momentum::Model model = momentum::loadModel(momentum::defaultModelConfigPath());
  if (size == 0) return 0;
  const auto format = static_cast<momentum::MessageFormat>(data[0] % 3);
  const std::string contents(reinterpret_cast<const char*>(data + 1), size - 1);
  momentum::task::Task task;
  try {
    momentum::parseMessage(contents, format, "fuzz", &task);
  } catch (const momentum::FileFormatError&) {
    return 0;
  }
  (void)momentum::validateTask(model, task);
  return 0;
}
