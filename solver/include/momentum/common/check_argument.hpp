#pragma once
// Argument checks at the algorithms' entry points (Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE): a
// vector of the wrong size, or an index out of range, throws std::invalid_argument naming the
// argument and both sizes instead of reading past an Eigen block. One comparison per argument on
// the hot path; the message is only built on failure.
#include <stdexcept>
#include <string>

namespace momentum::detail {

[[noreturn]] inline void argumentSizeError(const char* function, const char* argument, long size, long expected) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " + std::to_string(size) +
                              ", expected " + std::to_string(expected));
}

[[noreturn]] inline void argumentIndexError(const char* function, const char* argument, long index, long count) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " " + std::to_string(index) +
                              " is not in [0, " + std::to_string(count) + ")");
}

}  // namespace momentum::detail

#define MOMENTUM_CHECK_ARGUMENT_SIZE(size, expected, argument)                                                         \
  do {                                                                                                                 \
    if (static_cast<long>(size) != static_cast<long>(expected))                                                        \
      ::momentum::detail::argumentSizeError(__func__, argument, static_cast<long>(size), static_cast<long>(expected)); \
  } while (false)

#define MOMENTUM_CHECK_ARGUMENT_INDEX(index, count, argument)                                                         \
  do {                                                                                                                \
    if (static_cast<long>(index) < 0 || static_cast<long>(index) >= static_cast<long>(count))                         \
      ::momentum::detail::argumentIndexError(__func__, argument, static_cast<long>(index), static_cast<long>(count)); \
  } while (false)
