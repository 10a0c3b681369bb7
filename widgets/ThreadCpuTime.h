#pragma once
/// CPU time of the calling thread, and its time spent ready but waiting for a core, for the
/// console's own timing reports.
#include <cstdio>
#include <ctime>

namespace adarpg::widgets {

/// CPU time the calling thread has used, in milliseconds.
inline double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/// Time the calling thread has spent runnable but not running (waiting on a run queue), in
/// milliseconds, from the scheduler's statistics; 0 where the kernel does not keep them. A
/// stall's wall time is its CPU time, this wait, and the rest blocked (on the X server, a lock).
inline double threadRunQueueWaitMs() {
  std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r");
  if (!f) return 0;
  unsigned long long running = 0, waiting = 0;
  const int n = std::fscanf(f, "%llu %llu", &running, &waiting);
  std::fclose(f);
  return n == 2 ? waiting / 1e6 : 0;
}

} // namespace adarpg::widgets
