#pragma once

namespace adarpg::cli {

/// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, sets OMP_WAIT_POLICY=PASSIVE and
/// re-executes the program with the same arguments (returns only where that is not needed
/// or exec fails). libgomp reads its wait policy once, when it loads, so setting it later in
/// the process has no effect.
void ensurePassiveOpenMpWaiting(char** argv);

} // namespace adarpg::cli
