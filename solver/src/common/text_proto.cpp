#include "momentum/common/text_proto.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <sstream>

namespace momentum {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class CollectingErrors : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (first.empty()) {
      first = std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
    }
  }
  std::string first;
};

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileFormatError("cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw FileFormatError("cannot write '" + path + "'");
  out << contents;
  if (!out) throw FileFormatError("error writing '" + path + "'");
}

void parseTextMessage(const std::string& text, const std::string& source_name, google::protobuf::Message* message) {
  google::protobuf::TextFormat::Parser parser;
  CollectingErrors errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, message)) {
    throw FileFormatError(source_name + ":" + errors.first);
  }
}

std::string toJson(const google::protobuf::Message& message, JsonStyle style) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.add_whitespace = !style.one_line;
  options.always_print_primitive_fields = style.with_defaults;
  std::string out;
  const auto status = google::protobuf::util::MessageToJsonString(message, &out, options);
  if (!status.ok()) throw FileFormatError("cannot convert to JSON: " + status.ToString());
  return out;
}

MessageFormat formatOf(const std::string& path) {
  if (endsWith(path, ".json")) return MessageFormat::kJson;
  if (endsWith(path, ".pb") || endsWith(path, ".bin")) return MessageFormat::kBinary;
  return MessageFormat::kText;
}

void parseMessage(const std::string& contents, MessageFormat format, const std::string& source,
                  google::protobuf::Message* message) {
  if (format == MessageFormat::kJson) {
    google::protobuf::util::JsonParseOptions options;
    const auto status = google::protobuf::util::JsonStringToMessage(contents, message, options);
    if (!status.ok()) throw FileFormatError(source + ": " + status.ToString());
  } else if (format == MessageFormat::kBinary) {
    if (!message->ParseFromString(contents)) {
      throw FileFormatError(source + ": not a valid binary " + message->GetTypeName());
    }
  } else {
    parseTextMessage(contents, source, message);
  }
}

void readMessage(const std::string& path, google::protobuf::Message* message) {
  parseMessage(readFile(path), formatOf(path), path, message);
}

void writeMessage(const std::string& path, const google::protobuf::Message& message) {
  if (endsWith(path, ".json")) {
    writeFile(path, toJson(message));
  } else if (endsWith(path, ".pb") || endsWith(path, ".bin")) {
    writeFile(path, message.SerializeAsString());
  } else {
    std::string text;
    google::protobuf::TextFormat::PrintToString(message, &text);
    writeFile(path, text);
  }
}

}  // namespace momentum
