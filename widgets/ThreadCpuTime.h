#pragma once
/// CPU time of the calling thread, for the console's own timing reports.
#include <ctime>

namespace adarpg::widgets {

/// CPU time the calling thread has used, in milliseconds.
inline double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

} // namespace adarpg::widgets
