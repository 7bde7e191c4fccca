// Writes the fuzzers' seed corpora from the shipped task files: each task as text and as JSON for
// task_file_fuzzer (first byte = format), and as the CDR payload of a PlanRequest_ for
// plan_request_fuzzer. usage: write_seeds CORPUS_DIR
#include <filesystem>
#include <fstream>
#include <iostream>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/transport/convert.hpp"
#include "momentum_msgsPubSubTypes.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_seeds CORPUS_DIR\n";
    return 2;
  }
  const std::filesystem::path out(argv[1]);
  std::filesystem::create_directories(out / "task_file");
  std::filesystem::create_directories(out / "plan_request");
  for (const char* name : {"reach_single", "reach_double", "base_goal"}) {
    const std::string path = momentum::configDir() + "/tasks/" + name + ".pbtxt";
    momentum::task::Task task;
    momentum::readMessage(path, &task);
    std::ofstream(out / "task_file" / (std::string(name) + ".text"), std::ios::binary)
        << '\0' << momentum::readFile(path);
    std::ofstream(out / "task_file" / (std::string(name) + ".json"), std::ios::binary)
        << '\1' << momentum::toJson(task);
    momentum_msgs::msg::dds_::PlanRequest_ request;
    request.request_id(std::string("seed-") + name);
    request.client_id("seed");
    request.task(momentum::transport::toWire(task));
    momentum_msgs::msg::dds_::PlanRequest_PubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&request)());
    type.serialize(&request, &payload);
    std::ofstream(out / "plan_request" / (std::string(name) + ".cdr"), std::ios::binary)
        .write(reinterpret_cast<const char*>(payload.data), payload.length);
  }
  std::cout << "seeds written to " << out << "\n";
  return 0;
}
