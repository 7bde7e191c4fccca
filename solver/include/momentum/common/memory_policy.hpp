#pragma once
// How a process that solves again and again treats the memory its solves free: a process-wide
// policy, so each program sets it in main, not the library.

namespace momentum {

// Keeps freed blocks of up to 64 MB, and up to 256 MB free at the heap's top, for the next solve
// instead of returning them to the system (glibc's mallopt). Ipopt allocates the KKT factor's
// arrays anew at every solve; by default glibc gave them back when freed and the next solve
// faulted them in again: in-process, reach_single's warm re-plan 93 ms and its re-plan along the
// plan 95 ms (a third of it system time in the factorization), 79 and 63 ms with this policy. A
// daemon returns memory itself after its big jobs (malloc_trim).
void keepFreedMemoryForNextSolves();

}  // namespace momentum
