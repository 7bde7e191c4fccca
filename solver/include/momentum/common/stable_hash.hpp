#pragma once
// A hash that is the same on every machine, build and run (std::hash is not): FNV-1a, 64 bits.
// For identities that cross processes (a model's, a daemon election's), not for security.
#include <cstdint>
#include <string_view>

namespace momentum {

constexpr std::uint64_t kStableHashSeed = 14695981039346656037ull;

// Continues `h` over `bytes` (so that several pieces hash as one).
constexpr std::uint64_t stableHash(std::string_view bytes, std::uint64_t h = kStableHashSeed) {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

}  // namespace momentum
