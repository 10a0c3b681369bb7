#pragma once

namespace adarpg::cli {

/// Whether the command in `argv` may run libtorch's parallel regions (the part model, the
/// TorchScript backends): episode, perceive, replay, bench, sim-check, robot-server,
/// perception and affordance (but its annotate and dataset). `object`, `policy`, `--version`
/// and `--help` do not, and start in half the time without the re-execution below.
bool runsTorch(int argc, char** argv);

/// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, sets OMP_WAIT_POLICY=PASSIVE and
/// re-executes the program with the same arguments (returns only where that is not needed
/// or exec fails). libgomp reads its wait policy once, when it loads, so setting it later in
/// the process has no effect. Each start of the program costs about a second of CPU here
/// (loading libtorch, VTK, PCL and Qt), so only commands that runsTorch() re-execute.
void ensurePassiveOpenMpWaiting(int argc, char** argv);

} // namespace adarpg::cli
