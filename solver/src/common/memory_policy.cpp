#include "momentum/common/memory_policy.hpp"

#include <malloc.h>

namespace momentum {

void keepFreedMemoryForNextSolves() {
  // Both: with a fixed trim threshold alone glibc stops raising its mmap threshold, and every
  // large block is mapped and unmapped again (warm re-plans 119 ms instead of 93).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace momentum
