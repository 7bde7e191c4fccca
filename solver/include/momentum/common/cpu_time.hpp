#pragma once
// CPU time of one thread, for budgets that belong to a job and not to the process: a daemon's
// workers solve at once, and the process's CPU clock (std::clock) would charge each job for all.
#include <thread>

namespace momentum {

// CPU seconds the calling thread has used.
double threadCpuSeconds();
// CPU seconds `thread` has used (0 when it is not running).
double threadCpuSeconds(std::thread& thread);

}  // namespace momentum
