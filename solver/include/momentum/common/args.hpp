#pragma once
// The command-line parsing of the three binaries (momentum, momentumd, momentum-controller):
// values read after their flag, with errors that name the flag and what was wrong.
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace momentum::cli {

// A mistake on the command line (exit code 2).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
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

// A whole number in [lowest, highest].
inline int parseInteger(const std::string& text, const std::string& flag, int lowest, int highest) {
  const double v = parseNumber(text, flag);
  if (v != std::floor(v)) throw UsageError(flag + ": '" + text + "' is not a whole number");
  if (v < lowest || v > highest) {
    throw UsageError(flag + " must be in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "], got " +
                     text);
  }
  return static_cast<int>(v);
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
