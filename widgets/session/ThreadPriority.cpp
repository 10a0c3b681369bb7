#include "widgets/session/ThreadPriority.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace adarpg::widgets {

bool yieldToGuiThread(int nice) {
#if defined(__linux__)
  // PRIO_PROCESS with a thread id sets that thread's nice value only (Linux semantics).
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  const int now = ::getpriority(PRIO_PROCESS, tid);
  if (now >= nice) return true;
  return ::setpriority(PRIO_PROCESS, tid, nice) == 0;
#else
  (void)nice;
  return false;
#endif
}

} // namespace adarpg::widgets
