#pragma once
// Reading and writing protobuf messages as text, binary or JSON files, with errors that name
// the file and the place in it.
#include <google/protobuf/message.h>

#include <stdexcept>
#include <string>

namespace momentum {

class FileFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string readFile(const std::string& path);  // throws FileFormatError
void writeFile(const std::string& path, const std::string& contents);

// The format is chosen from the extension: .json → JSON (proto field names), .pb/.bin → binary,
// anything else → text format.
void readMessage(const std::string& path, google::protobuf::Message* message);
void writeMessage(const std::string& path, const google::protobuf::Message& message);

enum class MessageFormat { kText, kJson, kBinary };
MessageFormat formatOf(const std::string& path);
// Throws FileFormatError naming `source` and the place of the error.
void parseMessage(const std::string& contents, MessageFormat format, const std::string& source,
                  google::protobuf::Message* message);

void parseTextMessage(const std::string& text, const std::string& source_name, google::protobuf::Message* message);
// JSON with the proto field names; one_line: no whitespace; with_defaults: fields at their default
// values too (a fixed set of keys for scripts).
struct JsonStyle {
  bool one_line = false;
  bool with_defaults = false;
};
std::string toJson(const google::protobuf::Message& message, JsonStyle style = {});

}  // namespace momentum
