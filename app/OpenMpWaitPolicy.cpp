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
#include <cstring>
#include <initializer_list>
#include <unistd.h>

namespace adarpg::cli {

bool runsTorch(int argc, char** argv) {
  if (argc < 2) return false;
  const char* command = argv[1];
  if (std::strcmp(command, "affordance") == 0)
    return !(argc > 2 && (std::strcmp(argv[2], "annotate") == 0 || std::strcmp(argv[2], "dataset") == 0));
  for (const char* c : {"episode", "perceive", "replay", "bench", "sim-check", "robot-server", "perception"})
    if (std::strcmp(command, c) == 0) return true;
  return false;
}

void ensurePassiveOpenMpWaiting(int argc, char** argv) {
  if (!runsTorch(argc, argv)) return;
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return; // the user's choice, or already done
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: carry on with libgomp's spinning default (slower with several threads, not wrong)
}

} // namespace adarpg::cli
