#pragma once
/// CPU time of the calling thread, and its time spent ready but waiting for a core, for the
/// console's own timing reports.
#include <cstdio>
#include <ctime>

#include <fcntl.h>
#include <unistd.h>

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
/// The file stays open per thread (the timing report reads it around every event the GUI
/// thread delivers), so a reading is one pread.
inline double threadRunQueueWaitMs() {
  thread_local const struct Schedstat {
    int fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
    ~Schedstat() {
      if (fd >= 0) ::close(fd);
    }
  } file;
  const int fd = file.fd;
  if (fd < 0) return 0;
  char buf[96];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return 0;
  buf[n] = '\0';
  unsigned long long running = 0, waiting = 0;
  return std::sscanf(buf, "%llu %llu", &running, &waiting) == 2 ? waiting / 1e6 : 0;
}

} // namespace adarpg::widgets
