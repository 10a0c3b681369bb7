// OpenMP wait policy of the command-line program.
//
// Debian's libtorch runs at::parallel_for on libgomp. By default a libgomp worker that
// finishes its share spins (GOMP_SPINCOUNT 300,000) before it sleeps, after every parallel
// region, and each layer of the network is one. On cores shared with other work the spinning
// worker takes a core from the thread that still has work, or from other processes, and is
// preempted when it is needed: with two threads one 2,048-point inference took several times
// as long as with one. libgomp reads its settings in its own initialiser, before main(); a
// setenv() from .preinit_array is undone when libc initialises (checked with
// OMP_DISPLAY_ENV=verbose: GOMP_SPINCOUNT stayed 300000), so the program re-executes itself
// once with the policy in its environment.
#include "app/OpenMpWaitPolicy.h"

#include <cstdlib>
#include <unistd.h>

namespace adarpg::cli {

void ensurePassiveOpenMpWaiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return; // the user's choice, or already done
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: carry on with libgomp's spinning default (slower with several threads, not wrong)
}

} // namespace adarpg::cli
