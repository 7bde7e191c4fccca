#pragma once
// What momentumd (and a re-planning loop) checks on a request before it allocates or logs anything
// for it: ids bounded and printable, and every string it logs escaped, so that no log line can be
// forged.
#include <string>
#include <string_view>

namespace momentum::transport {

inline constexpr size_t kMaxIdLength = 128;

// Why `id` cannot identify a request (empty, too long, or not printable ASCII), or "".
inline std::string idProblem(std::string_view id, const char* field) {
  if (id.empty()) return std::string(field) + " is empty";
  if (id.size() > kMaxIdLength) {
    return std::string(field) + " is " + std::to_string(id.size()) + " bytes long; at most " +
           std::to_string(kMaxIdLength) + " are allowed";
  }
  for (const char c : id) {
    if (c < 0x21 || c > 0x7e) return std::string(field) + " has a byte that is not printable ASCII";
  }
  return "";
}

// `text` for a log line: control bytes and backslashes escaped (\n, \xNN), at most `limit` bytes of it.
inline std::string logSafe(std::string_view text, size_t limit = 256) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > limit) out += "...(" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace momentum::transport
