#pragma once
/// Background threads of the console yield to its GUI thread: on Linux each thread has its
/// own nice value, and threads and processes it starts inherit it (the policy sandbox, the
/// rasteriser threads of a GL context made there). On a loaded machine the scheduler then
/// runs the GUI thread first when both are ready, so the window keeps answering.
namespace adarpg::widgets {

/// Nice value of the episode thread and the 3D views' render threads.
inline constexpr int kBackgroundNice = 5;
/// Nice value of long jobs (training).
inline constexpr int kLongJobNice = 10;

/// Raises the calling thread's nice value to `nice` (never lowers it); false where the
/// platform has no per-thread nice value or it could not be set.
bool yieldToGuiThread(int nice);

} // namespace adarpg::widgets
