#pragma once
// Small helpers for parsing the CLI's arguments with errors that name the flag.
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace momentum::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline double parseNumber(const std::string& text, const std::string& flag) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw UsageError(flag + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(v)) throw UsageError(flag + ": '" + text + "' is not finite");
  return v;
}

// Numbers after `flag`, up to the next argument that starts with "--". Commas also separate.
inline std::vector<double> parseNumbers(const std::vector<std::string>& args, size_t& i, const std::string& flag) {
  std::vector<double> out;
  while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
    std::string item = args[++i];
    size_t start = 0;
    while (start <= item.size()) {
      const size_t comma = item.find(',', start);
      const std::string token = item.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!token.empty()) out.push_back(parseNumber(token, flag));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

inline std::string requireValue(const std::vector<std::string>& args, size_t& i, const std::string& flag) {
  if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
  return args[++i];
}

}  // namespace momentum::cli
