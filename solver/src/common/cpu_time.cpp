#include "momentum/common/cpu_time.hpp"

#include <pthread.h>
#include <time.h>

namespace momentum {

namespace {

double secondsOn(clockid_t clock) {
  timespec t{};
  if (clock_gettime(clock, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

double threadCpuSeconds() { return secondsOn(CLOCK_THREAD_CPUTIME_ID); }

double threadCpuSeconds(std::thread& thread) {
  if (!thread.joinable()) return 0.0;
  clockid_t clock{};
  if (pthread_getcpuclockid(thread.native_handle(), &clock) != 0) return 0.0;
  return secondsOn(clock);
}

}  // namespace momentum
